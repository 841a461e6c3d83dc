#include "ui/PanelCatalogue.h"

#include "ui/DatabasePanel.h"

namespace sc::ui {

std::vector<Panel *> PanelCatalogue::create(const AppContext &context)
{
    std::vector<Panel *> panels;
    panels.push_back(new DatabasePanel(context));
    return panels;
}

} // namespace sc::ui
