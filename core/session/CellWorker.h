#pragma once

#include "calibration/SensorChain.h"
#include "core/access/Session.h"
#include "core/assembly/AssemblyResult.h"
#include "core/assembly/OracleMoves.h"
#include "core/cell/RobotLink.h"
#include "core/cell/SensorLink.h"
#include "core/learning/ExperienceBase.h"
#include "core/learning/Move.h"
#include "core/learning/MoveRecord.h"
#include "core/learning/TaskPhase.h"
#include "core/learning/TuningProfile.h"
#include "core/live/TareStore.h"
#include "core/live/WrenchBuffer.h"
#include "core/session/BatchHalt.h"
#include "core/session/BatchRequest.h"
#include "core/session/CellSettings.h"
#include "core/session/CellState.h"
#include "core/sim/SimulatedCell.h"

#include <QDateTime>
#include <QObject>

#include <memory>
#include <optional>
#include <unordered_set>

namespace sc::core::device {
class CancelToken;
}
namespace sc::core::storage {
class Database;
class ExperienceStore;
} // namespace sc::core::storage
namespace sc::core::profiles {
class BatchLock;
}
namespace sc::core::assembly {
class AssemblyController;
class AssemblyStrategy;
class ForceReader;
} // namespace sc::core::assembly

namespace sc::core::session {

/**
 * @brief The cell's worker: lives on the worker thread and owns the links, the controller, the
 * strategies, the experience base and its own database connection (DESIGN.md "Threads and data
 * flow"). Everything is created on that thread by connectCell()/openDatabase(); commands arrive
 * as queued calls from CellSession; a batch runs one assembly per event-loop turn, so a queued
 * stop is seen between assemblies and the shared tokens inside them.
 */
class CellWorker : public QObject
{
    Q_OBJECT

public:
    CellWorker(QString databasePath, learning::TuningProfile profile, sim::SimulatedCellConfig simulation,
               std::shared_ptr<live::WrenchBuffer> wrenches, std::shared_ptr<device::CancelToken> stop,
               std::shared_ptr<device::CancelToken> eStop);
    ~CellWorker() override;

    // Queued from CellSession (run on the worker thread); refusals come back as errorOccurred().
    /// @brief Closes any links and opens the simulated or serial cell; Faulted when they fail.
    void connectCell(const CellSettings &settings);
    /// @brief Closes the links (ignored while a batch runs); Disconnected.
    void disconnectCell();
    /// @brief Starts a batch, one assembly per event-loop turn; refused unless Idle, connected
    /// and allowed to run production. The batch holds the profile lock until it ends.
    void startBatch(const BatchRequest &request, const access::Session &session);
    /// @brief Ends the batch after the assembly in progress (Stopping, then Idle).
    void stopBatch();
    /// @brief Clears an e-stop or a fault (the operator has made the cell safe); Idle.
    void reset();
    /// @brief A batch of one assembly, as an anonymous operator.
    void step(const BatchRequest &request);
    /// @brief One jog move when Idle; a jog that crosses a force threshold is taken back.
    void jog(const learning::Move &move);
    /// @brief Closes or opens the gripper when Idle (the Adept protocol cannot confirm it).
    void setGripperClosed(bool closed);
    /// @brief Homes the robot when Idle; poseChanged() with where it ended.
    void home();
    /// @brief Takes the averaged current reading as the sensor's bias and stores it.
    void tare();
    /// @brief Validates, stores (engineer level, audited) and applies @p payload as @p by.
    void setPayload(const live::Payload &payload, const access::Session &by);
    /// @brief Replaces the profile (refused while a batch runs) and rebuilds the controller.
    void setProfile(const learning::TuningProfile &profile);
    /// @brief Writes the stored examples to @p path as an experience CSV (engineer level; refused
    /// while a batch runs): experienceJobFinished.
    void exportExperience(const QString &path, const access::Session &session);
    /// @brief Stores @p path's examples instead of the stored ones (with @p append, beside them)
    /// and learns from them from the next batch on (engineer level, audited; refused while a
    /// batch runs): experienceJobFinished, experienceChanged.
    void importExperience(const QString &path, bool append, const access::Session &session);
    /// @brief Forgets the examples and visited states, keeps the assembly history (engineer
    /// level, audited; refused while a batch runs): experienceJobFinished, experienceChanged.
    void resetExperience(const access::Session &session);
    /// @brief Emits experienceChanged with the experience as it is now (reloaded first when
    /// another connection changed the database).
    void reportExperience();
    /// @brief Cooperative end before the thread quits: stop, retract, close.
    void shutdown();

Q_SIGNALS:
    void stateChanged(sc::core::session::CellState state, const QString &detail);
    void phaseChanged(sc::core::learning::TaskPhase phase);
    void moveRecorded(const sc::core::learning::MoveRecord &record);
    void assemblyFinished(const sc::core::assembly::AssemblyResult &result);
    void batchFinished(int assemblies, int successes, const QString &reason);
    void poseChanged(const sc::core::cell::Pose &pose);
    void tareChanged(const sc::calibration::Wrench &bias, const QDateTime &when);
    /// @brief The payload in use changed: restored at connect or saved by setPayload().
    void payloadChanged(const sc::core::live::PayloadRecord &record);
    void linkChanged(bool connected, const QString &description);
    void errorOccurred(const QString &message);
    /// An experience command ended: whether it did what was asked, and what it did (or why not).
    void experienceJobFinished(bool ok, const QString &message);
    /// The experience the learned strategy follows: stored examples and the states they cover.
    void experienceChanged(qint64 examples, qint64 states);

private:
    bool openDatabase();
    void buildController();
    bool prepareBatch(const BatchRequest &request, const access::Session &session);
    void runNext();
    /// Ends the batch in @p state (idle when none), or e-stopped when the e-stop is set.
    void finishBatch(const QString &reason, std::optional<CellState> state = std::nullopt);
    void setState(CellState state, const QString &detail = {});
    /// Reloads the experience when another connection (the CLI, a second GUI, the GUI's own
    /// panels) committed to the database since it was loaded; false (and errorOccurred) on failure.
    bool reloadExperienceIfChanged();
    /// Refuses an experience command while a batch runs or without a database; true when refused.
    bool refuseExperienceJob(const QString &action);
    void emitExperienceChanged();
    calibration::SensorChain activeChain();
    /// Runs, retracts if need be and saves assembly @p index; @p halt says whether the batch ends after it.
    assembly::AssemblyResult runOne(int index, std::optional<BatchHalt> &halt);

    QString m_databasePath;
    learning::TuningProfile m_profile;
    sim::SimulatedCellConfig m_simulation;
    std::shared_ptr<live::WrenchBuffer> m_wrenches;
    std::shared_ptr<device::CancelToken> m_stop;
    std::shared_ptr<device::CancelToken> m_eStop;

    std::unique_ptr<storage::Database> m_db;
    std::unique_ptr<storage::ExperienceStore> m_store;
    learning::ExperienceBase m_experience;
    std::unordered_set<learning::StateKey> m_visited;
    /// SQLite's data_version when m_experience was loaded: it changes when another connection commits.
    qint64 m_dataVersion = -1;

    std::shared_ptr<sim::SimulatedCell> m_simCell; ///< set for the simulated cell
    assembly::OracleMoves::Capture m_capture; ///< of m_simCell's parts (the oracle's regions)
    std::unique_ptr<cell::RobotLink> m_robot;
    std::unique_ptr<cell::SensorLink> m_sensor;
    std::unique_ptr<assembly::ForceReader> m_forces;
    live::PayloadCompensation m_payload; ///< kept across reconnects; given to every new ForceReader
    std::unique_ptr<assembly::AssemblyController> m_controller;
    std::unique_ptr<assembly::AssemblyStrategy> m_strategy;
    std::unique_ptr<profiles::BatchLock> m_lock; ///< held while a batch runs

    CellState m_state = CellState::Disconnected;
    BatchRequest m_batch;
    int m_done = 0;
    int m_successes = 0;
    bool m_stopRequested = false;
};

} // namespace sc::core::session
