#pragma once

#include "core/learning/TaskPhase.h"

#include <QString>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>

namespace sc::core::learning {

/// A state packed into 28 bits: see State::key().
using StateKey = std::uint32_t;

/// Never the key of a State (the top nibble of a real key is 0).
inline constexpr StateKey kNoStateKey = 0xFFFFFFFFu;

inline constexpr int kAxes = 6; ///< Fx, Fy, Fz, Mx, My, Mz
inline constexpr int kMaxLevel = 5; ///< levels 0–5: 6 regions per axis (§7.3.4, Fig. 6.5)

/**
 * @brief A point of the information space I (§6.5): per axis a signed level −5…+5 and the
 * task phase.
 *
 * |level| is the thesis' discretised value 0–5 (§6.7); the sign is that of the reading. The
 * sign is kept because a corrective move depends on it (+Fx and −Fx call for opposite moves);
 * E uses |level| only.
 *
 * key(): bits 4i…4i+3 hold level i + 8 (i = 0 … 5 for Fx … Mz), bits 24…27 the phase. Keys are
 * unique, dense enough to hash well, and never equal kNoStateKey.
 */
struct State
{
    std::array<std::int8_t, kAxes> levels {};
    TaskPhase phase = TaskPhase::Approach;

    /// Signed level −5…+5 of @p axis (0…5: Fx, Fy, Fz, Mx, My, Mz).
    int level(int axis) const { return levels[static_cast<std::size_t>(axis)]; }
    /// |level(axis)|, the thesis' discretised value that E uses (§6.7).
    int magnitude(int axis) const { return std::abs(level(axis)); }
    bool isQuiet() const; ///< every axis at level 0

    /// The packed key described above; unique per state, never kNoStateKey.
    StateKey key() const
    {
        StateKey k = static_cast<StateKey>(phase) << 24;
        for (std::size_t i = 0; i < kAxes; ++i)
            k |= (static_cast<StateKey>(levels[i] + 8) & 0xFu) << (4 * i);
        return k;
    }
    /// The state of @p key; nullopt when a level is outside −5…+5 or the phase is unknown.
    static std::optional<State> fromKey(StateKey key);

    /// "fine-motion Fx+2 Fy0 Fz-3 Mx0 My+1 Mz0".
    QString toString() const;

    friend bool operator==(const State &, const State &) = default;
};

} // namespace sc::core::learning
