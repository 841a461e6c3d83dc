#include "core/cli/CommandCatalogue.h"

#include "core/cli/DbCheckCommand.h"

namespace sc::core::cli {

std::vector<std::unique_ptr<Command>> CommandCatalogue::all()
{
    std::vector<std::unique_ptr<Command>> c;
    c.push_back(std::make_unique<DbCheckCommand>());
    return c;
}

} // namespace sc::core::cli
