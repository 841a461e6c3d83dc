#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli learn`: N simulated assemblies with the learned or the fixed strategy
 * on seeded parts, each persisted in one transaction; the issue-5 JSON or a summary table.
 */
class LearnCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("learn")}; }
    QString summary() const override
    {
        return QStringLiteral("Run N simulated assemblies (learned or fixed strategy) and report learning.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
