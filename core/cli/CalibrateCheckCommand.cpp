#include "core/cli/CalibrateCheckCommand.h"

#include "calibration/AssembledCheck.h"
#include "calibration/CalibrationReport.h"
#include "calibration/LoadingSetReader.h"
#include "core/cli/ExitCode.h"

#include <QJsonArray>

#include <optional>

namespace sc::core::cli {

using namespace sc::calibration;

void CalibrateCheckCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("LOADING.csv"),
                                 QStringLiteral("Loading set: known loads and six voltages each."));
    parser.addOption({QStringLiteral("calibration"), QStringLiteral("Calibration document to check."),
                      QStringLiteral("CAL.json")});
    parser.addOption(
        {QStringLiteral("tolerance"),
         QStringLiteral("Fail (exit 1) when an axis' largest error exceeds PCT % of its full scale."),
         QStringLiteral("PCT")});
}

int CalibrateCheckCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                               CliOutput &out)
{
    if (positional.size() != 1 || !parser.isSet(QStringLiteral("calibration"))) {
        out.error(QStringLiteral("calibrate check: expected LOADING.csv --calibration CAL.json"));
        return kExitUsage;
    }
    std::optional<double> tolerance;
    if (parser.isSet(QStringLiteral("tolerance"))) {
        bool ok = false;
        const double pct = parser.value(QStringLiteral("tolerance")).toDouble(&ok);
        if (!ok || !(pct > 0.0 && pct <= 100.0)) {
            out.error(
                QStringLiteral("calibrate check: --tolerance must be a percentage above 0 and at most 100"));
            return kExitUsage;
        }
        tolerance = pct;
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
    // A script gates on the exit code: the axes beyond the tolerance, if one was given.
    QStringList beyond;
    if (tolerance) {
        for (std::size_t a = 0; a < 6; ++a)
            if (!(result->maxErrorPctFs[a] <= *tolerance)) // NaN (an axis never loaded) fails too
                beyond << QString::fromLatin1(Wrench::kAxisNames[a]);
    }
    if (out.json()) {
        QJsonObject o = CalibrationReport::check(*result);
        o.insert(QStringLiteral("loading_set"), positional.first());
        o.insert(QStringLiteral("calibration"), parser.value(QStringLiteral("calibration")));
        if (tolerance) {
            o.insert(QStringLiteral("tolerance_pct_fs"), *tolerance);
            o.insert(QStringLiteral("within_tolerance"), beyond.isEmpty());
            o.insert(QStringLiteral("axes_beyond_tolerance"), QJsonArray::fromStringList(beyond));
        }
        out.document(o);
    } else {
        out.text(QStringLiteral("%1 against %2")
                     .arg(positional.first(), parser.value(QStringLiteral("calibration"))));
        for (const QString &line : CalibrationReport::checkText(*result))
            out.text(line);
        if (tolerance)
            out.text(beyond.isEmpty() ? QStringLiteral("within %1 %% FS on every axis").arg(*tolerance)
                                      : QStringLiteral("beyond %1 %% FS: %2")
                                            .arg(*tolerance)
                                            .arg(beyond.join(QStringLiteral(", "))));
    }
    if (!beyond.isEmpty()) {
        out.error(Error {QStringLiteral("the largest error exceeds %1 % FS on %2")
                             .arg(*tolerance)
                             .arg(beyond.join(QStringLiteral(", "))),
                         parser.value(QStringLiteral("calibration")),
                         0,
                         {}});
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace sc::core::cli
