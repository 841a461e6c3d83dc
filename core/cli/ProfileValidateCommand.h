#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli profile validate`: Check a tuning profile file field by field.
 */
class ProfileValidateCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("profile"), QStringLiteral("validate")}; }
    QString summary() const override { return QStringLiteral("Check a tuning profile file field by field."); }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
