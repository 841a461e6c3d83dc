#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate check`: Assembled-sensor check of a loading set against a calibration:
 * per-axis error, cross-talk, fitted 6×6 matrix.
 */
class CalibrateCheckCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("calibrate"), QStringLiteral("check")}; }
    QString summary() const override
    {
        return QStringLiteral("Assembled-sensor check of a loading set against a calibration: per-axis "
                              "error, cross-talk, fitted 6×6 matrix.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
