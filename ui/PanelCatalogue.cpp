#include "ui/PanelCatalogue.h"

#include "ui/AccountsPanel.h"
#include "ui/AuditPanel.h"
#include "ui/DatabasePanel.h"

namespace sc::ui {

std::vector<Panel *> PanelCatalogue::create(const AppContext &context)
{
    std::vector<Panel *> panels;
    panels.push_back(new DatabasePanel(context));
    panels.push_back(new AuditPanel(context));
    panels.push_back(new AccountsPanel(context));
    return panels;
}

} // namespace sc::ui
