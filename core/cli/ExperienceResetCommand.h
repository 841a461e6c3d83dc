#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli experience reset`: forgets the experience — stored examples and visited
 * states — in one transaction; the assembly history stays (engineer level; audited; refused
 * while a batch runs). `learn --fresh` does the same before its batch.
 */
class ExperienceResetCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("experience"), QStringLiteral("reset")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Forget the stored examples and visited states; keep the assembly history (engineer).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
