#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli audit list [--limit N]`: the newest audit records first.
 */
class AuditListCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("audit"), QStringLiteral("list")}; }
    QString summary() const override { return QStringLiteral("List the audit log, newest first."); }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
