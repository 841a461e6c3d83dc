#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate import-ati`: Read an ATI .cal calibration file (and optionally save it as
 * a SplineCell calibration).
 */
class CalibrateImportAtiCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("calibrate"), QStringLiteral("import-ati")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Read an ATI .cal calibration file (and optionally save it as a SplineCell calibration).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
