#include "core/cli/CalibrateImportAtiCommand.h"

#include "calibration/AtiCalibrationFile.h"
#include "calibration/CalibrationReport.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

using namespace sc::calibration;

void CalibrateImportAtiCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("FILE.cal"), QStringLiteral("ATI calibration file (XML)."));
    parser.addOption({QStringLiteral("save"), QStringLiteral("Save it as a SplineCell calibration document."),
                      QStringLiteral("CAL.json")});
}

int CalibrateImportAtiCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                                   CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("calibrate import-ati: expected one FILE.cal"));
        return kExitUsage;
    }
    auto cal = AtiCalibrationFile::readFile(positional.first());
    if (!cal) {
        out.error(cal.error());
        return kExitFailure;
    }
    QString saved;
    if (parser.isSet(QStringLiteral("save"))) {
        const CalibrationDocument doc = AtiCalibrationFile::toDocument(*cal);
        if (auto ok = doc.saveFile(parser.value(QStringLiteral("save"))); !ok) {
            out.error(ok.error());
            return kExitFailure;
        }
        saved = parser.value(QStringLiteral("save"));
    }
    if (out.json()) {
        QJsonObject o = CalibrationReport::ati(*cal);
        o.insert(QStringLiteral("file"), positional.first());
        if (!saved.isEmpty())
            o.insert(QStringLiteral("saved"), saved);
        out.document(o);
    } else {
        for (const QString &line : CalibrationReport::atiText(*cal))
            out.text(line);
        if (!saved.isEmpty())
            out.text(QStringLiteral("saved %1").arg(saved));
    }
    return kExitOk;
}

} // namespace sc::core::cli
