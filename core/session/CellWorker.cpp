#include "core/session/CellWorker.h"

#include "core/assembly/AssemblyController.h"
#include "core/assembly/FixedStrategy.h"
#include "core/assembly/ForceReader.h"
#include "core/assembly/LearnedStrategy.h"
#include "core/assembly/OracleMoves.h"
#include "core/device/CancelToken.h"
#include "core/device/SerialRobotLink.h"
#include "core/device/SerialSensorLink.h"
#include "core/learning/ExampleSequence.h"
#include "core/learning/GradingIndices.h"
#include "core/live/TareStore.h"
#include "core/profiles/BatchLock.h"
#include "core/profiles/ProfileStore.h"
#include "core/session/SafeRetract.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"
#include "core/sim/ThesisSensor.h"
#include "core/storage/CalibrationStore.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"

#include <QMetaObject>
#include <QSqlError>
#include <QSqlQuery>

namespace sc::core::session {

namespace {

/// SQLite's data_version of @p db's connection: it differs between two reads on one connection
/// exactly when another connection committed in between.
calibration::Expected<qint64> dataVersion(storage::Database &db)
{
    QSqlQuery q(db.connection());
    if (!q.exec(QStringLiteral("PRAGMA data_version")) || !q.next())
        return calibration::makeError(
            QStringLiteral("cannot read the database's data version: %1").arg(q.lastError().text()),
            db.path());
    return q.value(0).toLongLong();
}

} // namespace

CellWorker::CellWorker(QString databasePath, learning::TuningProfile profile,
                       sim::SimulatedCellConfig simulation, std::shared_ptr<live::WrenchBuffer> wrenches,
                       std::shared_ptr<device::CancelToken> stop, std::shared_ptr<device::CancelToken> eStop)
    : m_databasePath(std::move(databasePath))
    , m_profile(std::move(profile))
    , m_simulation(std::move(simulation))
    , m_wrenches(std::move(wrenches))
    , m_stop(std::move(stop))
    , m_eStop(std::move(eStop))
{ }

CellWorker::~CellWorker()
{
    m_lock.reset();
    // The store's prepared statements live on the database connection: store first.
    m_strategy.reset();
    m_controller.reset();
    m_store.reset();
    m_db.reset();
}

void CellWorker::setState(CellState state, const QString &detail)
{
    m_state = state;
    Q_EMIT stateChanged(state, detail);
}

bool CellWorker::openDatabase()
{
    if (m_db)
        return true;
    if (m_databasePath.isEmpty())
        return true; // in memory only (tests of the worker without storage)
    auto db = storage::Database::open(m_databasePath);
    if (!db) {
        Q_EMIT errorOccurred(db.error().toString());
        return false;
    }
    m_db = std::move(*db);
    // The cell runs the active profile of this database (issue 7); the thesis' when none is stored.
    if (auto active = profiles::ProfileStore(*m_db).active())
        m_profile = active->profile;
    else
        Q_EMIT errorOccurred(active.error().toString());
    m_store = std::make_unique<storage::ExperienceStore>(*m_db);
    m_dataVersion = -1;
    return reloadExperienceIfChanged();
}

bool CellWorker::reloadExperienceIfChanged()
{
    if (!m_db || !m_store)
        return true;
    auto version = dataVersion(*m_db);
    if (!version) {
        Q_EMIT errorOccurred(version.error().toString());
        return false;
    }
    if (*version == m_dataVersion)
        return true;
    if (auto ok = m_store->load(m_experience, &m_visited); !ok) {
        Q_EMIT errorOccurred(ok.error().toString());
        return false;
    }
    m_dataVersion = *version;
    emitExperienceChanged();
    return true;
}

void CellWorker::emitExperienceChanged()
{
    Q_EMIT experienceChanged(static_cast<qint64>(m_experience.sequenceCount()),
                             static_cast<qint64>(m_experience.stateCount()));
}

bool CellWorker::refuseExperienceJob(const QString &action)
{
    QString why;
    if (m_state == CellState::Running || m_state == CellState::Stopping)
        why = QStringLiteral("a batch is running");
    else if (!openDatabase())
        why = QStringLiteral("the database cannot be opened");
    else if (!m_store)
        why = QStringLiteral("this cell keeps no database");
    if (why.isEmpty())
        return false;
    Q_EMIT experienceJobFinished(false, QStringLiteral("%1 refused: %2").arg(action, why));
    return true;
}

void CellWorker::exportExperience(const QString &path, const access::Session &session)
{
    if (refuseExperienceJob(QStringLiteral("experience export")))
        return;
    auto written = m_store->exportCsv(path, session);
    if (!written) {
        Q_EMIT experienceJobFinished(
            false, QStringLiteral("experience export refused: %1").arg(written.error().toString()));
        return;
    }
    Q_EMIT experienceJobFinished(true, QStringLiteral("%1 examples written to %2").arg(*written).arg(path));
}

void CellWorker::importExperience(const QString &path, bool append, const access::Session &session)
{
    if (refuseExperienceJob(QStringLiteral("experience import")) || !reloadExperienceIfChanged())
        return;
    auto read = m_store->importCsv(path,
                                   append ? storage::ExperienceStore::ImportMode::Append
                                          : storage::ExperienceStore::ImportMode::Replace,
                                   session, &m_experience);
    if (!read) {
        Q_EMIT experienceJobFinished(
            false, QStringLiteral("experience import refused: %1").arg(read.error().toString()));
        return;
    }
    emitExperienceChanged();
    Q_EMIT experienceJobFinished(true,
                                 QStringLiteral("%1 examples imported from %2 (%3)")
                                     .arg(*read)
                                     .arg(path,
                                          append ? QStringLiteral("the stored ones kept")
                                                 : QStringLiteral("the stored ones replaced")));
}

void CellWorker::resetExperience(const access::Session &session)
{
    if (refuseExperienceJob(QStringLiteral("experience reset")))
        return;
    const std::size_t before = m_experience.sequenceCount();
    if (auto ok = m_store->reset(session, &m_experience); !ok) {
        Q_EMIT experienceJobFinished(
            false, QStringLiteral("experience reset refused: %1").arg(ok.error().toString()));
        return;
    }
    m_visited.clear();
    emitExperienceChanged();
    Q_EMIT experienceJobFinished(true,
                                 QStringLiteral("experience reset: %1 examples forgotten; the assembly "
                                                "history stays")
                                     .arg(before));
}

void CellWorker::reportExperience()
{
    if (openDatabase() && reloadExperienceIfChanged())
        emitExperienceChanged();
}

calibration::SensorChain CellWorker::activeChain()
{
    // The active calibration is what the cell uses (issue 3); without one that converts element
    // voltages (six fits and M), the sensor's own chain: the simulated cell's thesis sensor.
    if (m_db) {
        auto active = storage::CalibrationStore(*m_db).activeChain(m_simulation.adc);
        if (!active)
            Q_EMIT errorOccurred(active.error().toString());
        else if (*active)
            return **active;
    }
    if (m_simCell)
        return m_simCell->chain();
    // A real sensor with no calibration accepted yet: the thesis' version-2 sensor (Tables VI–XI).
    auto thesis = sim::ThesisSensor::chain(m_simulation.adc);
    if (thesis)
        return *thesis;
    Q_EMIT errorOccurred(thesis.error().toString());
    return m_simCell ? m_simCell->chain() : *sim::ThesisSensor::chain();
}

void CellWorker::connectCell(const CellSettings &settings)
{
    if (m_state == CellState::Running || m_state == CellState::Stopping) {
        Q_EMIT errorOccurred(QStringLiteral("connect refused: a batch is running"));
        return;
    }
    disconnectCell();
    if (!openDatabase()) {
        setState(CellState::Faulted, QStringLiteral("database"));
        return;
    }
    if (settings.kind == CellSettings::Kind::Simulated) {
        auto cell = sim::SimulatedCell::create(m_simulation);
        if (!cell) {
            Q_EMIT errorOccurred(cell.error().toString());
            setState(CellState::Faulted, cell.error().toString());
            return;
        }
        m_simCell = std::move(*cell);
        m_capture = assembly::OracleMoves::measureCapture(m_simCell->config(), m_profile.fz.lower);
        m_robot = std::make_unique<sim::SimulatedRobotLink>(m_simCell);
        m_sensor = std::make_unique<sim::SimulatedSensorLink>(m_simCell);
    } else {
        // The serial ports are created here, on the worker thread that uses them.
        m_robot = std::make_unique<device::SerialRobotLink>(settings.robot);
        m_sensor = std::make_unique<device::SerialSensorLink>(settings.sensor);
    }
    if (auto ok = m_robot->open(); !ok) {
        Q_EMIT errorOccurred(ok.error().toString());
        m_robot.reset();
        m_sensor.reset();
        setState(CellState::Disconnected, ok.error().toString());
        Q_EMIT linkChanged(false, ok.error().toString());
        return;
    }
    if (auto ok = m_sensor->open(); !ok) {
        Q_EMIT errorOccurred(ok.error().toString());
        m_robot->close();
        m_robot.reset();
        m_sensor.reset();
        setState(CellState::Disconnected, ok.error().toString());
        Q_EMIT linkChanged(false, ok.error().toString());
        return;
    }
    m_forces = std::make_unique<assembly::ForceReader>(*m_sensor, activeChain(), m_wrenches.get());
    if (m_db) {
        // The payload first: the stored tare is the residual left once it is modelled.
        if (auto payload = live::TareStore(*m_db).latestPayload(); !payload) {
            Q_EMIT errorOccurred(payload.error().toString());
        } else if (*payload) {
            if (auto compensation = live::PayloadCompensation::create((*payload)->payload); compensation) {
                m_payload = *compensation;
                Q_EMIT payloadChanged(**payload);
            } else {
                Q_EMIT errorOccurred(compensation.error().toString());
            }
        }
    }
    m_forces->setPayload(m_payload);
    if (m_db) {
        // The tare survives restarts: the last one taken, with its date.
        if (auto tare = live::TareStore(*m_db).latest(); tare && *tare) {
            m_forces->setBias((*tare)->bias);
            Q_EMIT tareChanged((*tare)->bias, (*tare)->takenAt);
        }
    }
    buildController();
    const QString description = m_robot->description() + QStringLiteral(" + ") + m_sensor->description();
    Q_EMIT linkChanged(true, description);
    setState(CellState::Idle, description);
}

void CellWorker::disconnectCell()
{
    if (m_state == CellState::Running || m_state == CellState::Stopping)
        return;
    m_controller.reset();
    m_strategy.reset();
    m_forces.reset();
    if (m_sensor)
        m_sensor->close();
    if (m_robot)
        m_robot->close();
    const bool had = m_robot != nullptr;
    m_sensor.reset();
    m_robot.reset();
    m_simCell.reset();
    if (had) {
        Q_EMIT linkChanged(false, QStringLiteral("disconnected"));
        setState(CellState::Disconnected);
    }
}

bool CellWorker::prepareBatch(const BatchRequest &request, const access::Session &session)
{
    if (!m_controller) {
        Q_EMIT errorOccurred(QStringLiteral("start refused: the cell is not connected"));
        return false;
    }
    if (m_state == CellState::EStopped || m_state == CellState::Faulted) {
        Q_EMIT errorOccurred(QStringLiteral("start refused: reset the %1 first").arg(cellStateName(m_state)));
        return false;
    }
    if (m_state == CellState::Running || m_state == CellState::Stopping) {
        Q_EMIT errorOccurred(QStringLiteral("start refused: a batch is running"));
        return false;
    }
    if (auto ok = session.require(access::Permission::RunProduction); !ok) {
        Q_EMIT errorOccurred(ok.error().message);
        return false;
    }
    if (request.strategy != QLatin1String("learned") && request.strategy != QLatin1String("fixed")) {
        Q_EMIT errorOccurred(QStringLiteral("start refused: '%1' is not a strategy").arg(request.strategy));
        return false;
    }
    // Another connection (the CLI, the GUI's panels) may have changed the experience since.
    if (!reloadExperienceIfChanged())
        return false;
    if (request.fresh) {
        if (m_store) {
            if (auto ok = m_store->reset(session, &m_experience); !ok) {
                Q_EMIT errorOccurred(ok.error().message);
                return false;
            }
        } else {
            m_experience.reset();
        }
        m_visited.clear();
        emitExperienceChanged();
    }
    if (m_simCell && (request.part == QLatin1String("plain")) != !m_simCell->config().part.isSpline()) {
        // Another part: a new simulated cell with that part (same robot, PCD, sensor).
        m_simulation.part
            = request.part == QLatin1String("plain") ? sim::PartProfile::plain() : sim::PartProfile::spline();
        m_simulation.errors.seed = request.seed;
        connectCell({});
        if (!m_controller)
            return false;
    }
    if (m_simCell && m_simCell->config().errors.seed != request.seed) {
        m_simulation.errors.seed = request.seed;
        connectCell({});
        if (!m_controller)
            return false;
    }
    if (request.strategy == QLatin1String("learned"))
        m_strategy
            = std::make_unique<assembly::LearnedStrategy>(m_profile, m_experience, m_profile.startMoves.seed);
    else
        m_strategy = std::make_unique<assembly::FixedStrategy>(m_profile);
    if (m_db) {
        // Held for the whole batch: the active profile cannot be changed under it (issue 7).
        auto lock = profiles::BatchLock::acquire(*m_db,
                                                 QStringLiteral("%1 batch of %2 (%3)")
                                                     .arg(request.strategy)
                                                     .arg(request.assemblies)
                                                     .arg(request.part));
        if (!lock) {
            Q_EMIT errorOccurred(lock.error().toString());
            m_strategy.reset();
            return false;
        }
        m_lock = std::make_unique<profiles::BatchLock>(std::move(*lock));
    }
    m_batch = request;
    m_done = 0;
    m_successes = 0;
    m_stopRequested = false;
    m_stop->clear();
    return true;
}

void CellWorker::startBatch(const BatchRequest &request, const access::Session &session)
{
    if (!prepareBatch(request, session))
        return;
    setState(CellState::Running,
             QStringLiteral("%1 × %2, %3").arg(request.assemblies).arg(request.part, request.strategy));
    QMetaObject::invokeMethod(this, &CellWorker::runNext, Qt::QueuedConnection);
}

void CellWorker::step(const BatchRequest &request)
{
    BatchRequest one = request;
    one.assemblies = 1;
    startBatch(one, access::Session::anonymousOperator());
}

assembly::AssemblyResult CellWorker::runOne(int index, std::optional<BatchHalt> &halt)
{
    if (m_simCell) {
        m_simCell->loadPart(static_cast<std::uint64_t>(index));
        if (m_simCell->dislocated())
            m_simCell->resetPcd();
    }
    learning::AssemblyRecord rec = m_controller->run(*m_strategy, index);
    // A robot that was silent at the fault may answer again: get the shaft out then (bounded;
    // an e-stop ends the wait).
    (void)SafeRetract::afterLinkFailure(rec, *m_robot, *m_forces, m_profile,
                                        assembly::AssemblyGeometry::of(m_simulation), SafeRetract::kWaitMs,
                                        m_eStop.get());
    rec.part = m_batch.part;
    rec.seed = m_batch.seed;
    const learning::AssemblyTally tally = learning::GradingIndices::tally(index, rec.moves, m_visited);
    rec.visitedStates = tally.visitedStates;
    rec.newStates = tally.newStates;
    const bool learned = m_batch.strategy == QLatin1String("learned");
    if (m_store) {
        if (auto ok = m_store->persistAssembly(rec, learned ? &m_experience : nullptr); !ok)
            halt = BatchHalt::notSaved(index, ok.error());
    } else if (learned && rec.success) {
        m_experience.addSequence(learning::ExampleSequence::extract(rec.moves));
    }
    assembly::AssemblyResult r
        = assembly::AssemblyResult::of(index, rec, tally, m_profile.gradingExcludeFirst,
                                       static_cast<std::int64_t>(m_experience.stateCount()));
    if (m_simCell) {
        r.oracleMoves = assembly::OracleMoves::count(*m_simCell, m_profile, m_capture).total();
        r.seed = m_batch.seed;
    }
    // The simulated cell re-seats its springs before the next part (above).
    if (!halt)
        halt = BatchHalt::after(index, rec, m_controller->unloadFailure(), m_simCell != nullptr);
    return r;
}

void CellWorker::runNext()
{
    if (m_state != CellState::Running && m_state != CellState::Stopping)
        return;
    if (m_eStop->isCancelled()) {
        finishBatch(assembly::AssemblyController::abortEmergencyStop());
        return;
    }
    if (m_stopRequested || m_stop->isCancelled()) {
        finishBatch(assembly::AssemblyController::abortStopped());
        return;
    }
    std::optional<BatchHalt> halt;
    const assembly::AssemblyResult r = runOne(m_done, halt);
    ++m_done;
    if (r.success)
        ++m_successes;
    Q_EMIT assemblyFinished(r);
    if (halt) {
        Q_EMIT errorOccurred(halt->message);
        finishBatch(halt->message, halt->faultsTheCell() ? CellState::Faulted : CellState::Idle);
        return;
    }
    if (m_batch.assemblies > 0 && m_done >= m_batch.assemblies) {
        finishBatch(QStringLiteral("completed"));
        return;
    }
    QMetaObject::invokeMethod(this, &CellWorker::runNext, Qt::QueuedConnection);
}

void CellWorker::finishBatch(const QString &reason, std::optional<CellState> state)
{
    m_strategy.reset();
    m_lock.reset();
    if (m_eStop->isCancelled())
        setState(CellState::EStopped, reason);
    else
        setState(state.value_or(CellState::Idle), reason);
    Q_EMIT batchFinished(m_done, m_successes, reason);
    emitExperienceChanged(); // the batch's examples
}

void CellWorker::stopBatch()
{
    if (m_state == CellState::Running) {
        m_stopRequested = true;
        setState(CellState::Stopping);
    } else if (m_eStop->isCancelled() && m_state != CellState::EStopped) {
        setState(CellState::EStopped, assembly::AssemblyController::abortEmergencyStop());
    }
}

void CellWorker::reset()
{
    if (m_state == CellState::Running || m_state == CellState::Stopping)
        return;
    m_eStop->clear();
    m_stop->clear();
    if (m_simCell && m_simCell->dislocated())
        m_simCell->resetPcd();
    setState(m_controller ? CellState::Idle : CellState::Disconnected, QStringLiteral("reset"));
}

void CellWorker::jog(const learning::Move &move)
{
    if (!m_robot || m_state != CellState::Idle) {
        Q_EMIT errorOccurred(QStringLiteral("jog refused: the cell is %1").arg(cellStateName(m_state)));
        return;
    }
    auto where = m_robot->where();
    if (!where) {
        Q_EMIT errorOccurred(where.error().toString());
        return;
    }
    cell::Pose target = *where;
    const cell::Pose d = move.delta(m_profile.increments);
    target.x += d.x;
    target.y += d.y;
    target.z += d.z;
    target.theta += d.theta;
    auto moved = m_robot->moveTo(target);
    if (!moved) {
        Q_EMIT errorOccurred(moved.error().toString());
        return;
    }
    // The thresholds hold while jogging too: a jog that crosses one is taken back at once.
    if (auto w = m_forces->read(target.theta); w) {
        const auto crossed
            = [&](double v, const learning::ForceThreshold &t) { return v <= t.lower || v >= t.upper; };
        if (crossed(w->fx(), m_profile.fx) || crossed(w->fy(), m_profile.fy)
            || crossed(w->fz(), m_profile.fz)) {
            (void)m_robot->moveTo(*where);
            Q_EMIT errorOccurred(
                QStringLiteral("jog %1 taken back: a force threshold was crossed (Fx %2, Fy %3, Fz %4 N)")
                    .arg(move.name())
                    .arg(w->fx(), 0, 'f', 1)
                    .arg(w->fy(), 0, 'f', 1)
                    .arg(w->fz(), 0, 'f', 1));
            Q_EMIT poseChanged(*where);
            return;
        }
    }
    Q_EMIT poseChanged(*moved);
}

void CellWorker::setGripperClosed(bool closed)
{
    if (!m_robot || m_state != CellState::Idle) {
        Q_EMIT errorOccurred(QStringLiteral("gripper refused: the cell is %1").arg(cellStateName(m_state)));
        return;
    }
    if (auto ok = m_robot->setGripperClosed(closed); !ok)
        Q_EMIT errorOccurred(ok.error().toString());
}

void CellWorker::home()
{
    if (!m_robot || m_state != CellState::Idle) {
        Q_EMIT errorOccurred(QStringLiteral("home refused: the cell is %1").arg(cellStateName(m_state)));
        return;
    }
    if (auto p = m_robot->home(); p)
        Q_EMIT poseChanged(*p);
    else
        Q_EMIT errorOccurred(p.error().toString());
}

void CellWorker::tare()
{
    if (!m_forces || m_state != CellState::Idle) {
        Q_EMIT errorOccurred(QStringLiteral("tare refused: the cell is %1").arg(cellStateName(m_state)));
        return;
    }
    // The residual bias depends on θ when the payload is modelled (ForceReader::tare()).
    double theta = 0.0;
    if (m_payload.payload().massKg > 0.0) {
        auto where = m_robot->where();
        if (!where) {
            Q_EMIT errorOccurred(QStringLiteral("tare refused: the robot's θ is needed with a payload: %1")
                                     .arg(where.error().toString()));
            return;
        }
        theta = where->theta;
    }
    auto bias = m_forces->tare(64, theta);
    if (!bias) {
        Q_EMIT errorOccurred(bias.error().toString());
        return;
    }
    const QDateTime when = QDateTime::currentDateTimeUtc();
    if (m_db) {
        if (auto saved = live::TareStore(*m_db).save(*bias, when, QStringLiteral("cell")); !saved)
            Q_EMIT errorOccurred(saved.error().toString());
    }
    Q_EMIT tareChanged(*bias, when);
}

void CellWorker::setPayload(const live::Payload &payload, const access::Session &by)
{
    if (m_state == CellState::Running || m_state == CellState::Stopping) {
        Q_EMIT errorOccurred(QStringLiteral("payload refused: a batch is running"));
        return;
    }
    if (auto ok = by.require(access::Permission::EditPayload); !ok) {
        Q_EMIT errorOccurred(QStringLiteral("payload refused: %1").arg(ok.error().message));
        return;
    }
    auto compensation = live::PayloadCompensation::create(payload);
    if (!compensation) {
        Q_EMIT errorOccurred(QStringLiteral("payload refused: %1").arg(compensation.error().toString()));
        return;
    }
    live::PayloadRecord record;
    record.payload = payload;
    record.savedAt = QDateTime::currentDateTimeUtc();
    record.savedBy = by.actor();
    if (openDatabase() && m_db) {
        auto saved = live::TareStore(*m_db).savePayload(payload, by, record.savedAt);
        if (!saved) {
            Q_EMIT errorOccurred(QStringLiteral("payload refused: %1").arg(saved.error().toString()));
            return;
        }
        record = *saved;
    }
    m_payload = *compensation;
    if (m_forces)
        m_forces->setPayload(m_payload);
    Q_EMIT payloadChanged(record);
}

void CellWorker::setProfile(const learning::TuningProfile &profile)
{
    if (m_state == CellState::Running || m_state == CellState::Stopping) {
        Q_EMIT errorOccurred(QStringLiteral("profile change refused: a batch is running on profile %1 v%2")
                                 .arg(m_profile.name)
                                 .arg(m_profile.version));
        return;
    }
    const bool pushLimitChanged = profile.fz.lower != m_profile.fz.lower;
    m_profile = profile;
    if (m_simCell && pushLimitChanged) // how far a push meshes depends on where it stops
        m_capture = assembly::OracleMoves::measureCapture(m_simCell->config(), m_profile.fz.lower);
    if (m_robot && m_forces)
        buildController();
}

void CellWorker::buildController()
{
    m_controller = std::make_unique<assembly::AssemblyController>(
        *m_robot, *m_forces, m_profile, assembly::AssemblyGeometry::of(m_simulation));
    m_controller->setCancelTokens(m_stop.get(), m_eStop.get());
    m_controller->setObserver({[this](const learning::MoveRecord &r) {
                                   Q_EMIT moveRecorded(r);
                                   Q_EMIT poseChanged(r.commanded);
                               },
                               [this](learning::TaskPhase p) { Q_EMIT phaseChanged(p); }});
}

void CellWorker::shutdown()
{
    m_stopRequested = true;
    m_state = CellState::Idle;
    m_lock.reset();
    disconnectCell();
    m_store.reset();
    m_db.reset();
}

} // namespace sc::core::session
