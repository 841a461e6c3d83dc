#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli simulate probe`: the simulated cell at one commanded pose relative to
 * the hole, reached by a vertical descent in 0.1 mm steps from 5 mm above the face (so that
 * wedging and dislocation happen as they would), the sensor tared in free space first.
 * Prints the tared wrench read through the sensor chain, the contact kind and the PCD state.
 */
class SimulateProbeCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("simulate"), QStringLiteral("probe")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Simulated cell at one pose relative to the hole: wrench, contact kind, PCD state.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
