#pragma once

#include "core/assembly/AssemblyGeometry.h"
#include "core/assembly/AssemblyStrategy.h"
#include "core/assembly/ForceReader.h"
#include "core/assembly/Observation.h"
#include "core/cell/RobotLink.h"
#include "core/learning/AssemblyRecord.h"
#include "core/learning/Discretiser.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"

#include <functional>
#include <optional>

namespace sc::core::device {
class CancelToken;
}

namespace sc::core::assembly {

/**
 * @brief Runs one assembly through its phases (DESIGN.md "Assembly and learning"; Fig. 5.9,
 * §5.6, §5.7, §6.5) on any RobotLink and SensorLink, asking a strategy for the fine-motion and
 * insertion moves.
 *
 * 1. Transfer to the start pose above the nominal hole and tare in free space (not counted:
 *    it is the part's transfer, not the assembly).
 * 2. Approach: one guarded move down past the entry chamfers, stopped when Fz reaches the
 *    one/two-point contact force or a lateral threshold is crossed (§5.7).
 * 3. Fine motion while the shaft is held up (Fz at the contact level): the strategy's
 *    corrective and search moves; once the reading relaxes, insertion.
 * 4. Insertion: Z steps or guarded free insertion, a corrective move whenever a threshold is
 *    crossed; success when the commanded depth is within its tolerance of the bottom and Fz has
 *    reached 3× the contact force, or the slope dFz/dz reaches the bottom slope (§6.5).
 * 5. A jam (a threshold crossed short of the bottom that a corrective move does not clear) →
 *    retract and restart; the second jam of a part aborts (§5.6). A dislocated PCD (a sudden
 *    drop of the compression, §4.3 item 7), a force beyond the PCD's capacity (Table IV), the
 *    move limit, a stop or a link failure abort.
 * Every abort retracts the shaft when the robot still answers; an e-stop commands nothing more.
 * Every robot command is one MoveRecord (guarded moves once, §5.7).
 */
class AssemblyController
{
public:
    struct Observer
    {
        std::function<void(const learning::MoveRecord &)> move;
        std::function<void(learning::TaskPhase)> phase;
    };

    AssemblyController(cell::RobotLink &robot, ForceReader &forces, const learning::TuningProfile &profile,
                       const AssemblyGeometry &geometry);

    /// @brief Callbacks made on run()'s thread, synchronously: every MoveRecord as it is recorded, and
    /// every phase change (the first phase of each assembly included).
    void setObserver(Observer observer) { m_observer = std::move(observer); }
    /// @brief Tokens looked at between moves and inside guarded moves: @p stop ends the assembly
    /// with a retract, @p eStop without any further motion. Either may be null.
    void setCancelTokens(const device::CancelToken *stop, const device::CancelToken *eStop);
    /// @brief Whether to tare in free space before each approach (default true).
    void setTareEachAssembly(bool tare) { m_tareEach = tare; }

    /// @brief Runs assembly @p ordinal with @p strategy; the record says how it ended.
    learning::AssemblyRecord run(AssemblyStrategy &strategy, int ordinal);
    /// @brief Why the unload after the last run() failed (release, lift or regrip), if it did:
    /// the assembly itself stands, but no further part may be started.
    const std::optional<calibration::Error> &unloadFailure() const { return m_unloadFailure; }

    /// @brief A copy taken at construction; the thresholds and limits every run() uses.
    const learning::TuningProfile &profile() const { return m_profile; }
    /// @brief A copy taken at construction: the nominal hole pose and the approach/insertion depths, m.
    const AssemblyGeometry &geometry() const { return m_geometry; }

    /// Abort reasons (stable strings: the CLI, the database and the panels use them).
    static QString abortJammedTwice() { return QStringLiteral("jammed twice"); }
    /// A sudden drop of the PCD's compression or torsion load, or the bottom passed without its
    /// force: the springs gave way (§4.3 item 7).
    static QString abortDislocated() { return QStringLiteral("PCD dislocated"); }
    /// A reading beyond the PCD's capacity (Table IV) before insertion; in insertion it is a jam.
    static QString abortForceLimit() { return QStringLiteral("force limit"); }
    /// The profile's termination.maxMoves reached.
    static QString abortMoveLimit() { return QStringLiteral("move limit"); }
    /// The strategy had no next move.
    static QString abortSearchExhausted() { return QStringLiteral("search exhausted"); }
    /// The stop token was cancelled; a shaft already moved is retracted.
    static QString abortStopped() { return QStringLiteral("stopped"); }
    /// The e-stop token was cancelled; nothing more is commanded.
    static QString abortEmergencyStop() { return QStringLiteral("emergency stop"); }
    /// A robot or sensor command failed; the link's message follows after ": ".
    static QString abortLink() { return QStringLiteral("link failure"); }

private:
    learning::AssemblyRecord runPhases(AssemblyStrategy &strategy, int ordinal);

    calibration::Expected<Observation> observe(const cell::Pose &commanded);
    Observation observationOf(const calibration::Wrench &w, const cell::Pose &commanded) const;
    bool thresholdCrossed(const calibration::Wrench &w) const;
    bool beyondCapacity(const calibration::Wrench &w) const;
    bool atBottom(const Observation &o) const;
    bool wentDown(const Observation &before, const Observation &after) const;
    void setPhase(learning::TaskPhase phase);
    void record(learning::MoveRecord r);
    calibration::Expected<Observation> execute(const learning::Move &move, const Observation &before,
                                               bool &advanced);
    void abort(const QString &reason, const QString &detail = {});
    bool retract();
    bool cancelled() const;

    cell::RobotLink &m_robot;
    ForceReader &m_forces;
    learning::TuningProfile m_profile;
    AssemblyGeometry m_geometry;
    learning::Discretiser m_discretiser;
    learning::LevelWeights m_weights;
    Observer m_observer;
    const device::CancelToken *m_stop = nullptr;
    const device::CancelToken *m_eStop = nullptr;
    bool m_tareEach = true;

    // Per assembly.
    learning::AssemblyRecord *m_record = nullptr;
    learning::TaskPhase m_phase = learning::TaskPhase::Approach;
    bool m_dislocated = false;
    bool m_bottomMissing = false; ///< the insertion reached its deepest pose without the bottom's force
    std::optional<std::pair<double, double>> m_lastInsert; ///< (depth, Fz) of the last insertion step
    double m_slope = 0.0; ///< −dFz/dz of the last insertion step, N/m
    double m_startClockS = 0.0;
    std::optional<calibration::Error> m_unloadFailure;
};

} // namespace sc::core::assembly
