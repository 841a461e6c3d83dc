// Tare and payload in a real SQLite file: saved, read back after reopening (survives a
// restart), the latest one wins, bad input refused naming the field.
#include "core/access/AuditLog.h"
#include "core/live/TareStore.h"
#include "core/storage/Database.h"

#include <QSqlDatabase>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace sc::core;
using namespace sc::core::live;
using sc::calibration::Wrench;

namespace {
access::Session engineer(const QString &name)
{
    return access::Session::loggedIn(name, access::AccessLevel::Engineer, QDateTime::currentDateTimeUtc());
}
} // namespace

class TstTareStore : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void survivesReopen()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("live.db"));
        const QDateTime first = QDateTime(QDate(2026, 12, 1), QTime(8, 30, 0, 125), Qt::UTC);
        const QDateTime second = first.addSecs(3600);
        Wrench a;
        a.v = {0.1, -0.2, 11.77, 0.003, -0.004, 0.0005};
        Wrench b;
        b.v = {0.15, -0.25, 11.8, 0.002, -0.001, 0.0};
        {
            auto db = storage::Database::open(path);
            QVERIFY2(db.hasValue(), qPrintable(db ? QString() : db.error().toString()));
            TareStore store(**db);
            auto none = store.latest();
            QVERIFY(none.hasValue());
            QVERIFY(!none->has_value());
            QVERIFY(store.save(a, first, QStringLiteral("tess")).hasValue());
            auto saved = store.save(b, second.toOffsetFromUtc(3600), QStringLiteral("tom"));
            QVERIFY(saved.hasValue());
            QCOMPARE(saved->takenAt, second);
            auto payload
                = store.savePayload({0.8, 0.001, -0.002, -0.07}, engineer(QStringLiteral("tom")), second);
            QVERIFY2(payload.hasValue(), qPrintable(payload ? QString() : payload.error().toString()));
        }
        auto db = storage::Database::open(path);
        QVERIFY(db.hasValue());
        TareStore store(**db);
        auto latest = store.latest();
        QVERIFY(latest.hasValue() && latest->has_value());
        QCOMPARE((*latest)->bias, b); // doubles stored and read back exactly
        QCOMPARE((*latest)->takenAt, second);
        QCOMPARE((*latest)->takenAt.timeSpec(), Qt::UTC);
        QCOMPARE((*latest)->takenBy, QStringLiteral("tom"));
        auto payload = store.latestPayload();
        QVERIFY(payload.hasValue() && payload->has_value());
        QCOMPARE((*payload)->payload, (Payload {0.8, 0.001, -0.002, -0.07}));
        QCOMPARE((*payload)->savedBy, QStringLiteral("tom"));
    }

    void refused_data()
    {
        QTest::addColumn<int>("axis");
        QTest::addColumn<bool>("validDate");
        QTest::addColumn<QString>("actor");
        QTest::addColumn<QString>("field");
        QTest::newRow("NaN Fz") << 2 << true << QStringLiteral("tess") << QStringLiteral("Fz");
        QTest::newRow("infinite Mz") << 5 << true << QStringLiteral("tess") << QStringLiteral("Mz");
        QTest::newRow("no date") << -1 << false << QStringLiteral("tess") << QStringLiteral("when");
        QTest::newRow("no actor") << -1 << true << QStringLiteral("  ") << QStringLiteral("actor");
    }

    void refused()
    {
        QFETCH(int, axis);
        QFETCH(bool, validDate);
        QFETCH(QString, actor);
        QFETCH(QString, field);
        QTemporaryDir dir;
        auto db = storage::Database::open(dir.filePath(QStringLiteral("live.db")));
        QVERIFY(db.hasValue());
        TareStore store(**db);
        Wrench w;
        if (axis == 2)
            w.v[2] = std::nan("");
        if (axis == 5)
            w.v[5] = std::numeric_limits<double>::infinity();
        const QDateTime when = validDate ? QDateTime::currentDateTimeUtc() : QDateTime();
        auto saved = store.save(w, when, actor);
        QVERIFY(!saved.hasValue());
        QCOMPARE(saved.error().field, field);
        QVERIFY(!store.latest()->has_value()); // nothing written
    }

    void payloadRefused()
    {
        QTemporaryDir dir;
        auto db = storage::Database::open(dir.filePath(QStringLiteral("live.db")));
        QVERIFY(db.hasValue());
        TareStore store(**db);
        auto saved = store.savePayload({-1.0, 0.0, 0.0, 0.0}, engineer(QStringLiteral("t")));
        QVERIFY(!saved.hasValue());
        QCOMPARE(saved.error().field, QStringLiteral("mass_kg"));
        QVERIFY(!store.latestPayload()->has_value());
    }

    void payloadNeedsEngineerAndIsAudited()
    {
        QTemporaryDir dir;
        auto db = storage::Database::open(dir.filePath(QStringLiteral("live.db")));
        QVERIFY(db.hasValue());
        TareStore store(**db);
        const auto op = access::Session::loggedIn(QStringLiteral("olga"), access::AccessLevel::Operator,
                                                  QDateTime::currentDateTimeUtc());
        auto refused = store.savePayload({0.5, 0.0, 0.0, -0.05}, op);
        QVERIFY(!refused.hasValue());
        QVERIFY2(refused.error().message.contains(QStringLiteral("engineer")),
                 qPrintable(refused.error().message));
        QVERIFY(!store.latestPayload()->has_value());

        QVERIFY(store.savePayload({0.5, 0.0, 0.0, -0.05}, engineer(QStringLiteral("eve"))).hasValue());
        QVERIFY(store.savePayload({0.75, 0.002, 0.0, -0.06}, engineer(QStringLiteral("eve"))).hasValue());
        QSqlDatabase connection = (*db)->connection();
        auto log = access::AuditLog::list(connection);
        QVERIFY(log.hasValue());
        QCOMPARE(log->size(), 2);
        // Newest first or oldest first, the second save names the first as its before.
        const auto second = std::find_if(log->begin(), log->end(), [](const access::AuditRecord &r) {
            return r.after.startsWith(QStringLiteral("0.750 kg"));
        });
        QVERIFY(second != log->end());
        QCOMPARE(second->action, QStringLiteral("payload.save"));
        QCOMPARE(second->actor, QStringLiteral("eve"));
        QCOMPARE(second->before, QStringLiteral("0.500 kg at (0.0, 0.0, -50.0) mm"));
        QCOMPARE(second->after, QStringLiteral("0.750 kg at (2.0, 0.0, -60.0) mm"));
        QVERIFY(access::AuditLog::verify(connection)->ok);
    }
};

QTEST_GUILESS_MAIN(TstTareStore)
#include "tst_tarestore.moc"
