#include "core/access/AuditLog.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QSqlError>
#include <QSqlQuery>

namespace sc::core::access {

using calibration::makeError;

namespace {

const QString kGenesis = QString(64, QLatin1Char('0'));

void addField(QCryptographicHash &hash, const QString &field)
{
    // Netstring framing: no choice of field contents can make two records hash alike.
    const QByteArray utf8 = field.toUtf8();
    hash.addData(QByteArray::number(utf8.size()));
    hash.addData(QByteArrayView(":"));
    hash.addData(utf8);
    hash.addData(QByteArrayView(","));
}

AuditRecord fromQuery(const QSqlQuery &q)
{
    AuditRecord r;
    r.id = q.value(0).toLongLong();
    r.at = q.value(1).toString();
    r.actor = q.value(2).toString();
    r.actorLevel = q.value(3).toString();
    r.action = q.value(4).toString();
    r.target = q.value(5).toString();
    r.before = q.value(6).toString();
    r.after = q.value(7).toString();
    r.previousHash = q.value(8).toString();
    r.hash = q.value(9).toString();
    return r;
}

const QString kColumns = QStringLiteral(
    "id, at, actor, actor_level, action, target, before_summary, after_summary, prev_hash, hash");

} // namespace

QString AuditLog::computeHash(const AuditRecord &r)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    addField(hash, r.previousHash);
    addField(hash, QString::number(r.id));
    for (const QString *f : {&r.at, &r.actor, &r.actorLevel, &r.action, &r.target, &r.before, &r.after})
        addField(hash, *f);
    return QString::fromLatin1(hash.result().toHex());
}

calibration::Expected<AuditRecord> AuditLog::append(QSqlDatabase &db, const Session &session,
                                                    const QString &action, const QString &target,
                                                    const QString &before, const QString &after)
{
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral("SELECT id, hash FROM audit_log ORDER BY id DESC LIMIT 1")))
        return makeError(QStringLiteral("cannot read the audit log: ") + q.lastError().text(),
                         db.databaseName());
    AuditRecord r;
    r.previousHash = kGenesis;
    r.id = 1;
    if (q.next()) {
        r.id = q.value(0).toLongLong() + 1;
        r.previousHash = q.value(1).toString();
    }
    q.finish();
    r.at = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    r.actor = session.actor();
    r.actorLevel = session.accessControlOff ? QStringLiteral("(off)") : toString(session.level);
    r.action = action;
    r.target = target;
    r.before = before;
    r.after = after;
    r.hash = computeHash(r);

    q.prepare(QStringLiteral("INSERT INTO audit_log (") + kColumns
              + QStringLiteral(") VALUES (?,?,?,?,?,?,?,?,?,?)"));
    for (const QVariant &v : {QVariant(r.id), QVariant(r.at), QVariant(r.actor), QVariant(r.actorLevel),
                              QVariant(r.action), QVariant(r.target), QVariant(r.before), QVariant(r.after),
                              QVariant(r.previousHash), QVariant(r.hash)})
        q.addBindValue(v);
    if (!q.exec())
        return makeError(QStringLiteral("cannot append to the audit log: ") + q.lastError().text(),
                         db.databaseName());
    // The head moves with the row, in the same transaction (an upsert both SQLite and PostgreSQL read).
    q.prepare(QStringLiteral("INSERT INTO audit_head (id, last_id, last_hash) VALUES (1, ?, ?) "
                             "ON CONFLICT (id) DO UPDATE SET last_id = excluded.last_id, "
                             "last_hash = excluded.last_hash"));
    q.addBindValue(r.id);
    q.addBindValue(r.hash);
    if (!q.exec())
        return makeError(QStringLiteral("cannot move the audit log's head: ") + q.lastError().text(),
                         db.databaseName());
    return r;
}

calibration::Expected<QList<AuditRecord>> AuditLog::list(QSqlDatabase &db, int limit)
{
    QSqlQuery q(db);
    QString sql = QStringLiteral("SELECT ") + kColumns + QStringLiteral(" FROM audit_log ORDER BY id DESC");
    if (limit > 0)
        sql += QStringLiteral(" LIMIT %1").arg(limit);
    if (!q.exec(sql))
        return makeError(QStringLiteral("cannot read the audit log: ") + q.lastError().text(),
                         db.databaseName());
    QList<AuditRecord> out;
    while (q.next())
        out.append(fromQuery(q));
    return out;
}

calibration::Expected<AuditVerification> AuditLog::verify(QSqlDatabase &db)
{
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT ") + kColumns + QStringLiteral(" FROM audit_log ORDER BY id")))
        return makeError(QStringLiteral("cannot read the audit log: ") + q.lastError().text(),
                         db.databaseName());
    AuditVerification v;
    QString previous = kGenesis;
    qint64 expectedId = 1;
    while (q.next()) {
        const AuditRecord r = fromQuery(q);
        ++v.records;
        QString problem;
        if (r.id != expectedId)
            problem = QStringLiteral("row id %1 follows %2: a row was removed or inserted")
                          .arg(r.id)
                          .arg(expectedId - 1);
        else if (r.previousHash != previous)
            problem = QStringLiteral("its previous-hash does not match the row before it");
        else if (computeHash(r) != r.hash)
            problem = QStringLiteral("its contents do not match its hash: the row was edited");
        if (!problem.isEmpty()) {
            v.ok = false;
            v.firstBadId = r.id;
            v.problem = problem;
            return v;
        }
        previous = r.hash;
        expectedId = r.id + 1;
    }
    v.headHash = previous;
    // The chain cannot see its own end: the head says where it was.
    QSqlQuery h(db);
    if (!h.exec(QStringLiteral("SELECT last_id, last_hash FROM audit_head WHERE id = 1")))
        return makeError(QStringLiteral("cannot read the audit log's head: ") + h.lastError().text(),
                         db.databaseName());
    const qint64 lastId = expectedId - 1;
    if (!h.next()) {
        if (lastId > 0) {
            v.ok = false;
            v.firstBadId = lastId;
            v.problem
                = QStringLiteral("the log has %1 row(s) but no head record: it was removed").arg(lastId);
        }
        return v;
    }
    const qint64 headId = h.value(0).toLongLong();
    const QString headHash = h.value(1).toString();
    if (lastId < headId) {
        v.ok = false;
        v.firstBadId = lastId + 1;
        v.problem = QStringLiteral("the log ends at row %1 but its head records row %2: the newest %3 row(s) "
                                   "were removed")
                        .arg(lastId)
                        .arg(headId)
                        .arg(headId - lastId);
    } else if (lastId > headId) {
        v.ok = false;
        v.firstBadId = headId + 1;
        v.problem
            = QStringLiteral("rows after %1, the head's row, were added without moving the head").arg(headId);
    } else if (headHash != previous) {
        v.ok = false;
        v.firstBadId = lastId;
        v.problem = QStringLiteral("its hash is not the one the log's head records");
    }
    return v;
}

} // namespace sc::core::access
