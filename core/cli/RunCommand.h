#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli run`: assemblies on the real cell over its two serial ports (the Adept
 * controller and the sensor DAQ, App. F, G), with the same report as `learn`.
 */
class RunCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("run")}; }
    QString summary() const override
    {
        return QStringLiteral("Run N assemblies on the cell over its serial ports (same report as learn).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
