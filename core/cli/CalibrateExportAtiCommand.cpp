#include "core/cli/CalibrateExportAtiCommand.h"

#include "calibration/AtiCalibrationFile.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

using namespace sc::calibration;

void CalibrateExportAtiCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("CAL.json"),
                                 QStringLiteral("SplineCell calibration document."));
    parser.addPositionalArgument(QStringLiteral("OUT.cal"), QStringLiteral("ATI calibration file to write."));
}

int CalibrateExportAtiCommand::run(const QCommandLineParser &, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 2) {
        out.error(QStringLiteral("calibrate export-ati: expected CAL.json OUT.cal"));
        return kExitUsage;
    }
    auto doc = CalibrationDocument::loadFile(positional.at(0));
    if (!doc) {
        out.error(doc.error());
        return kExitFailure;
    }
    QString warning;
    auto cal = AtiCalibrationFile::fromDocument(*doc, &warning);
    if (!cal) {
        out.error(Error {cal.error().message, positional.at(0), 0, {}});
        return kExitFailure;
    }
    if (auto ok = AtiCalibrationFile::writeFile(*cal, positional.at(1)); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    if (!warning.isEmpty())
        out.progress(QStringLiteral("splinecell-cli: note: %1\n").arg(warning));
    if (out.json())
        out.document({{QStringLiteral("written"), positional.at(1)},
                      {QStringLiteral("serial"), cal->serial},
                      {QStringLiteral("units"), QStringLiteral("N, N-m, m")},
                      {QStringLiteral("warning"), warning}});
    else
        out.text(QStringLiteral("wrote %1 (ATI layout, UserAxis rows in N and N-m per volt)")
                     .arg(positional.at(1)));
    return kExitOk;
}

} // namespace sc::core::cli
