#pragma once

#include "calibration/Wrench.h"
#include "core/access/Session.h"
#include "core/assembly/AssemblyResult.h"
#include "core/cell/Pose.h"
#include "core/learning/Move.h"
#include "core/learning/MoveRecord.h"
#include "core/learning/TaskPhase.h"
#include "core/learning/TuningProfile.h"
#include "core/live/TareStore.h"
#include "core/live/WrenchBuffer.h"
#include "core/session/BatchRequest.h"
#include "core/session/CellSettings.h"
#include "core/session/CellState.h"
#include "core/sim/SimulatedCell.h"

#include <QDateTime>
#include <QObject>
#include <QString>

#include <memory>

class QThread;

namespace sc::core::device {
class CancelToken;
}

namespace sc::core::session {

class CellWorker;

/**
 * @brief The GUI thread's handle on the cell: owns the worker thread and forwards commands to
 * the CellWorker that lives there (DESIGN.md "Threads and data flow").
 *
 * Every command returns at once: it is a queued call into the worker, except the e-stop,
 * which also raises a shared cancel token that the worker and its links look at between and
 * inside moves, so it acts even while the worker is busy. Results come back as queued signals
 * carrying plain values. The wrench samples go into a bounded WrenchBuffer that the display
 * reads at its own rate. Destruction stops the batch (the shaft is retracted), quits the
 * thread and waits for it with a bound.
 */
class CellSession : public QObject
{
    Q_OBJECT

public:
    struct Options
    {
        QString databasePath; ///< the worker opens its own connection to this file
        learning::TuningProfile profile; ///< the active profile
        sim::SimulatedCellConfig simulation; ///< the simulated cell (default)
        std::shared_ptr<live::WrenchBuffer> wrenches; ///< created when null
        bool connectOnStart = true; ///< connect the simulated cell at once
    };

    explicit CellSession(Options options, QObject *parent = nullptr);
    ~CellSession() override;

    /// @brief Closes the current links and opens the ones @p settings describe.
    void connectCell(const CellSettings &settings);
    /// @brief Closes the links (ignored while a batch runs).
    void disconnectCell();
    /// @brief Starts a batch (refused while one runs; `fresh` needs the engineer level).
    void startBatch(const BatchRequest &request, const access::Session &session);
    /// @brief Cooperative stop: finish the current move, retract, end the batch.
    void stop();
    /// @brief Immediate halt: no further motion is commanded; the state stays EStopped until reset.
    void emergencyStop();
    /// @brief Clears an e-stop or a fault once the operator has made the cell safe.
    void reset();
    /// @brief One move of a single-step assembly (engineers): starts one when none is in progress.
    void step(const BatchRequest &request);
    /// @brief One jog move with the force thresholds enforced (refused while a batch runs).
    void jog(const learning::Move &move);
    /// @brief Closes or opens the gripper when idle (the Adept protocol cannot confirm it).
    void setGripperClosed(bool closed);
    /// @brief Homes the robot when idle; poseChanged() with where it ended.
    void home();
    /// @brief Takes the current reading as the sensor's bias (averaged), stored with its date.
    void tare();
    /// @brief Stores and applies the payload (engineer level, audited); the answer is
    /// payloadChanged() or errorOccurred().
    void setPayload(const live::Payload &payload, const access::Session &by);
    /// @brief Replaces the active profile (refused while a batch runs: issue 7).
    void setProfile(const learning::TuningProfile &profile);
    /// @brief Writes the stored examples to @p path (engineer level): experienceJobFinished.
    void exportExperience(const QString &path, const access::Session &session);
    /// @brief Stores @p path's examples instead of (with @p append, beside) the stored ones
    /// (engineer level, audited): experienceJobFinished, experienceChanged.
    void importExperience(const QString &path, bool append, const access::Session &session);
    /// @brief Forgets the experience, keeps the history (engineer level, audited).
    void resetExperience(const access::Session &session);
    /// @brief Asks for experienceChanged with the experience as it is now.
    void reportExperience();

    /// @brief The worker's state as last signalled (GUI thread; it may lag the worker by a turn).
    CellState state() const { return m_state; }
    /// @brief The bounded buffer the worker writes wrench samples into and displays read.
    std::shared_ptr<live::WrenchBuffer> wrenchBuffer() const { return m_wrenches; }

Q_SIGNALS:
    void stateChanged(sc::core::session::CellState state, const QString &detail);
    void phaseChanged(sc::core::learning::TaskPhase phase);
    void moveRecorded(const sc::core::learning::MoveRecord &record);
    void assemblyFinished(const sc::core::assembly::AssemblyResult &result);
    /// @brief A batch ended (completed, stopped, e-stopped or faulted; @p reason says which).
    void batchFinished(int assemblies, int successes, const QString &reason);
    void poseChanged(const sc::core::cell::Pose &pose);
    void tareChanged(const sc::calibration::Wrench &bias, const QDateTime &when);
    void payloadChanged(const sc::core::live::PayloadRecord &record);
    void linkChanged(bool connected, const QString &description);
    void errorOccurred(const QString &message);
    /// An experience command ended: whether it did what was asked, and what it did (or why not).
    void experienceJobFinished(bool ok, const QString &message);
    /// The experience the learned strategy follows: stored examples and the states they cover.
    void experienceChanged(qint64 examples, qint64 states);

private:
    std::shared_ptr<live::WrenchBuffer> m_wrenches;
    std::shared_ptr<device::CancelToken> m_eStop;
    std::shared_ptr<device::CancelToken> m_stop;
    QThread *m_thread = nullptr;
    CellWorker *m_worker = nullptr; ///< lives on m_thread; deleted there
    CellState m_state = CellState::Disconnected;
};

} // namespace sc::core::session
