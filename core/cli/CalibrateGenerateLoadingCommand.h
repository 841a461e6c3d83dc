#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate generate-loading`: Generate a synthetic loading set from a calibration
 * (documented generator; not a measurement).
 */
class CalibrateGenerateLoadingCommand : public Command
{
public:
    QStringList words() const override
    {
        return {QStringLiteral("calibrate"), QStringLiteral("generate-loading")};
    }
    QString summary() const override
    {
        return QStringLiteral(
            "Generate a synthetic loading set from a calibration (documented generator; not a measurement).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
