#pragma once

#include "core/cli/CliOutput.h"

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

namespace sc::core::cli {

/**
 * @brief One `splinecell-cli <words> [options]` command, e.g. words "db check".
 *
 * The application adds --help and --json to every command's parser; configure() adds the
 * command's own options and positional arguments; run() does the work and returns an ExitCode.
 */
class Command
{
public:
    virtual ~Command() = default;

    /// The words that select this command, e.g. {"db", "check"}.
    virtual QStringList words() const = 0;
    /// One line for the command list.
    virtual QString summary() const = 0;
    /// Adds the command's own options and positional arguments (the application adds --help and --json).
    virtual void configure(QCommandLineParser &parser) const = 0;
    /// @p positional holds the arguments after the command words.
    virtual int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) = 0;
};

} // namespace sc::core::cli
