#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli audit verify`: walks the audit log's hash chain; exit 1 and the first
 * bad row when it is broken.
 */
class AuditVerifyCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("audit"), QStringLiteral("verify")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Verify the audit log's hash chain (detects edited, inserted or removed rows).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
