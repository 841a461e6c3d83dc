#include "core/cli/RunCommand.h"

#include "core/assembly/AssemblyController.h"
#include "core/assembly/FixedStrategy.h"
#include "core/assembly/ForceReader.h"
#include "core/assembly/LearnedStrategy.h"
#include "core/cli/CampaignReportOutput.h"
#include "core/cli/CliCredentials.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/device/DaqProtocol.h"
#include "core/device/SerialRobotLink.h"
#include "core/device/SerialSensorLink.h"
#include "core/learning/GradingIndices.h"
#include "core/profiles/BatchLock.h"
#include "core/profiles/ProfileStore.h"
#include "core/session/BatchHalt.h"
#include "core/session/SafeRetract.h"
#include "core/sim/ThesisSensor.h"
#include "core/storage/CalibrationStore.h"
#include "core/storage/ExperienceStore.h"

#include <unordered_set>

namespace sc::core::cli {

void RunCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("robot-port"), QStringLiteral("Serial port of the Adept controller."),
                      QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("sensor-port"), QStringLiteral("Serial port of the sensor DAQ."),
                      QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("assemblies"), QStringLiteral("Number of assemblies (1..100000)."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("strategy"), QStringLiteral("learned (default) or fixed."),
                      QStringLiteral("learned|fixed"), QStringLiteral("learned")});
    parser.addOption({QStringLiteral("mode"), QStringLiteral("Sensor DAQ mode: polled (App. B4) or stream."),
                      QStringLiteral("polled|stream"), QStringLiteral("polled")});
    parser.addOption({QStringLiteral("robot-baud"), QStringLiteral("Robot baud rate (default 9600)."),
                      QStringLiteral("BAUD"), QStringLiteral("9600")});
    parser.addOption({QStringLiteral("sensor-baud"), QStringLiteral("Sensor baud rate (default 115200)."),
                      QStringLiteral("BAUD"), QStringLiteral("115200")});
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int RunCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("run: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    for (const char *required : {"robot-port", "sensor-port", "assemblies"}) {
        if (!parser.isSet(QString::fromLatin1(required))) {
            out.error(QStringLiteral("run: --%1 is required").arg(QString::fromLatin1(required)));
            return kExitUsage;
        }
    }
    for (const char *port : {"robot-port", "sensor-port"}) {
        if (parser.value(QString::fromLatin1(port)).isEmpty()) {
            out.error(
                QStringLiteral("run: --%1 must name a port, not be empty").arg(QString::fromLatin1(port)));
            return kExitUsage;
        }
    }
    bool ok = false;
    const int n = parser.value(QStringLiteral("assemblies")).toInt(&ok);
    if (!ok || n < 1 || n > 100000) {
        out.error(QStringLiteral("run: --assemblies '%1' must be a whole number from 1 to 100000")
                      .arg(parser.value(QStringLiteral("assemblies"))));
        return kExitUsage;
    }
    const QString strategyName = parser.value(QStringLiteral("strategy"));
    if (strategyName != QLatin1String("learned") && strategyName != QLatin1String("fixed")) {
        out.error(QStringLiteral("run: --strategy must be 'learned' or 'fixed', not '%1'").arg(strategyName));
        return kExitUsage;
    }
    const auto mode = device::DaqProtocol::parseMode(parser.value(QStringLiteral("mode")));
    if (!mode) {
        out.error(QStringLiteral("run: --mode must be polled or stream, not '%1'")
                      .arg(parser.value(QStringLiteral("mode"))));
        return kExitUsage;
    }
    device::SerialRobotSettings robotSettings;
    device::SerialSensorSettings sensorSettings;
    robotSettings.serial.portName = parser.value(QStringLiteral("robot-port"));
    sensorSettings.serial.portName = parser.value(QStringLiteral("sensor-port"));
    sensorSettings.mode = *mode;
    robotSettings.serial.baudRate = parser.value(QStringLiteral("robot-baud")).toInt(&ok);
    const bool robotBaudOk = ok && robotSettings.serial.baudRate > 0;
    sensorSettings.serial.baudRate = parser.value(QStringLiteral("sensor-baud")).toInt(&ok);
    if (!robotBaudOk || !ok || sensorSettings.serial.baudRate <= 0) {
        out.error(QStringLiteral("run: --robot-baud and --sensor-baud must be positive whole numbers"));
        return kExitUsage;
    }

    auto signedIn = CliCredentials::openAndSignIn(parser, out);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    if (auto allowed = session.require(access::Permission::RunProduction); !allowed) {
        out.error(allowed.error());
        return kExitFailure;
    }
    auto active = profiles::ProfileStore(*db).active();
    if (!active) {
        out.error(active.error());
        return kExitFailure;
    }
    const learning::TuningProfile profile = active->profile;

    // The active calibration converts the counts (issue 3); the thesis sensor when none is stored.
    auto stored = storage::CalibrationStore(*db).activeChain();
    if (!stored) {
        out.error(stored.error());
        return kExitFailure;
    }
    std::optional<calibration::SensorChain> chain = *stored;
    if (!chain) {
        auto thesis = sim::ThesisSensor::chain();
        if (!thesis) {
            out.error(thesis.error());
            return kExitFailure;
        }
        chain = *thesis;
    }

    device::SerialRobotLink robot(robotSettings);
    device::SerialSensorLink sensor(sensorSettings);
    if (auto opened = robot.open(); !opened) {
        out.error(QStringLiteral("run: robot: %1").arg(opened.error().toString()));
        return kExitFailure;
    }
    if (auto opened = sensor.open(); !opened) {
        out.error(QStringLiteral("run: sensor: %1").arg(opened.error().toString()));
        return kExitFailure;
    }
    auto lock = profiles::BatchLock::acquire(
        *db, QStringLiteral("run: %1 × %2 on %3").arg(strategyName).arg(n).arg(robot.description()));
    if (!lock) {
        out.error(lock.error());
        return kExitFailure;
    }
    assembly::ForceReader forces(sensor, *chain);
    assembly::AssemblyController controller(robot, forces, profile, assembly::AssemblyGeometry {});
    storage::ExperienceStore store(*db);
    learning::ExperienceBase base;
    std::unordered_set<learning::StateKey> visited;
    if (auto loaded = store.load(base, &visited); !loaded) {
        out.error(loaded.error());
        return kExitFailure;
    }
    const bool learned = strategyName == QLatin1String("learned");
    std::unique_ptr<assembly::AssemblyStrategy> strategy;
    if (learned)
        strategy = std::make_unique<assembly::LearnedStrategy>(profile, base, profile.startMoves.seed);
    else
        strategy = std::make_unique<assembly::FixedStrategy>(profile);

    assembly::Campaign::Report report;
    int exit = kExitOk;
    for (int i = 0; i < n; ++i) {
        learning::AssemblyRecord rec = controller.run(*strategy, i);
        // A robot that was silent at the fault may answer again: get the shaft out then.
        if (session::SafeRetract::needed(rec)) {
            out.progress(QStringLiteral("run: the shaft may still be in the hole; waiting up to %1 s for the "
                                        "robot to answer, to retract it\n")
                             .arg(session::SafeRetract::kWaitMs / 1000));
            // On failure the abort reason says so too (JSON, database), not only this line.
            if (!session::SafeRetract::afterLinkFailure(rec, robot, forces, profile,
                                                        assembly::AssemblyGeometry {}))
                out.progress(QStringLiteral("run: the robot did not answer: make the cell safe by hand\n"));
        }
        rec.part = QStringLiteral("spline");
        const learning::AssemblyTally tally = learning::GradingIndices::tally(i, rec.moves, visited);
        rec.visitedStates = tally.visitedStates;
        rec.newStates = tally.newStates;
        if (auto persisted = store.persistAssembly(rec, learned ? &base : nullptr); !persisted) {
            out.error(
                QStringLiteral("run: %1").arg(session::BatchHalt::notSaved(i, persisted.error()).message));
            exit = kExitFailure;
            break;
        }
        // oracle_moves stays 0: the real parts' errors are not known.
        assembly::AssemblyResult r = assembly::AssemblyResult::of(
            i, rec, tally, profile.gradingExcludeFirst, static_cast<std::int64_t>(base.stateCount()));
        report.assemblies.push_back(r);
        // The real cell re-seats no springs: a dislocation ends the run as in the GUI.
        if (const auto halt = session::BatchHalt::after(i, rec, controller.unloadFailure(), false)) {
            out.error(QStringLiteral("run: %1").arg(halt->message));
            exit = kExitFailure;
            break;
        }
    }
    report.summary = assembly::CampaignSummary::of(report.assemblies, profile.gradingExcludeFirst);
    CampaignReportOutput::write(report,
                                QStringLiteral("%1 strategy on %2 + %3, database %4")
                                    .arg(strategyName, robot.description(), sensor.description(), db->path()),
                                profile.gradingExcludeFirst, out);
    robot.close();
    sensor.close();
    return exit;
}

} // namespace sc::core::cli
