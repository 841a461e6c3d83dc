#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli replay`: Re-discretise the recorded assemblies with a candidate profile, without
 * moving anything.
 */
class ReplayCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("replay")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Re-discretise the recorded assemblies with a candidate profile, without moving anything.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
