#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate accept`: Store a calibration document in the database as the next version
 * (and make it active).
 */
class CalibrateAcceptCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("calibrate"), QStringLiteral("accept")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Store a calibration document in the database as the next version (and make it active).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
