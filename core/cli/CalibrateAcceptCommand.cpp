#include "core/cli/CalibrateAcceptCommand.h"

#include "calibration/CalibrationDocument.h"
#include "core/cli/CliCredentials.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/storage/CalibrationStore.h"

namespace sc::core::cli {

void CalibrateAcceptCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("CAL.json"),
                                 QStringLiteral("Calibration document to store."));
    parser.addOption(
        {QStringLiteral("inactive"), QStringLiteral("Store it without making it the active calibration.")});
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int CalibrateAcceptCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                                CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("calibrate accept: expected one CAL.json"));
        return kExitUsage;
    }
    auto doc = calibration::CalibrationDocument::loadFile(positional.first());
    if (!doc) {
        out.error(doc.error());
        return kExitFailure;
    }
    const bool activate = !parser.isSet(QStringLiteral("inactive"));
    if (auto ok = doc->acceptable(activate); !ok) {
        calibration::Error e = ok.error();
        e.file = positional.first(); // the fault is in this file, not in the database
        out.error(e);
        return kExitFailure;
    }
    auto signedIn = CliCredentials::openAndSignIn(parser, out);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    storage::CalibrationStore store(*db);
    auto info = store.accept(*doc, session, activate);
    if (!info) {
        out.error(info.error());
        return kExitFailure;
    }
    if (out.json()) {
        out.document({{QStringLiteral("id"), info->id},
                      {QStringLiteral("sensor_serial"), info->sensorSerial},
                      {QStringLiteral("version"), info->version},
                      {QStringLiteral("active"), info->active},
                      {QStringLiteral("accepted_by"), info->acceptedBy},
                      {QStringLiteral("within_tolerance"), info->withinTolerance},
                      {QStringLiteral("database"), db->path()}});
    } else {
        out.text(QStringLiteral("stored calibration %1: sensor %2 version %3%4 (by %5)")
                     .arg(info->id)
                     .arg(info->sensorSerial)
                     .arg(info->version)
                     .arg(info->active ? QStringLiteral(", active") : QString())
                     .arg(info->acceptedBy));
        if (!info->withinTolerance && !doc->elements.empty())
            out.text(QStringLiteral("note: at least one element fit is outside its tolerance"));
    }
    return kExitOk;
}

} // namespace sc::core::cli
