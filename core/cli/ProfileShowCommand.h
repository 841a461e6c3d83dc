#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli profile show`: Show a stored tuning profile (NAME, NAME@VERSION or --version).
 */
class ProfileShowCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("profile"), QStringLiteral("show")}; }
    QString summary() const override
    {
        return QStringLiteral("Show a stored tuning profile (NAME, NAME@VERSION or --version).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
