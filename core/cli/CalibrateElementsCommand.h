#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli calibrate elements`: Fit each element's calibration points (App. E): slope,
 * intercept, R², non-linearity, outliers.
 */
class CalibrateElementsCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("calibrate"), QStringLiteral("elements")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Fit each element's calibration points (App. E): slope, intercept, R², non-linearity, outliers.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
