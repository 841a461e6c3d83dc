#include "core/cli/CommandCatalogue.h"

#include "core/cli/AuditListCommand.h"
#include "core/cli/AuditVerifyCommand.h"
#include "core/cli/CalibrateAcceptCommand.h"
#include "core/cli/CalibrateCheckCommand.h"
#include "core/cli/CalibrateCouplingCommand.h"
#include "core/cli/CalibrateElementsCommand.h"
#include "core/cli/CalibrateExportAtiCommand.h"
#include "core/cli/CalibrateGenerateLoadingCommand.h"
#include "core/cli/CalibrateImportAtiCommand.h"
#include "core/cli/CalibrateListCommand.h"
#include "core/cli/DbBackupCommand.h"
#include "core/cli/DbCheckCommand.h"
#include "core/cli/DbMigrateCommand.h"
#include "core/cli/EmulateCommand.h"
#include "core/cli/ExperienceExportCommand.h"
#include "core/cli/ExperienceImportCommand.h"
#include "core/cli/ExperienceResetCommand.h"
#include "core/cli/ExperienceShowCommand.h"
#include "core/cli/LearnCommand.h"
#include "core/cli/MeshSimCommand.h"
#include "core/cli/PayloadSetCommand.h"
#include "core/cli/PayloadShowCommand.h"
#include "core/cli/ProfileActivateCommand.h"
#include "core/cli/ProfileDiffCommand.h"
#include "core/cli/ProfileListCommand.h"
#include "core/cli/ProfileProposeCommand.h"
#include "core/cli/ProfileSaveCommand.h"
#include "core/cli/ProfileShowCommand.h"
#include "core/cli/ProfileValidateCommand.h"
#include "core/cli/ProfileWhatifCommand.h"
#include "core/cli/ReplayCommand.h"
#include "core/cli/RunCommand.h"
#include "core/cli/SimulateProbeCommand.h"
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
    c.push_back(std::make_unique<DbMigrateCommand>());
    c.push_back(std::make_unique<DbBackupCommand>());
    c.push_back(std::make_unique<UserListCommand>());
    c.push_back(std::make_unique<UserAddCommand>());
    c.push_back(std::make_unique<UserRemoveCommand>());
    c.push_back(std::make_unique<UserSetLevelCommand>());
    c.push_back(std::make_unique<UserPasswdCommand>());
    c.push_back(std::make_unique<AuditVerifyCommand>());
    c.push_back(std::make_unique<AuditListCommand>());
    c.push_back(std::make_unique<CalibrateElementsCommand>());
    c.push_back(std::make_unique<CalibrateCouplingCommand>());
    c.push_back(std::make_unique<CalibrateCheckCommand>());
    c.push_back(std::make_unique<CalibrateImportAtiCommand>());
    c.push_back(std::make_unique<CalibrateExportAtiCommand>());
    c.push_back(std::make_unique<CalibrateAcceptCommand>());
    c.push_back(std::make_unique<CalibrateListCommand>());
    c.push_back(std::make_unique<CalibrateGenerateLoadingCommand>());
    c.push_back(std::make_unique<SimulateProbeCommand>());
    c.push_back(std::make_unique<LearnCommand>());
    c.push_back(std::make_unique<RunCommand>());
    c.push_back(std::make_unique<ExperienceShowCommand>());
    c.push_back(std::make_unique<ExperienceExportCommand>());
    c.push_back(std::make_unique<ExperienceImportCommand>());
    c.push_back(std::make_unique<ExperienceResetCommand>());
    c.push_back(std::make_unique<MeshSimCommand>());
    c.push_back(std::make_unique<EmulateCommand>());
    c.push_back(std::make_unique<ProfileListCommand>());
    c.push_back(std::make_unique<ProfileShowCommand>());
    c.push_back(std::make_unique<ProfileValidateCommand>());
    c.push_back(std::make_unique<ProfileDiffCommand>());
    c.push_back(std::make_unique<ProfileProposeCommand>());
    c.push_back(std::make_unique<ProfileActivateCommand>());
    c.push_back(std::make_unique<ProfileSaveCommand>());
    c.push_back(std::make_unique<ReplayCommand>());
    c.push_back(std::make_unique<ProfileWhatifCommand>());
    c.push_back(std::make_unique<PayloadShowCommand>());
    c.push_back(std::make_unique<PayloadSetCommand>());
    return c;
}

} // namespace sc::core::cli
