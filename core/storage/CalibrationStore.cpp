#include "core/storage/CalibrationStore.h"

#include "core/access/AuditLog.h"
#include "core/access/Permission.h"

#include <QJsonDocument>
#include <QJsonParseError>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include <cmath>

namespace sc::core::storage {

using calibration::CalibrationDocument;
using calibration::Expected;
using calibration::makeError;

namespace {

const QString kColumns = QStringLiteral(
    "id, sensor_serial, version, accepted_at, accepted_by, technician, within_tolerance, is_active");

Expected<void> exec(QSqlQuery &q, const QString &what)
{
    if (!q.exec())
        return makeError(QStringLiteral("cannot %1: %2").arg(what, q.lastError().text()));
    return {};
}

StoredCalibrationInfo infoFrom(const QSqlQuery &q)
{
    StoredCalibrationInfo i;
    i.id = q.value(0).toLongLong();
    i.sensorSerial = q.value(1).toString();
    i.version = q.value(2).toInt();
    i.acceptedAt = QDateTime::fromString(q.value(3).toString(), Qt::ISODate);
    i.acceptedBy = q.value(4).toString();
    i.technician = q.value(5).toString();
    i.withinTolerance = q.value(6).toInt() != 0;
    i.active = q.value(7).toInt() != 0;
    return i;
}

QVariant nullable(double v)
{
    return std::isfinite(v) ? QVariant(v) : QVariant();
}

} // namespace

Migration CalibrationStore::migration()
{
    // Portable SQL (QSQLITE and QPSQL): ids are assigned by the store inside its transaction,
    // the active flag is a column with a partial unique index, so at most one row is active.
    return Migration {
        2,
        QStringLiteral("calibrations"),
        {QStringLiteral(
             "CREATE TABLE calibrations (id INTEGER PRIMARY KEY, sensor_serial VARCHAR(128) NOT NULL, "
             "version INTEGER NOT NULL, accepted_at VARCHAR(32) NOT NULL, accepted_by VARCHAR(128) NOT NULL, "
             "technician VARCHAR(128) NOT NULL, calibrated_at VARCHAR(32) NOT NULL, origin VARCHAR(64) NOT "
             "NULL, "
             "within_tolerance INTEGER NOT NULL, is_active INTEGER NOT NULL DEFAULT 0, document TEXT NOT "
             "NULL, "
             "UNIQUE (sensor_serial, version))"),
         QStringLiteral(
             "CREATE UNIQUE INDEX calibrations_one_active ON calibrations (is_active) WHERE is_active = 1"),
         QStringLiteral(
             "CREATE TABLE calibration_points (calibration_id INTEGER NOT NULL REFERENCES calibrations (id) "
             "ON DELETE CASCADE, element INTEGER NOT NULL, row_index INTEGER NOT NULL, load_n DOUBLE "
             "PRECISION NOT NULL, volts DOUBLE PRECISION NOT NULL, residual_v DOUBLE PRECISION, "
             "is_outlier INTEGER NOT NULL, is_excluded INTEGER NOT NULL, "
             "PRIMARY KEY (calibration_id, element, row_index))")}};
}

Expected<StoredCalibrationInfo> CalibrationStore::accept(const CalibrationDocument &doc,
                                                         const access::Session &by, bool activate)
{
    if (auto ok = by.require(access::Permission::AcceptCalibration); !ok)
        return ok.error();
    const QString acceptedBy = by.actor();
    // The document's own faults name its fields; the caller knows which file it came from.
    if (auto ok = doc.acceptable(activate); !ok)
        return ok.error();
    bool withinTolerance = !doc.elements.empty();
    for (const auto &f : doc.elements)
        withinTolerance = withinTolerance && f.withinTolerance;

    StoredCalibrationInfo info;
    info.sensorSerial = doc.sensorSerial.trimmed();
    info.acceptedAt = QDateTime::currentDateTimeUtc();
    info.acceptedBy = acceptedBy;
    info.technician = doc.technician;
    info.active = activate;
    info.withinTolerance = withinTolerance;
    const QString json = QString::fromUtf8(QJsonDocument(doc.toJson()).toJson(QJsonDocument::Compact));

    auto result = m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        q.prepare(
            QStringLiteral("SELECT COALESCE(MAX(version), 0) FROM calibrations WHERE sensor_serial = ?"));
        q.addBindValue(info.sensorSerial);
        if (auto ok = exec(q, QStringLiteral("read the versions")); !ok)
            return ok;
        q.next();
        info.version = q.value(0).toInt() + 1;
        if (!q.exec(QStringLiteral("SELECT COALESCE(MAX(id), 0) FROM calibrations")) || !q.next())
            return makeError(QStringLiteral("cannot read the ids: ") + q.lastError().text());
        info.id = q.value(0).toLongLong() + 1;
        QString before = QStringLiteral("no calibration active");
        if (q.exec(QStringLiteral("SELECT id FROM calibrations WHERE is_active = 1")) && q.next())
            before = QStringLiteral("calibration %1 active").arg(q.value(0).toLongLong());
        if (activate && !q.exec(QStringLiteral("UPDATE calibrations SET is_active = 0 WHERE is_active = 1")))
            return makeError(QStringLiteral("cannot clear the active flag: ") + q.lastError().text());

        q.prepare(
            QStringLiteral("INSERT INTO calibrations (id, sensor_serial, version, accepted_at, accepted_by, "
                           "technician, calibrated_at, origin, within_tolerance, is_active, document) "
                           "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
        q.addBindValue(info.id);
        q.addBindValue(info.sensorSerial);
        q.addBindValue(info.version);
        q.addBindValue(info.acceptedAt.toString(Qt::ISODateWithMs));
        q.addBindValue(acceptedBy);
        q.addBindValue(doc.technician);
        q.addBindValue(doc.date.isValid() ? doc.date.toUTC().toString(Qt::ISODate) : QString());
        q.addBindValue(doc.origin);
        q.addBindValue(withinTolerance ? 1 : 0);
        q.addBindValue(activate ? 1 : 0);
        q.addBindValue(json);
        if (auto ok = exec(q, QStringLiteral("store the calibration")); !ok)
            return ok;

        q.prepare(QStringLiteral(
            "INSERT INTO calibration_points (calibration_id, element, row_index, load_n, volts, "
            "residual_v, is_outlier, is_excluded) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"));
        for (const auto &f : doc.elements) {
            for (std::size_t i = 0; i < f.loadsN.size(); ++i) {
                const int row = static_cast<int>(i);
                q.addBindValue(info.id);
                q.addBindValue(f.element);
                q.addBindValue(row);
                q.addBindValue(nullable(f.loadsN[i]));
                q.addBindValue(nullable(i < f.volts.size() ? f.volts[i] : std::nan("")));
                q.addBindValue(nullable(i < f.residuals.size() ? f.residuals[i] : std::nan("")));
                q.addBindValue(f.isOutlier(row) ? 1 : 0);
                q.addBindValue(f.isExcluded(row) ? 1 : 0);
                if (auto ok = exec(q, QStringLiteral("store point %1 of element %2").arg(row).arg(f.element));
                    !ok)
                    return ok;
            }
        }
        auto audit = access::AuditLog::append(db, by, QStringLiteral("calibration.accept"),
                                              QStringLiteral("calibration %1").arg(info.id), before,
                                              QStringLiteral("%1 version %2%3")
                                                  .arg(info.sensorSerial)
                                                  .arg(info.version)
                                                  .arg(activate ? QStringLiteral(", active") : QString()));
        if (!audit)
            return audit.error();
        return {};
    });
    if (!result)
        return makeError(result.error().message, m_db.path());
    return info;
}

Expected<std::vector<StoredCalibrationInfo>> CalibrationStore::list(const QString &serial) const
{
    QSqlQuery q(m_db.connection());
    if (serial.isEmpty()) {
        q.prepare(QStringLiteral("SELECT %1 FROM calibrations ORDER BY id DESC").arg(kColumns));
    } else {
        q.prepare(QStringLiteral("SELECT %1 FROM calibrations WHERE sensor_serial = ? ORDER BY id DESC")
                      .arg(kColumns));
        q.addBindValue(serial);
    }
    if (!q.exec())
        return makeError(QStringLiteral("cannot list calibrations: ") + q.lastError().text(), m_db.path());
    std::vector<StoredCalibrationInfo> out;
    while (q.next())
        out.push_back(infoFrom(q));
    return out;
}

namespace {

Expected<StoredCalibration> loadWhere(const Database &db, const QString &where, const QVariantList &binds,
                                      const QString &what)
{
    QSqlQuery q(db.connection());
    q.prepare(QStringLiteral("SELECT %1, document FROM calibrations WHERE %2").arg(kColumns, where));
    for (const QVariant &b : binds)
        q.addBindValue(b);
    if (!q.exec())
        return makeError(QStringLiteral("cannot read %1: %2").arg(what, q.lastError().text()), db.path());
    if (!q.next())
        return makeError(QStringLiteral("no stored calibration %1").arg(what), db.path());
    StoredCalibration s;
    s.info = infoFrom(q);
    QJsonParseError pe;
    const QJsonDocument json = QJsonDocument::fromJson(q.value(8).toString().toUtf8(), &pe);
    if (pe.error != QJsonParseError::NoError || !json.isObject())
        return makeError(QStringLiteral("stored calibration %1 has a damaged document").arg(what), db.path());
    auto doc = CalibrationDocument::fromJson(json.object(), db.path());
    if (!doc)
        return makeError(QStringLiteral("stored calibration %1: %2").arg(what, doc.error().toString()),
                         db.path());
    s.document = std::move(doc).value();
    return s;
}

} // namespace

Expected<StoredCalibration> CalibrationStore::load(qint64 id) const
{
    return loadWhere(m_db, QStringLiteral("id = ?"), {id}, QStringLiteral("id %1").arg(id));
}

Expected<StoredCalibration> CalibrationStore::loadVersion(const QString &serial, int version) const
{
    return loadWhere(m_db, QStringLiteral("sensor_serial = ? AND version = ?"), {serial, version},
                     QStringLiteral("%1 version %2").arg(serial).arg(version));
}

Expected<std::optional<StoredCalibration>> CalibrationStore::active() const
{
    QSqlQuery q(m_db.connection());
    if (!q.exec(QStringLiteral("SELECT id FROM calibrations WHERE is_active = 1")))
        return makeError(QStringLiteral("cannot read the active calibration: ") + q.lastError().text(),
                         m_db.path());
    if (!q.next())
        return std::optional<StoredCalibration> {};
    auto s = load(q.value(0).toLongLong());
    if (!s)
        return s.error();
    return std::optional<StoredCalibration>(std::move(s).value());
}

Expected<std::optional<calibration::SensorChain>>
CalibrationStore::activeChain(calibration::SensorChain::Adc adc) const
{
    auto stored = active();
    if (!stored)
        return stored.error();
    if (!*stored)
        return std::optional<calibration::SensorChain> {};
    const auto &doc = (*stored)->document;
    if (doc.elements.size() != calibration::SensorChain::kElements || !doc.couplingMatrix)
        return std::optional<calibration::SensorChain> {};
    if (auto ok = doc.effectiveVoltageMatrix(); !ok) // stored before the check existed, say
        return makeError(QStringLiteral("the active calibration %1 cannot convert readings: %2")
                             .arg((*stored)->info.id)
                             .arg(ok.error().message),
                         m_db.path());
    std::array<calibration::ElementFit, calibration::SensorChain::kElements> fits;
    std::copy(doc.elements.begin(), doc.elements.end(), fits.begin());
    auto chain = calibration::SensorChain::create(fits, *doc.couplingMatrix, adc);
    if (!chain)
        return makeError(QStringLiteral("the active calibration %1 cannot convert readings: %2")
                             .arg((*stored)->info.id)
                             .arg(chain.error().message),
                         m_db.path());
    return std::optional<calibration::SensorChain>(std::move(chain).value());
}

Expected<void> CalibrationStore::activate(qint64 id, const access::Session &by)
{
    if (auto ok = by.require(access::Permission::AcceptCalibration); !ok)
        return ok.error();
    auto stored = load(id);
    if (!stored)
        return stored.error();
    if (auto ok = stored->document.effectiveVoltageMatrix(); !ok)
        return makeError(
            QStringLiteral("cannot make calibration %1 active: %2").arg(id).arg(ok.error().message),
            m_db.path());
    auto result = m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        QString before = QStringLiteral("no calibration active");
        if (q.exec(QStringLiteral("SELECT id FROM calibrations WHERE is_active = 1")) && q.next())
            before = QStringLiteral("calibration %1 active").arg(q.value(0).toLongLong());
        if (!q.exec(QStringLiteral("UPDATE calibrations SET is_active = 0 WHERE is_active = 1")))
            return makeError(QStringLiteral("cannot clear the active flag: ") + q.lastError().text());
        q.prepare(QStringLiteral("UPDATE calibrations SET is_active = 1 WHERE id = ?"));
        q.addBindValue(id);
        if (auto ok = exec(q, QStringLiteral("activate calibration %1").arg(id)); !ok)
            return ok;
        auto audit = access::AuditLog::append(
            db, by, QStringLiteral("calibration.activate"), QStringLiteral("calibration %1").arg(id), before,
            QStringLiteral("%1 version %2 active").arg(stored->info.sensorSerial).arg(stored->info.version));
        if (!audit)
            return audit.error();
        return {};
    });
    if (!result)
        return makeError(result.error().message, m_db.path());
    return {};
}

} // namespace sc::core::storage
