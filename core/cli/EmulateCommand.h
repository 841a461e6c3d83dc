#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli emulate`: serves the Adept controller and sensor DAQ protocols on two
 * pseudo-terminals backed by the simulated cell, with faults on a schedule (--fault) or on
 * command (a line "fault SPEC" on stdin), until SIGINT/SIGTERM, "quit" on stdin or --duration-s.
 */
class EmulateCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("emulate")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Serve the robot and sensor serial protocols on pseudo-terminals (simulated cell, faults).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
