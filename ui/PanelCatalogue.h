#pragma once

#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <vector>

namespace sc::ui {

/**
 * @brief Creates every panel of the main window, in navigation order. A new panel is one class
 * plus one line here; the navigation, the View menu and the screenshot mode pick it up.
 */
class PanelCatalogue
{
public:
    static std::vector<Panel *> create(const AppContext &context);
};

} // namespace sc::ui
