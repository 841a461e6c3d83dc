#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate list`: List the calibrations stored in the database.
 */
class CalibrateListCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("calibrate"), QStringLiteral("list")}; }
    QString summary() const override
    {
        return QStringLiteral("List the calibrations stored in the database.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
