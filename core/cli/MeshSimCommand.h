#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli mesh-sim`: the thesis' meshing-probability simulation (App. G2,
 * Fig. 7.1, 7.2): a histogram of the rotation (degrees) each attempt needed to mesh.
 */
class MeshSimCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("mesh-sim")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "The thesis' meshing-probability simulation (App. G2, Fig. 7.1/7.2): rotation histogram.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
