#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate coupling`: Coupling matrix of a sensor geometry (App. A): matrix, inverse,
 * condition number, axis range and resolution.
 */
class CalibrateCouplingCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("calibrate"), QStringLiteral("coupling")}; }
    QString summary() const override
    {
        return QStringLiteral("Coupling matrix of a sensor geometry (App. A): matrix, inverse, condition "
                              "number, axis range and resolution.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
