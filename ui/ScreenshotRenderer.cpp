#include "ui/ScreenshotRenderer.h"

#include "ui/MainWindow.h"

#include <QApplication>
#include <QDir>
#include <QPixmap>

namespace sc::ui {

calibration::Expected<QStringList> ScreenshotRenderer::render(MainWindow &window, const QString &directory)
{
    QDir dir(directory);
    if (!dir.mkpath(QStringLiteral(".")))
        return calibration::makeError(QStringLiteral("cannot create the folder"), directory);

    window.resize(1280, 800);
    window.show();
    QApplication::processEvents();

    QStringList written;
    const auto &panels = window.panels();
    for (int i = 0; i < int(panels.size()); ++i) {
        Panel *panel = panels[std::size_t(i)];
        window.showPanel(i);
        QApplication::processEvents();
        panel->prepareScreenshot();
        QApplication::processEvents();
        const QString file = dir.filePath(
            QStringLiteral("%1-%2.png").arg(i + 1, 2, 10, QLatin1Char('0')).arg(panel->panelId()));
        if (!window.grab().save(file, "PNG"))
            return calibration::makeError(QStringLiteral("cannot write the screenshot"), file);
        written << file;
    }
    return written;
}

} // namespace sc::ui
