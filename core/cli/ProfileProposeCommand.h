#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli profile propose`: Propose region edges from the recorded readings and the sensor's
 * noise floor.
 */
class ProfileProposeCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("profile"), QStringLiteral("propose")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Propose region edges from the recorded readings and the sensor's noise floor.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
