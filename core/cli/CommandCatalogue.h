#pragma once

#include "core/cli/Command.h"

#include <memory>
#include <vector>

namespace sc::core::cli {

/**
 * @brief The list of every splinecell-cli command, in the order of the help text. A new
 * command is one class plus one line here.
 */
class CommandCatalogue
{
public:
    /// A new instance of every command, in the order of the help text; the caller owns them.
    static std::vector<std::unique_ptr<Command>> all();
};

} // namespace sc::core::cli
