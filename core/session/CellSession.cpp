#include "core/session/CellSession.h"

#include "core/device/CancelToken.h"
#include "core/session/CellWorker.h"

#include <QMetaObject>
#include <QThread>

namespace sc::core::session {

namespace {

constexpr unsigned long kShutdownWaitMs = 10000; ///< bounded: a retract takes about a second (§7.3.10)

void registerTypes()
{
    qRegisterMetaType<CellState>();
    qRegisterMetaType<CellSettings>();
    qRegisterMetaType<BatchRequest>();
    qRegisterMetaType<learning::TaskPhase>();
    qRegisterMetaType<learning::MoveRecord>();
    qRegisterMetaType<learning::Move>();
    qRegisterMetaType<assembly::AssemblyResult>();
    qRegisterMetaType<cell::Pose>();
    qRegisterMetaType<calibration::Wrench>();
    qRegisterMetaType<access::Session>();
    qRegisterMetaType<live::PayloadRecord>();
}

} // namespace

CellSession::CellSession(Options options, QObject *parent)
    : QObject(parent)
    , m_wrenches(options.wrenches ? options.wrenches : std::make_shared<live::WrenchBuffer>())
    , m_eStop(std::make_shared<device::CancelToken>())
    , m_thread(new QThread(this))
{
    registerTypes();
    m_stop = std::make_shared<device::CancelToken>();
    m_thread->setObjectName(QStringLiteral("splinecell-cell"));
    m_worker = new CellWorker(options.databasePath, options.profile, options.simulation, m_wrenches, m_stop,
                              m_eStop);
    m_worker->moveToThread(m_thread);
    connect(m_worker, &CellWorker::stateChanged, this, [this](CellState state, const QString &detail) {
        m_state = state;
        Q_EMIT stateChanged(state, detail);
    });
    connect(m_worker, &CellWorker::phaseChanged, this, &CellSession::phaseChanged);
    connect(m_worker, &CellWorker::moveRecorded, this, &CellSession::moveRecorded);
    connect(m_worker, &CellWorker::assemblyFinished, this, &CellSession::assemblyFinished);
    connect(m_worker, &CellWorker::batchFinished, this, &CellSession::batchFinished);
    connect(m_worker, &CellWorker::poseChanged, this, &CellSession::poseChanged);
    connect(m_worker, &CellWorker::tareChanged, this, &CellSession::tareChanged);
    connect(m_worker, &CellWorker::payloadChanged, this, &CellSession::payloadChanged);
    connect(m_worker, &CellWorker::linkChanged, this, &CellSession::linkChanged);
    connect(m_worker, &CellWorker::errorOccurred, this, &CellSession::errorOccurred);
    connect(m_worker, &CellWorker::experienceJobFinished, this, &CellSession::experienceJobFinished);
    connect(m_worker, &CellWorker::experienceChanged, this, &CellSession::experienceChanged);
    m_thread->start();
    if (options.connectOnStart)
        connectCell({});
}

CellSession::~CellSession()
{
    // Stop what runs (the controller retracts), then let the worker close its links and its
    // database connection on its own thread and delete itself there; never terminate().
    m_stop->cancel();
    CellWorker *worker = m_worker;
    QMetaObject::invokeMethod(
        worker,
        [worker] {
            worker->shutdown();
            delete worker;
            QThread::currentThread()->quit();
        },
        Qt::QueuedConnection);
    if (!m_thread->wait(kShutdownWaitMs))
        qWarning("splinecell: the cell thread did not end within %lu ms", kShutdownWaitMs);
}

void CellSession::connectCell(const CellSettings &settings)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, settings] { w->connectCell(settings); }, Qt::QueuedConnection);
}

void CellSession::disconnectCell()
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->disconnectCell(); }, Qt::QueuedConnection);
}

void CellSession::startBatch(const BatchRequest &request, const access::Session &session)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, request, session] { w->startBatch(request, session); },
        Qt::QueuedConnection);
}

void CellSession::stop()
{
    // The token makes the assembly in progress end (with a retract) at its next move; the
    // queued call ends the batch between assemblies.
    m_stop->cancel();
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->stopBatch(); }, Qt::QueuedConnection);
}

void CellSession::emergencyStop()
{
    m_eStop->cancel(); // seen at once by the controller and inside guarded moves
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->stopBatch(); }, Qt::QueuedConnection);
}

void CellSession::reset()
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->reset(); }, Qt::QueuedConnection);
}

void CellSession::step(const BatchRequest &request)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, request] { w->step(request); }, Qt::QueuedConnection);
}

void CellSession::jog(const learning::Move &move)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, move] { w->jog(move); }, Qt::QueuedConnection);
}

void CellSession::setGripperClosed(bool closed)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, closed] { w->setGripperClosed(closed); }, Qt::QueuedConnection);
}

void CellSession::home()
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->home(); }, Qt::QueuedConnection);
}

void CellSession::tare()
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->tare(); }, Qt::QueuedConnection);
}

void CellSession::setPayload(const live::Payload &payload, const access::Session &by)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, payload, by] { w->setPayload(payload, by); }, Qt::QueuedConnection);
}

void CellSession::setProfile(const learning::TuningProfile &profile)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, profile] { w->setProfile(profile); }, Qt::QueuedConnection);
}

void CellSession::exportExperience(const QString &path, const access::Session &session)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, path, session] { w->exportExperience(path, session); },
        Qt::QueuedConnection);
}

void CellSession::importExperience(const QString &path, bool append, const access::Session &session)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, path, append, session] { w->importExperience(path, append, session); },
        Qt::QueuedConnection);
}

void CellSession::resetExperience(const access::Session &session)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, session] { w->resetExperience(session); }, Qt::QueuedConnection);
}

void CellSession::reportExperience()
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->reportExperience(); }, Qt::QueuedConnection);
}

} // namespace sc::core::session
