#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli profile diff`: Show the fields that differ between two profiles (stored
 * NAME[@VERSION] or FILE).
 */
class ProfileDiffCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("profile"), QStringLiteral("diff")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Show the fields that differ between two profiles (stored NAME[@VERSION] or FILE).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
