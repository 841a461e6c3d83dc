#include "core/cli/CommandCatalogue.h"

#include "core/cli/AuditListCommand.h"
#include "core/cli/AuditVerifyCommand.h"
#include "core/cli/DbCheckCommand.h"
#include "core/cli/UserAddCommand.h"
#include "core/cli/UserListCommand.h"
#include "core/cli/UserPasswdCommand.h"
#include "core/cli/UserRemoveCommand.h"
#include "core/cli/UserSetLevelCommand.h"

namespace sc::core::cli {

std::vector<std::unique_ptr<Command>> CommandCatalogue::all()
{
    std::vector<std::unique_ptr<Command>> c;
    c.push_back(std::make_unique<DbCheckCommand>());
    c.push_back(std::make_unique<UserListCommand>());
    c.push_back(std::make_unique<UserAddCommand>());
    c.push_back(std::make_unique<UserRemoveCommand>());
    c.push_back(std::make_unique<UserSetLevelCommand>());
    c.push_back(std::make_unique<UserPasswdCommand>());
    c.push_back(std::make_unique<AuditVerifyCommand>());
    c.push_back(std::make_unique<AuditListCommand>());
    return c;
}

} // namespace sc::core::cli
