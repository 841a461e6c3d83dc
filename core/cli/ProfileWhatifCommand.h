#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli profile whatif`: Compare learning curves of a candidate profile and the active one
 * on the same simulated parts.
 */
class ProfileWhatifCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("profile"), QStringLiteral("whatif")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Compare learning curves of a candidate profile and the active one on the same simulated parts.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
