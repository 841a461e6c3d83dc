#pragma once

#include "core/cli/Command.h"

#include <QStringList>

#include <memory>
#include <vector>

namespace sc::core::cli {

/**
 * @brief splinecell-cli: picks the command whose words start the argument list, parses its
 * options, runs it. `--help` after any command prints that command's help.
 */
class CliApplication
{
public:
    explicit CliApplication(std::vector<std::unique_ptr<Command>> commands);

    /// @p arguments as from QCoreApplication::arguments() (program name first).
    int run(const QStringList &arguments, CliOutput &out);

private:
    QString usage() const;
    Command *find(const QStringList &args, int &wordCount) const;

    std::vector<std::unique_ptr<Command>> m_commands;
};

} // namespace sc::core::cli
