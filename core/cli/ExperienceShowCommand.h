#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli experience show`: what the experience database holds — stored examples
 * (learned from assemblies or imported), the distinct states they cover, the states any
 * assembly visited, and the recorded assemblies.
 */
class ExperienceShowCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("experience"), QStringLiteral("show")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Count the stored examples, the states they cover and the recorded assemblies.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
