#include "core/storage/Migrator.h"

#include <QDateTime>
#include <QSqlError>
#include <QSqlQuery>

namespace sc::core::storage {

using calibration::makeError;

namespace {

bool hasTable(QSqlDatabase &db, const QString &name)
{
    return db.tables(QSql::Tables).contains(name);
}

} // namespace

Expected<int> Migrator::currentVersion(QSqlDatabase &db)
{
    if (!hasTable(db, QStringLiteral("schema_version")))
        return 0;
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral("SELECT MAX(version) FROM schema_version")))
        return makeError(QStringLiteral("cannot read schema_version: ") + q.lastError().text(),
                         db.databaseName());
    if (!q.next() || q.value(0).isNull())
        return 0;
    const int version = q.value(0).toInt();
    q.finish();
    return version;
}

Expected<int> Migrator::migrate(QSqlDatabase &db, const std::vector<Migration> &migrations)
{
    for (std::size_t i = 1; i < migrations.size(); ++i) {
        if (migrations[i].version <= migrations[i - 1].version)
            return makeError(QStringLiteral("migration list out of order: version %1 follows %2")
                                 .arg(migrations[i].version)
                                 .arg(migrations[i - 1].version));
    }

    QSqlQuery q(db);
    if (!hasTable(db, QStringLiteral("schema_version"))
        && !q.exec(QStringLiteral("CREATE TABLE schema_version (version INTEGER PRIMARY KEY, "
                                  "name VARCHAR(128) NOT NULL, applied_at VARCHAR(32) NOT NULL)")))
        return makeError(QStringLiteral("cannot create schema_version: ") + q.lastError().text(),
                         db.databaseName());

    auto current = currentVersion(db);
    if (!current)
        return current.error();
    const int latest = migrations.empty() ? 0 : migrations.back().version;
    if (*current > latest)
        return makeError(QStringLiteral("database schema version %1 is newer than this SplineCell "
                                        "understands (%2); use a newer SplineCell")
                             .arg(*current)
                             .arg(latest),
                         db.databaseName());

    int applied = 0;
    for (const Migration &m : migrations) {
        if (m.version <= *current)
            continue;
        if (!db.transaction())
            return makeError(QStringLiteral("cannot begin migration %1: ").arg(m.version)
                                 + db.lastError().text(),
                             db.databaseName());
        for (const QString &statement : m.statements) {
            if (!q.exec(statement)) {
                const QString why = q.lastError().text();
                db.rollback();
                return makeError(QStringLiteral("migration %1 (%2) failed: %3 in: %4")
                                     .arg(m.version)
                                     .arg(m.name, why, statement),
                                 db.databaseName());
            }
        }
        q.prepare(QStringLiteral("INSERT INTO schema_version (version, name, applied_at) VALUES (?, ?, ?)"));
        q.addBindValue(m.version);
        q.addBindValue(m.name);
        q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
        const bool recorded = q.exec();
        q.finish();
        if (!recorded || !db.commit()) {
            const QString why = q.lastError().text() + db.lastError().text();
            db.rollback();
            return makeError(QStringLiteral("cannot record migration %1: %2").arg(m.version).arg(why),
                             db.databaseName());
        }
        ++applied;
    }
    return applied;
}

} // namespace sc::core::storage
