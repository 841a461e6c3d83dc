#include "ui/PanelCatalogue.h"

#include "ui/AccountsPanel.h"
#include "ui/AuditPanel.h"
#include "ui/ConnectionPanel.h"
#include "ui/CouplingMatrixPanel.h"
#include "ui/DatabasePanel.h"
#include "ui/ElementCalibrationPanel.h"
#include "ui/LearningCurvesPanel.h"
#include "ui/LiveForcePanel.h"
#include "ui/ProductionPanel.h"
#include "ui/TuningPanel.h"

namespace sc::ui {

std::vector<Panel *> PanelCatalogue::create(const AppContext &context)
{
    std::vector<Panel *> panels;
    panels.push_back(new ProductionPanel(context));
    panels.push_back(new LiveForcePanel(context));
    panels.push_back(new ConnectionPanel(context));
    panels.push_back(new LearningCurvesPanel(context));
    panels.push_back(new ElementCalibrationPanel(context));
    panels.push_back(new CouplingMatrixPanel(context));
    panels.push_back(new TuningPanel(context));
    panels.push_back(new AuditPanel(context));
    panels.push_back(new AccountsPanel(context));
    panels.push_back(new DatabasePanel(context));
    return panels;
}

} // namespace sc::ui
