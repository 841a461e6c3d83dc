#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate export-ati`: Write a SplineCell calibration as an ATI .cal file.
 */
class CalibrateExportAtiCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("calibrate"), QStringLiteral("export-ati")}; }
    QString summary() const override
    {
        return QStringLiteral("Write a SplineCell calibration as an ATI .cal file.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
