#include "core/cli/CalibrateCheckCommand.h"

#include "calibration/AssembledCheck.h"
#include "calibration/CalibrationReport.h"
#include "calibration/LoadingSetReader.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

using namespace sc::calibration;

void CalibrateCheckCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("LOADING.csv"),
                                 QStringLiteral("Loading set: known loads and six voltages each."));
    parser.addOption({QStringLiteral("calibration"), QStringLiteral("Calibration document to check."),
                      QStringLiteral("CAL.json")});
}

int CalibrateCheckCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                               CliOutput &out)
{
    if (positional.size() != 1 || !parser.isSet(QStringLiteral("calibration"))) {
        out.error(QStringLiteral("calibrate check: expected LOADING.csv --calibration CAL.json"));
        return kExitUsage;
    }
    auto cal = CalibrationDocument::loadFile(parser.value(QStringLiteral("calibration")));
    if (!cal) {
        out.error(cal.error());
        return kExitFailure;
    }
    auto set = LoadingSetReader::readFile(positional.first());
    if (!set) {
        out.error(set.error());
        return kExitFailure;
    }
    auto result = AssembledCheck::run(*set, *cal);
    if (!result) {
        out.error(Error {result.error().message, parser.value(QStringLiteral("calibration")), 0,
                         result.error().field});
        return kExitFailure;
    }
    if (out.json()) {
        QJsonObject o = CalibrationReport::check(*result);
        o.insert(QStringLiteral("loading_set"), positional.first());
        o.insert(QStringLiteral("calibration"), parser.value(QStringLiteral("calibration")));
        out.document(o);
    } else {
        out.text(QStringLiteral("%1 against %2")
                     .arg(positional.first(), parser.value(QStringLiteral("calibration"))));
        for (const QString &line : CalibrationReport::checkText(*result))
            out.text(line);
    }
    return kExitOk;
}

} // namespace sc::core::cli
