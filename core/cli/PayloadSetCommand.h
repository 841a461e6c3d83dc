#pragma once

#include "core/cli/Command.h"
#include "core/live/PayloadCompensation.h"

#include <optional>

namespace sc::core::cli {

/**
 * @brief `splinecell-cli payload set --mass KG --com X,Y,Z`: stores the payload the cell takes
 * off every reading (engineer level; audited). The centre of mass is given in mm, in the sensor
 * frame, and stored in metres.
 */
class PayloadSetCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("payload"), QStringLiteral("set")}; }
    QString summary() const override
    {
        return QStringLiteral("Store the payload's mass (kg) and centre of mass (mm) (engineer).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;

    /// @brief The payload from the option texts (kg; "X,Y,Z" in mm), or the message naming the
    /// option and the component that is wrong.
    static calibration::Expected<live::Payload> parse(const QString &massText, const QString &comText);
};

} // namespace sc::core::cli
