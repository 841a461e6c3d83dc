#pragma once

#include "core/cell/Pose.h"

#include <QMetaType>
#include <QString>

#include <cstdint>
#include <optional>

namespace sc::core::learning {

struct Increments;

/// The kinds of move in the move space M (§6.5, §6.6, §5.7).
enum class MoveKind : std::uint8_t {
    None = 0,
    PlusX,
    MinusX,
    PlusY,
    MinusY,
    PlusTheta, ///< clockwise in the thesis' words (§5.6); +θ about +Z here
    MinusTheta,
    InsertZ, ///< −Z in the robot frame (down, into the hole): one Z increment per step
    RetractZ, ///< +Z (up, out of the hole)
    GuardedApproach, ///< one command stopped by a force level (§5.7)
    GuardedInsert, ///< guarded free insertion (§5.7)
};

inline constexpr int kMoveKindCount = 11;

/**
 * @brief One robot command of the move space M: a kind and a size in profile increments
 * (1…15). Guarded moves have size 1; their extent is decided by the force level that stops them.
 *
 * A move packs into one byte (code()): kind in the high nibble, steps in the low nibble.
 */
struct Move
{
    static constexpr int kMaxSteps = 15;

    MoveKind kind = MoveKind::None;
    std::uint8_t steps = 1;

    constexpr Move() = default;
    constexpr Move(MoveKind k, int s = 1)
        : kind(k)
        , steps(static_cast<std::uint8_t>(s))
    { }

    /// One byte: kind in the high nibble, steps in the low one (the experience base stores this).
    constexpr std::uint8_t code() const
    {
        return static_cast<std::uint8_t>((static_cast<unsigned>(kind) << 4) | (steps & 0x0Fu));
    }
    /// The move with @p code; nullopt when the code names no valid move.
    static std::optional<Move> fromCode(int code);

    /// A real kind, with 1…kMaxSteps steps (exactly 1 for a guarded move).
    bool isValid() const;
    /// ±X or ±Y.
    bool isTranslation() const;
    /// ±θ.
    bool isRotation() const;
    bool isAxial() const; ///< InsertZ or RetractZ
    /// GuardedApproach or GuardedInsert: stopped by a force level, not by its size.
    bool isGuarded() const;
    /// Same axis and size, other sign (guarded moves and None have no opposite: returned as is).
    Move opposite() const;

    /// The commanded change of pose (m, rad) for the profile's increments; zero for guarded moves.
    cell::Pose delta(const Increments &increments) const;

    /// "+X", "-Y×2", "+T", "+Z" (insert), "-Z" (retract), "approach", "free-insert".
    QString name() const;
    /// Inverse of name() ("x2" is accepted for "×2"); nullopt for a bad name.
    static std::optional<Move> parse(const QString &text);

    friend constexpr bool operator==(const Move &a, const Move &b)
    {
        return a.kind == b.kind && a.steps == b.steps;
    }
};

} // namespace sc::core::learning

Q_DECLARE_METATYPE(sc::core::learning::Move)
