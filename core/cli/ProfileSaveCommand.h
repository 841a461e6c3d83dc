#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli profile save`: Store a tuning profile file as the next version of its name
 * (engineer).
 */
class ProfileSaveCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("profile"), QStringLiteral("save")}; }
    QString summary() const override
    {
        return QStringLiteral("Store a tuning profile file as the next version of its name (engineer).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
