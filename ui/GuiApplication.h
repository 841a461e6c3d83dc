#pragma once

#include <QStringList>

namespace sc::ui {

/**
 * @brief What `splinecell` does with its command line: --version, --help, --db FILE,
 * --screenshots DIR; opens the database (refusing a bad file with a message naming it), builds
 * the panels and the main window.
 */
class GuiApplication
{
public:
    /// Creates the application object and runs the GUI (or the screenshot mode); returns the
    /// exit code. --help and --version work without a display.
    static int run(int &argc, char **argv);

    /// Application name, organisation and version, shared by the GUI and the tests.
    static void setApplicationIdentity();
};

} // namespace sc::ui
