#include "core/cli/CalibrateCouplingCommand.h"

#include "calibration/CalibrationReport.h"
#include "calibration/SensorGeometry.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

using namespace sc::calibration;

void CalibrateCouplingCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("GEOMETRY.json"),
                                 QStringLiteral("Sensor geometry document."));
}

int CalibrateCouplingCommand::run(const QCommandLineParser &, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("calibrate coupling: expected one GEOMETRY.json"));
        return kExitUsage;
    }
    auto g = SensorGeometry::fromJsonFile(positional.first());
    if (!g) {
        out.error(g.error());
        return kExitFailure;
    }
    if (CouplingMatrix::fromGeometry(*g).rank() < 6) {
        out.error(
            makeError(QStringLiteral("the rods do not determine a wrench: the coupling matrix is singular"),
                      positional.first()));
        return kExitFailure;
    }
    if (out.json()) {
        out.document(CalibrationReport::coupling(*g));
    } else {
        for (const QString &line : CalibrationReport::couplingText(*g))
            out.text(line);
    }
    return kExitOk;
}

} // namespace sc::core::cli
