#include "core/storage/DatabaseBackup.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QUuid>

namespace sc::core::storage {

using calibration::makeError;

namespace {

/// quick_check and the schema version of the file at @p path, on a read-only connection of its own.
calibration::Expected<int> checkCopy(const QString &path)
{
    const QString name
        = QStringLiteral("splinecell-backup-check-") + QUuid::createUuid().toString(QUuid::WithoutBraces);
    calibration::Expected<int> result = makeError(QStringLiteral("the copy could not be opened"), path);
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        if (db.open()) {
            QSqlQuery q(db);
            if (!q.exec(QStringLiteral("PRAGMA quick_check")) || !q.next())
                result = makeError(QStringLiteral("the copy cannot be checked: %1").arg(q.lastError().text()),
                                   path);
            else if (const QString verdict = q.value(0).toString(); verdict != QLatin1String("ok"))
                result = makeError(QStringLiteral("the copy is damaged: %1").arg(verdict), path);
            else if (!q.exec(QStringLiteral("SELECT MAX(version) FROM schema_version")) || !q.next())
                result = makeError(
                    QStringLiteral("the copy has no schema version: %1").arg(q.lastError().text()), path);
            else
                result = q.value(0).toInt();
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return result;
}

} // namespace

calibration::Expected<DatabaseBackup::Written> DatabaseBackup::write(Database &source, const QString &target)
{
    const QFileInfo info(target);
    const QString absolute = info.absoluteFilePath();
    if (info.exists())
        return makeError(
            QStringLiteral("already exists: a backup never overwrites a file; choose another name"),
            absolute);
    if (!info.absoluteDir().exists())
        return makeError(QStringLiteral("its folder does not exist"), absolute);
    if (absolute == QFileInfo(source.path()).absoluteFilePath())
        return makeError(QStringLiteral("is the database itself"), absolute);

    const QString partial
        = absolute + QStringLiteral(".partial-") + QUuid::createUuid().toString(QUuid::Id128);
    const auto discard = [&partial] { QFile::remove(partial); };
    QSqlQuery q(source.connection());
    if (!q.prepare(QStringLiteral("VACUUM INTO ?"))) {
        return makeError(QStringLiteral("cannot prepare the copy: %1").arg(q.lastError().text()),
                         source.path());
    }
    q.addBindValue(partial);
    if (!q.exec()) {
        discard();
        return makeError(QStringLiteral("cannot be written: %1").arg(q.lastError().text()), absolute);
    }
    q.finish();
    auto version = checkCopy(partial);
    if (!version) {
        discard();
        calibration::Error e = version.error();
        e.file = absolute;
        return e;
    }
    if (!QFile::rename(partial, absolute)) {
        discard();
        return makeError(QStringLiteral("cannot be written (the name was taken meanwhile?)"), absolute);
    }
    return Written {absolute, QFileInfo(absolute).size(), *version};
}

} // namespace sc::core::storage
