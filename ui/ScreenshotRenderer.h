#pragma once

#include "calibration/Expected.h"

#include <QString>
#include <QStringList>

namespace sc::ui {

class MainWindow;

/**
 * @brief `splinecell --screenshots DIR`: renders every panel of the main window to one PNG each
 * (`NN-<panelId>.png`); works under the offscreen platform.
 */
class ScreenshotRenderer
{
public:
    static calibration::Expected<QStringList> render(MainWindow &window, const QString &directory);
};

} // namespace sc::ui
