#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli profile activate`: Make a stored tuning profile the active one (engineer).
 */
class ProfileActivateCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("profile"), QStringLiteral("activate")}; }
    QString summary() const override
    {
        return QStringLiteral("Make a stored tuning profile the active one (engineer).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
