#pragma once

#include <QMetaType>
#include <QString>

#include <cstdint>
#include <optional>

namespace sc::core::learning {

/**
 * @brief The phase of the task a state belongs to (DESIGN.md "Assembly and learning", §6.5):
 * the same wrench means different things during the approach, the fine motion (search) and the
 * insertion, so the phase is part of a state.
 */
enum class TaskPhase : std::uint8_t {
    Approach = 0,
    FineMotion = 1,
    Insertion = 2,
};

inline constexpr int kTaskPhaseCount = 3;

/// "approach", "fine-motion", "insertion".
QString taskPhaseName(TaskPhase phase);

/// Inverse of taskPhaseName(); nullopt for an unknown name.
std::optional<TaskPhase> taskPhaseFromName(const QString &name);

} // namespace sc::core::learning

Q_DECLARE_METATYPE(sc::core::learning::TaskPhase)
