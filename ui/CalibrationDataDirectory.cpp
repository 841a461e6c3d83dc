#include "ui/CalibrationDataDirectory.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace sc::ui {

QString CalibrationDataDirectory::path()
{
    QStringList candidates;
    const QString env = qEnvironmentVariable("SPLINECELL_CALIBRATION_DATA");
    if (!env.isEmpty())
        candidates << env;
    if (QCoreApplication::instance())
        candidates << QCoreApplication::applicationDirPath()
                + QStringLiteral("/../share/splinecell/calibration");
    for (const QString &dir : QStandardPaths::standardLocations(QStandardPaths::GenericDataLocation))
        candidates << dir + QStringLiteral("/splinecell/calibration");
    const QString source = qEnvironmentVariable("SPLINECELL_SOURCE_DIR");
    if (!source.isEmpty())
        candidates << source + QStringLiteral("/calibration/data");
    // A build that runs from its build folder finds the data in its source tree (ui/CMakeLists.txt).
    candidates << QStringLiteral(SPLINECELL_SOURCE_CALIBRATION_DATA);

    for (const QString &c : candidates) {
        const QFileInfo info(c);
        if (info.isDir())
            return QDir::cleanPath(info.absoluteFilePath());
    }
    return {};
}

QString CalibrationDataDirectory::file(const QString &fileName)
{
    const QString dir = path();
    if (dir.isEmpty())
        return {};
    const QString f = dir + QLatin1Char('/') + fileName;
    return QFileInfo::exists(f) ? f : QString();
}

} // namespace sc::ui
