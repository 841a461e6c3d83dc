#pragma once

#include "core/live/WrenchSample.h"

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

namespace sc::core::live {

/**
 * @brief A bounded ring of wrench samples shared by one writer (the worker thread) and any
 * number of readers (the display tick, the recorder).
 *
 * The writer never waits for a reader: when the ring is full the oldest samples are
 * overwritten and counted, so a slow display can never hold the sensor back (DESIGN.md,
 * "Threads and data flow"). Readers copy what they need under a short lock; every sample has
 * a running index so that a reader that keeps its last index gets each sample exactly once
 * (or learns how many it missed).
 */
class WrenchBuffer
{
public:
    explicit WrenchBuffer(std::size_t capacity = 65536);

    /// @brief Appends @p samples (writer side); overwrites the oldest when full.
    void push(std::span<const WrenchSample> samples);
    void push(const WrenchSample &sample) { push(std::span<const WrenchSample>(&sample, 1)); }

    /// @brief The samples of the last @p windowS seconds (by timeS of the newest), oldest first.
    std::vector<WrenchSample> window(double windowS) const;

    /// @brief Samples with running index ≥ @p fromIndex still in the ring, oldest first; sets
    /// @p nextIndex to the index after the last one returned and @p missed (when given) to the
    /// number of samples overwritten before they could be read.
    std::vector<WrenchSample> readFrom(std::uint64_t fromIndex, std::uint64_t &nextIndex,
                                       std::uint64_t *missed = nullptr) const;

    /// @brief Running index the next pushed sample will get (= samples pushed so far).
    std::uint64_t totalPushed() const;
    /// @brief Samples overwritten so far (pushed while the ring was full).
    std::uint64_t overwritten() const;
    /// @brief Samples the ring holds when full; fixed at construction (at least 1).
    std::size_t capacity() const { return m_ring.size(); }
    /// @brief Samples held now, ≤ capacity(); any thread.
    std::size_t size() const;
    /// @brief Forgets every sample (indices keep running).
    void clear();

private:
    mutable std::mutex m_mutex;
    std::vector<WrenchSample> m_ring;
    std::uint64_t m_first = 0; ///< running index of the oldest sample held
    std::uint64_t m_next = 0; ///< running index of the next sample
    std::uint64_t m_overwritten = 0;
};

} // namespace sc::core::live
