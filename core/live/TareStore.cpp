#include "core/live/TareStore.h"

#include "calibration/Units.h"
#include "core/access/AuditLog.h"
#include "core/storage/Database.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include <cmath>

namespace sc::core::live {

using calibration::Expected;
using calibration::makeError;

namespace {

QString stamp(const QDateTime &when)
{
    return when.toUTC().toString(Qt::ISODateWithMs);
}

QDateTime parseStamp(const QString &text)
{
    return QDateTime::fromString(text, Qt::ISODateWithMs).toUTC();
}

Expected<void> checkWhenAndActor(const QDateTime &when, const QString &actor)
{
    if (!when.isValid())
        return makeError(QStringLiteral("must be a valid date and time"), {}, 0, QStringLiteral("when"));
    if (actor.trimmed().isEmpty())
        return makeError(QStringLiteral("must name who acted"), {}, 0, QStringLiteral("actor"));
    return {};
}

} // namespace

Expected<TareRecord> TareStore::save(const calibration::Wrench &bias, const QDateTime &when,
                                     const QString &actor)
{
    for (std::size_t i = 0; i < calibration::Wrench::kAxes; ++i) {
        if (!std::isfinite(bias.v[i]))
            return makeError(QStringLiteral("bias must be finite"), {}, 0,
                             QString::fromLatin1(calibration::Wrench::kAxisNames[i]));
    }
    if (auto ok = checkWhenAndActor(when, actor); !ok)
        return ok.error();
    QSqlQuery q(m_db.connection());
    q.prepare(QStringLiteral("INSERT INTO sensor_tares (taken_at, taken_by, fx, fy, fz, mx, my, mz) "
                             "VALUES (?, ?, ?, ?, ?, ?, ?, ?)"));
    q.addBindValue(stamp(when));
    q.addBindValue(actor);
    for (double v : bias.v)
        q.addBindValue(v);
    if (!q.exec())
        return makeError(QStringLiteral("cannot store the tare: %1").arg(q.lastError().text()), m_db.path());
    TareRecord r;
    r.id = q.lastInsertId().toLongLong();
    r.bias = bias;
    r.takenAt = parseStamp(stamp(when));
    r.takenBy = actor;
    return r;
}

Expected<std::optional<TareRecord>> TareStore::latest() const
{
    QSqlQuery q(m_db.connection());
    if (!q.exec(QStringLiteral("SELECT id, taken_at, taken_by, fx, fy, fz, mx, my, mz FROM sensor_tares "
                               "ORDER BY id DESC LIMIT 1")))
        return makeError(QStringLiteral("cannot read the tare: %1").arg(q.lastError().text()), m_db.path());
    if (!q.next())
        return std::optional<TareRecord> {};
    TareRecord r;
    r.id = q.value(0).toLongLong();
    r.takenAt = parseStamp(q.value(1).toString());
    r.takenBy = q.value(2).toString();
    for (int i = 0; i < 6; ++i)
        r.bias.v[static_cast<std::size_t>(i)] = q.value(3 + i).toDouble();
    return std::optional<TareRecord> {r};
}

Expected<PayloadRecord> TareStore::savePayload(const Payload &payload, const access::Session &by,
                                               const QDateTime &when)
{
    if (auto ok = by.require(access::Permission::EditPayload); !ok)
        return ok.error();
    if (auto valid = PayloadCompensation::create(payload); !valid)
        return valid.error();
    if (auto ok = checkWhenAndActor(when, by.actor()); !ok)
        return ok.error();
    auto previous = latestPayload();
    if (!previous)
        return previous.error();
    PayloadRecord r;
    r.payload = payload;
    r.savedAt = parseStamp(stamp(when));
    r.savedBy = by.actor();
    auto result = m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        q.prepare(
            QStringLiteral("INSERT INTO sensor_payloads (saved_at, saved_by, mass_kg, com_x, com_y, com_z) "
                           "VALUES (?, ?, ?, ?, ?, ?)"));
        q.addBindValue(stamp(when));
        q.addBindValue(r.savedBy);
        q.addBindValue(payload.massKg);
        q.addBindValue(payload.comX);
        q.addBindValue(payload.comY);
        q.addBindValue(payload.comZ);
        if (!q.exec())
            return makeError(QStringLiteral("cannot store the payload: %1").arg(q.lastError().text()));
        r.id = q.lastInsertId().toLongLong();
        auto audit = access::AuditLog::append(
            db, by, QStringLiteral("payload.save"), QStringLiteral("sensor payload"),
            *previous ? describePayload((*previous)->payload) : QStringLiteral("none"),
            describePayload(payload));
        if (!audit)
            return audit.error();
        return {};
    });
    if (!result)
        return makeError(result.error().message, m_db.path(), 0, result.error().field);
    return r;
}

Expected<std::optional<PayloadRecord>> TareStore::latestPayload() const
{
    QSqlQuery q(m_db.connection());
    if (!q.exec(
            QStringLiteral("SELECT id, saved_at, saved_by, mass_kg, com_x, com_y, com_z FROM sensor_payloads "
                           "ORDER BY id DESC LIMIT 1")))
        return makeError(QStringLiteral("cannot read the payload: %1").arg(q.lastError().text()),
                         m_db.path());
    if (!q.next())
        return std::optional<PayloadRecord> {};
    PayloadRecord r;
    r.id = q.value(0).toLongLong();
    r.savedAt = parseStamp(q.value(1).toString());
    r.savedBy = q.value(2).toString();
    r.payload.massKg = q.value(3).toDouble();
    r.payload.comX = q.value(4).toDouble();
    r.payload.comY = q.value(5).toDouble();
    r.payload.comZ = q.value(6).toDouble();
    return std::optional<PayloadRecord> {r};
}

storage::Migration TareStore::migration()
{
    return {6,
            QStringLiteral("live"),
            {
                QStringLiteral(
                    "CREATE TABLE sensor_tares (id INTEGER PRIMARY KEY, taken_at VARCHAR(32) NOT NULL, "
                    "taken_by VARCHAR(64) NOT NULL, fx DOUBLE PRECISION NOT NULL, "
                    "fy DOUBLE PRECISION NOT NULL, fz DOUBLE PRECISION NOT NULL, "
                    "mx DOUBLE PRECISION NOT NULL, my DOUBLE PRECISION NOT NULL, "
                    "mz DOUBLE PRECISION NOT NULL)"),
                QStringLiteral(
                    "CREATE TABLE sensor_payloads (id INTEGER PRIMARY KEY, saved_at VARCHAR(32) NOT NULL, "
                    "saved_by VARCHAR(64) NOT NULL, mass_kg DOUBLE PRECISION NOT NULL, "
                    "com_x DOUBLE PRECISION NOT NULL, com_y DOUBLE PRECISION NOT NULL, "
                    "com_z DOUBLE PRECISION NOT NULL)"),
            }};
}

QString TareStore::describePayload(const Payload &payload)
{
    // Millimetres and three decimals of a kilogram: what an engineer reads off a drawing.
    return QStringLiteral("%1 kg at (%2, %3, %4) mm")
        .arg(payload.massKg, 0, 'f', 3)
        .arg(calibration::units::toMm(payload.comX), 0, 'f', 1)
        .arg(calibration::units::toMm(payload.comY), 0, 'f', 1)
        .arg(calibration::units::toMm(payload.comZ), 0, 'f', 1);
}

} // namespace sc::core::live
