#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli payload show`: the payload (gripper and shaft mass and centre of mass)
 * whose weight the cell takes off every reading, with when and by whom it was saved.
 */
class PayloadShowCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("payload"), QStringLiteral("show")}; }
    QString summary() const override
    {
        return QStringLiteral("Show the payload (mass, centre of mass) taken off the sensor's readings.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
