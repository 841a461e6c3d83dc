#include "core/profiles/ProfileStore.h"

#include "core/access/AuditLog.h"
#include "core/access/Permission.h"
#include "core/learning/TuningProfileJson.h"
#include "core/learning/TuningProfileValidator.h"
#include "core/profiles/BatchLock.h"

#include <QJsonDocument>
#include <QJsonParseError>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

namespace sc::core::profiles {

using calibration::Expected;
using calibration::makeError;
using learning::TuningProfile;
using learning::TuningProfileJson;

namespace {

const QString kColumns
    = QStringLiteral("id, name, version, description, created_at, created_by, is_active, document");

StoredProfileInfo infoFrom(const QSqlQuery &q)
{
    StoredProfileInfo i;
    i.id = q.value(0).toLongLong();
    i.name = q.value(1).toString();
    i.version = q.value(2).toInt();
    i.description = q.value(3).toString();
    i.createdAt = QDateTime::fromString(q.value(4).toString(), Qt::ISODateWithMs);
    i.createdBy = q.value(5).toString();
    i.active = q.value(6).toInt() != 0;
    return i;
}

Expected<StoredProfile> profileFrom(const QSqlQuery &q, const QString &path)
{
    StoredProfile s;
    s.info = infoFrom(q);
    const QString what = QStringLiteral("profile %1 version %2").arg(s.info.name).arg(s.info.version);
    QJsonParseError pe;
    const QJsonDocument json = QJsonDocument::fromJson(q.value(7).toString().toUtf8(), &pe);
    if (pe.error != QJsonParseError::NoError || !json.isObject())
        return makeError(QStringLiteral("stored %1 has a damaged document").arg(what), path, 0,
                         QStringLiteral("tuning_profiles.document"));
    auto p = TuningProfileJson::fromJson(json.object(), path);
    if (!p)
        return makeError(QStringLiteral("stored %1: %2").arg(what, p.error().message), path, 0,
                         p.error().field);
    s.profile = std::move(p).value();
    return s;
}

QString describe(const StoredProfileInfo &i)
{
    return QStringLiteral("%1 version %2").arg(i.name).arg(i.version);
}

} // namespace

QJsonObject StoredProfileInfo::toJson() const
{
    return QJsonObject {{QStringLiteral("name"), name},
                        {QStringLiteral("version"), version},
                        {QStringLiteral("description"), description},
                        {QStringLiteral("created_at"),
                         createdAt.isValid() ? createdAt.toString(Qt::ISODateWithMs) : QString()},
                        {QStringLiteral("created_by"), createdBy},
                        {QStringLiteral("active"), active},
                        {QStringLiteral("built_in"), builtIn}};
}

storage::Migration ProfileStore::migration()
{
    // Portable SQL (QSQLITE and QPSQL), as CalibrationStore: ids assigned by the store inside its
    // transaction; partial unique indexes keep one active profile and one batch lease per cell.
    return storage::Migration {
        5,
        QStringLiteral("profiles"),
        {QStringLiteral("CREATE TABLE tuning_profiles (id INTEGER PRIMARY KEY, cell VARCHAR(64) NOT NULL "
                        "DEFAULT 'default', name VARCHAR(64) NOT NULL, version INTEGER NOT NULL, "
                        "description TEXT NOT NULL, document TEXT NOT NULL, created_at VARCHAR(32) NOT NULL, "
                        "created_by VARCHAR(128) NOT NULL, is_active INTEGER NOT NULL DEFAULT 0, "
                        "UNIQUE (cell, name, version))"),
         QStringLiteral("CREATE UNIQUE INDEX tuning_profiles_one_active ON tuning_profiles (cell) "
                        "WHERE is_active = 1"),
         QStringLiteral("CREATE TABLE batch_locks (id INTEGER PRIMARY KEY, cell VARCHAR(64) NOT NULL, "
                        "pid BIGINT NOT NULL, host VARCHAR(255) NOT NULL, what TEXT NOT NULL, "
                        "started_at VARCHAR(32) NOT NULL)"),
         QStringLiteral("CREATE UNIQUE INDEX batch_locks_one_per_cell ON batch_locks (cell)")}};
}

Expected<StoredProfileInfo> ProfileStore::save(const TuningProfile &profile, const access::Session &by)
{
    if (auto ok = by.require(access::Permission::EditProfile); !ok)
        return ok.error();
    const auto problems = learning::TuningProfileValidator::validate(profile);
    if (!problems.empty()) {
        calibration::Error e = problems.front();
        e.message = QStringLiteral("profile '%1' is refused: %2").arg(profile.name, e.message);
        return e;
    }
    StoredProfileInfo info;
    info.name = profile.name.trimmed();
    info.description = profile.description;
    info.createdAt = QDateTime::currentDateTimeUtc();
    info.createdBy = by.actor();

    auto result = m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "SELECT COALESCE(MAX(version), 0) FROM tuning_profiles WHERE cell = ? AND name = ?"));
        q.addBindValue(m_cell);
        q.addBindValue(info.name);
        if (!q.exec() || !q.next())
            return makeError(QStringLiteral("cannot read the versions: ") + q.lastError().text());
        info.version = q.value(0).toInt() + 1;
        if (!q.exec(QStringLiteral("SELECT COALESCE(MAX(id), 0) + 1 FROM tuning_profiles")) || !q.next())
            return makeError(QStringLiteral("cannot read the ids: ") + q.lastError().text());
        info.id = q.value(0).toLongLong();
        q.finish();

        TuningProfile stored = profile;
        stored.name = info.name;
        stored.version = info.version;
        const QString json = QString::fromUtf8(
            QJsonDocument(TuningProfileJson::toJson(stored)).toJson(QJsonDocument::Compact));
        q.prepare(
            QStringLiteral("INSERT INTO tuning_profiles (id, cell, name, version, description, document, "
                           "created_at, created_by, is_active) VALUES (?, ?, ?, ?, ?, ?, ?, ?, 0)"));
        q.addBindValue(info.id);
        q.addBindValue(m_cell);
        q.addBindValue(info.name);
        q.addBindValue(info.version);
        q.addBindValue(info.description);
        q.addBindValue(json);
        q.addBindValue(info.createdAt.toString(Qt::ISODateWithMs));
        q.addBindValue(info.createdBy);
        if (!q.exec())
            return makeError(QStringLiteral("cannot store the profile: ") + q.lastError().text());
        auto audit = access::AuditLog::append(
            db, by, QStringLiteral("profile.save"), QStringLiteral("profile %1").arg(info.name),
            info.version > 1 ? QStringLiteral("version %1").arg(info.version - 1) : QStringLiteral("none"),
            QStringLiteral("version %1 (cell %2)").arg(info.version).arg(m_cell));
        if (!audit)
            return audit.error();
        return {};
    });
    if (!result)
        return makeError(result.error().message, m_db.path(), 0, result.error().field);
    return info;
}

Expected<std::vector<StoredProfileInfo>> ProfileStore::list() const
{
    QSqlQuery q(m_db.connection());
    q.prepare(QStringLiteral("SELECT %1 FROM tuning_profiles WHERE cell = ? ORDER BY name, version DESC")
                  .arg(kColumns));
    q.addBindValue(m_cell);
    if (!q.exec())
        return makeError(QStringLiteral("cannot list profiles: ") + q.lastError().text(), m_db.path());
    std::vector<StoredProfileInfo> out;
    while (q.next())
        out.push_back(infoFrom(q));
    return out;
}

Expected<StoredProfile> ProfileStore::get(const QString &name, std::optional<int> version) const
{
    QSqlQuery q(m_db.connection());
    if (version) {
        q.prepare(QStringLiteral("SELECT %1 FROM tuning_profiles WHERE cell = ? AND name = ? AND version = ?")
                      .arg(kColumns));
        q.addBindValue(m_cell);
        q.addBindValue(name);
        q.addBindValue(*version);
    } else {
        q.prepare(QStringLiteral("SELECT %1 FROM tuning_profiles WHERE cell = ? AND name = ? "
                                 "ORDER BY version DESC LIMIT 1")
                      .arg(kColumns));
        q.addBindValue(m_cell);
        q.addBindValue(name);
    }
    if (!q.exec())
        return makeError(QStringLiteral("cannot read profile %1: %2").arg(name, q.lastError().text()),
                         m_db.path());
    if (!q.next())
        return makeError(version ? QStringLiteral("has no profile '%1' version %2").arg(name).arg(*version)
                                 : QStringLiteral("has no profile '%1'").arg(name),
                         m_db.path(), 0, QStringLiteral("name"));
    return profileFrom(q, m_db.path());
}

Expected<StoredProfileInfo> ProfileStore::activate(const QString &name, std::optional<int> version,
                                                   const access::Session &by)
{
    if (auto ok = by.require(access::Permission::ActivateProfile); !ok)
        return ok.error();
    // The built-in thesis default (when nothing is stored under its name) is activated by
    // clearing every stored profile's flag: it is what runs when none is active.
    auto target = getOrBuiltIn(name, version);
    if (!target)
        return target.error();
    const bool builtIn = target->info.builtIn;
    auto leases = BatchLock::liveLeases(m_db, m_cell);
    if (!leases)
        return leases.error();
    if (!leases->empty())
        return makeError(QStringLiteral("cannot activate %1 while a batch runs on cell '%2': %3; stop the "
                                        "batch first")
                             .arg(describe(target->info), m_cell, leases->front().describe()),
                         m_db.path());
    StoredProfileInfo info = target->info;
    auto result = m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        // Checked again inside the transaction: a batch may have started since.
        q.prepare(QStringLiteral("SELECT COUNT(*) FROM batch_locks WHERE cell = ?"));
        q.addBindValue(m_cell);
        if (!q.exec() || !q.next())
            return makeError(QStringLiteral("cannot read the batch locks: ") + q.lastError().text());
        if (q.value(0).toInt() > 0)
            return makeError(QStringLiteral("cannot activate %1: a batch has just started on cell '%2'")
                                 .arg(describe(info), m_cell));
        QString before = QStringLiteral("thesis default (built in)");
        q.prepare(
            QStringLiteral("SELECT name, version FROM tuning_profiles WHERE cell = ? AND is_active = 1"));
        q.addBindValue(m_cell);
        if (q.exec() && q.next())
            before = QStringLiteral("%1 version %2").arg(q.value(0).toString()).arg(q.value(1).toInt());
        q.prepare(
            QStringLiteral("UPDATE tuning_profiles SET is_active = 0 WHERE cell = ? AND is_active = 1"));
        q.addBindValue(m_cell);
        if (!q.exec())
            return makeError(QStringLiteral("cannot clear the active flag: ") + q.lastError().text());
        if (!builtIn) {
            q.prepare(QStringLiteral("UPDATE tuning_profiles SET is_active = 1 WHERE id = ?"));
            q.addBindValue(info.id);
            if (!q.exec())
                return makeError(QStringLiteral("cannot activate the profile: ") + q.lastError().text());
        }
        auto audit = access::AuditLog::append(
            db, by, QStringLiteral("profile.activate"), QStringLiteral("cell %1").arg(m_cell), before,
            builtIn ? QStringLiteral("thesis default (built in)") : describe(info));
        if (!audit)
            return audit.error();
        return {};
    });
    if (!result)
        return makeError(result.error().message, m_db.path());
    info.active = true;
    return info;
}

Expected<StoredProfile> ProfileStore::active() const
{
    QSqlQuery q(m_db.connection());
    q.prepare(
        QStringLiteral("SELECT %1 FROM tuning_profiles WHERE cell = ? AND is_active = 1").arg(kColumns));
    q.addBindValue(m_cell);
    if (!q.exec())
        return makeError(QStringLiteral("cannot read the active profile: ") + q.lastError().text(),
                         m_db.path());
    if (q.next())
        return profileFrom(q, m_db.path());
    StoredProfile p = builtIn();
    p.info.active = true;
    return p;
}

Expected<StoredProfile> ProfileStore::getOrBuiltIn(const QString &name, std::optional<int> version) const
{
    auto stored = get(name, version);
    if (stored)
        return stored;
    StoredProfile p = builtIn();
    if (name != p.info.name || (version && *version != p.info.version))
        return stored;
    // Only when nothing at all is stored under the name: a stored "thesis-default" hides it.
    auto any = get(name);
    if (any)
        return stored;
    auto current = active();
    if (!current)
        return current.error();
    p.info.active = current->info.builtIn;
    return p;
}

StoredProfile ProfileStore::builtIn()
{
    StoredProfile p;
    p.info.name = p.profile.name;
    p.info.version = p.profile.version;
    p.info.description = p.profile.description;
    p.info.builtIn = true;
    return p;
}

} // namespace sc::core::profiles
