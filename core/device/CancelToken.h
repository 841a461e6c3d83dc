#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace sc::core::device {

/**
 * @brief A cooperative cancel flag the owner of a link sets from any thread (stop, e-stop):
 * the link's bounded waits look at it every few milliseconds, and pacing waits wake at once,
 * so that a cancel never waits for a full timeout.
 *
 * The flag is sticky: it stays set until the owner clears it (after stopping, before the
 * retract move), so that a cancel raised between two link calls is not lost.
 */
class CancelToken
{
public:
    /// @brief Sets the flag and wakes every waitFor(); thread-safe.
    void cancel();
    /// @brief Clears the flag; thread-safe.
    void clear();
    /// @brief True from cancel() until clear(); any thread.
    bool isCancelled() const { return m_cancelled.load(std::memory_order_acquire); }
    /// @brief Waits up to @p ms milliseconds or until cancelled; returns true when cancelled.
    bool waitFor(int ms);

private:
    std::atomic<bool> m_cancelled {false};
    std::mutex m_mutex;
    std::condition_variable m_wake;
};

} // namespace sc::core::device
