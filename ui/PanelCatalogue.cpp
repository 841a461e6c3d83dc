#include "ui/PanelCatalogue.h"

#include "ui/AccountsPanel.h"
#include "ui/AuditPanel.h"
#include "ui/CouplingMatrixPanel.h"
#include "ui/DatabasePanel.h"
#include "ui/ElementCalibrationPanel.h"

namespace sc::ui {

std::vector<Panel *> PanelCatalogue::create(const AppContext &context)
{
    std::vector<Panel *> panels;
    panels.push_back(new ElementCalibrationPanel(context));
    panels.push_back(new CouplingMatrixPanel(context));
    panels.push_back(new AuditPanel(context));
    panels.push_back(new AccountsPanel(context));
    panels.push_back(new DatabasePanel(context));
    return panels;
}

} // namespace sc::ui
