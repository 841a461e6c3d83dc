#include "core/access/AuditLog.h"
#include "core/access/Session.h"
#include "core/learning/TuningProfile.h"
#include "core/profiles/BatchLock.h"
#include "core/profiles/ProfileStore.h"
#include "core/storage/Database.h"

#include <QProcess>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QSysInfo>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

using namespace sc::core;
using namespace sc::core::profiles;
using sc::core::learning::TuningProfile;

Q_DECLARE_METATYPE(std::function<void(TuningProfile &)>)

namespace {

access::Session engineer()
{
    return access::Session::loggedIn(QStringLiteral("erin"), access::AccessLevel::Engineer,
                                     QDateTime::currentDateTimeUtc());
}

access::Session operatorSession()
{
    return access::Session::loggedIn(QStringLiteral("otto"), access::AccessLevel::Operator,
                                     QDateTime::currentDateTimeUtc());
}

TuningProfile named(const QString &name)
{
    TuningProfile p;
    p.name = name;
    return p;
}

int auditRows(storage::Database &db, const QString &action)
{
    QSqlQuery q(db.connection());
    q.prepare(QStringLiteral("SELECT COUNT(*) FROM audit_log WHERE action = ?"));
    q.addBindValue(action);
    if (!q.exec() || !q.next())
        return -1;
    return q.value(0).toInt();
}

} // namespace

/// @brief Versioned profiles on a real SQLite file: save, list, get, activate, diff, access,
/// audit and the batch lock.
class TestProfileStore : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_db;

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void init()
    {
        static int n = 0;
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("p%1.db").arg(++n)));
        QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
        m_db = std::move(db).value();
    }
    void cleanup() { m_db.reset(); }

    void activeFallsBackToTheThesisDefault()
    {
        ProfileStore store(*m_db);
        auto active = store.active();
        QVERIFY(active);
        QVERIFY(active->info.builtIn);
        QCOMPARE(active->info.name, QStringLiteral("thesis-default"));
        QCOMPARE(active->profile.fz.lower, -30.0);
    }

    void saveListGetActivate()
    {
        ProfileStore store(*m_db);
        TuningProfile p = named(QStringLiteral("line-3"));
        p.version = 17; // ignored: the store numbers versions
        auto v1 = store.save(p, engineer());
        QVERIFY2(v1, qPrintable(v1 ? QString() : v1.error().toString()));
        QCOMPARE(v1->version, 1);
        QCOMPARE(v1->createdBy, QStringLiteral("erin"));
        p.fz.lower = -25.0;
        auto v2 = store.save(p, engineer());
        QVERIFY(v2);
        QCOMPARE(v2->version, 2);
        QVERIFY(store.save(named(QStringLiteral("alpha")), engineer()));

        auto list = store.list();
        QVERIFY(list);
        QCOMPARE(list->size(), std::size_t(3));
        QCOMPARE(list->at(0).name, QStringLiteral("alpha"));
        QCOMPARE(list->at(1).name, QStringLiteral("line-3"));
        QCOMPARE(list->at(1).version, 2);
        QCOMPARE(list->at(2).version, 1);

        auto latest = store.get(QStringLiteral("line-3"));
        QVERIFY(latest);
        QCOMPARE(latest->info.version, 2);
        QCOMPARE(latest->profile.version, 2);
        QCOMPARE(latest->profile.fz.lower, -25.0);
        auto first = store.get(QStringLiteral("line-3"), 1);
        QVERIFY(first);
        QCOMPARE(first->profile.fz.lower, -30.0);
        auto none = store.get(QStringLiteral("line-3"), 9);
        QVERIFY(!none);
        QVERIFY(none.error().message.contains(QStringLiteral("version 9")));

        auto act = store.activate(QStringLiteral("line-3"), 1, engineer());
        QVERIFY2(act, qPrintable(act ? QString() : act.error().toString()));
        auto active = store.active();
        QVERIFY(active);
        QVERIFY(!active->info.builtIn);
        QCOMPARE(active->info.version, 1);
        // One active per cell: activating another clears the first.
        QVERIFY(store.activate(QStringLiteral("line-3"), std::nullopt, engineer()));
        QCOMPARE(store.active()->info.version, 2);
        int activeRows = 0;
        const auto listed = store.list(); // keep the Expected alive for the loop
        QVERIFY(listed);
        for (const auto &i : *listed)
            activeRows += i.active ? 1 : 0;
        QCOMPARE(activeRows, 1);

        // And back to the built-in thesis default, by its name: no stored profile stays active.
        const QString thesis = ProfileStore::builtIn().info.name;
        auto back = store.activate(thesis, std::nullopt, engineer());
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QVERIFY(back->builtIn);
        QVERIFY(store.active()->info.builtIn);
        const auto afterBack = store.list(); // kept alive for the loop
        QVERIFY(afterBack);
        for (const auto &i : *afterBack)
            QVERIFY(!i.active);
        QVERIFY(store.activate(QStringLiteral("line-3"), std::nullopt, engineer())); // as before

        // Another cell in the same database keeps its own active profile.
        ProfileStore other(*m_db, QStringLiteral("cell-2"));
        QVERIFY(other.active()->info.builtIn);
        QVERIFY(other.list()->empty());
    }

    void diffNamesJsonFields()
    {
        TuningProfile a;
        TuningProfile b;
        b.edges[2].negative[2] = 16.0;
        b.increments.z = 0.0005;
        b.searchSizes = {1, 2, 3};
        const auto changes = ProfileStore::diff(a, b);
        QStringList fields;
        for (const auto &c : changes)
            fields << c.field;
        QCOMPARE(fields.size(), 3);
        QVERIFY(fields.contains(QStringLiteral("edges.Fz.negative[2]")));
        QVERIFY(fields.contains(QStringLiteral("increments.z_mm")));
        QVERIFY(fields.contains(QStringLiteral("search_sizes[2]")));
        for (const auto &c : changes) {
            if (c.field == QStringLiteral("edges.Fz.negative[2]")) {
                QCOMPARE(c.before.toDouble(), 15.0);
                QCOMPARE(c.after.toDouble(), 16.0);
            } else if (c.field == QStringLiteral("increments.z_mm")) {
                QCOMPARE(c.before.toDouble(), 0.4);
                QCOMPARE(c.after.toDouble(), 0.5);
            } else {
                QVERIFY(c.before.isUndefined());
                QCOMPARE(c.after.toInt(), 3);
            }
        }
        QVERIFY(ProfileStore::diff(a, a).empty());
    }

    void operatorIsRefused()
    {
        ProfileStore store(*m_db);
        auto saved = store.save(named(QStringLiteral("x")), operatorSession());
        QVERIFY(!saved);
        QVERIFY2(saved.error().message.contains(QStringLiteral("engineer")),
                 qPrintable(saved.error().message));
        QVERIFY(store.list()->empty());
        QVERIFY(store.save(named(QStringLiteral("x")), engineer()));
        auto act = store.activate(QStringLiteral("x"), 1, operatorSession());
        QVERIFY(!act);
        QVERIFY(store.active()->info.builtIn);
        QCOMPARE(auditRows(*m_db, QStringLiteral("profile.activate")), 0);
    }

    void saveAndActivateAreAudited()
    {
        ProfileStore store(*m_db);
        QVERIFY(store.save(named(QStringLiteral("audited")), engineer()));
        QVERIFY(store.activate(QStringLiteral("audited"), 1, engineer()));
        QCOMPARE(auditRows(*m_db, QStringLiteral("profile.save")), 1);
        QCOMPARE(auditRows(*m_db, QStringLiteral("profile.activate")), 1);
        QSqlDatabase c = m_db->connection();
        auto records = access::AuditLog::list(c);
        QVERIFY(records);
        const auto &last = records->first().id > records->last().id ? records->first() : records->last();
        QCOMPARE(last.action, QStringLiteral("profile.activate"));
        QCOMPARE(last.actor, QStringLiteral("erin"));
        QCOMPARE(last.before, QStringLiteral("thesis default (built in)"));
        QCOMPARE(last.after, QStringLiteral("audited version 1"));
        QVERIFY(access::AuditLog::verify(c)->ok);
    }

    void badFieldIsRefusedByName_data()
    {
        QTest::addColumn<std::function<void(TuningProfile &)>>("edit");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");
        using F = std::function<void(TuningProfile &)>;
        QTest::newRow("edge not increasing")
            << F([](TuningProfile &p) { p.edges[2].negative[3] = 12.0; })
            << QStringLiteral("edges.Fz.negative[3]") << QStringLiteral("strictly increasing");
        QTest::newRow("first edge zero")
            << F([](TuningProfile &p) { p.edges[5].positive[0] = 0.0; })
            << QStringLiteral("edges.Mz.positive[0]") << QStringLiteral("greater than 0");
        QTest::newRow("weight too high") << F([](TuningProfile &p) { p.weights[0] = 1.2; })
                                         << QStringLiteral("weights[0]") << QStringLiteral("outside 0.5");
        QTest::newRow("weight rising") << F([](TuningProfile &p) { p.weights[3] = 0.85; })
                                       << QStringLiteral("weights[3]") << QStringLiteral("highest weight");
        QTest::newRow("threshold order") << F([](TuningProfile &p) {
            p.fx = {5.0, -5.0};
        }) << QStringLiteral("thresholds_N.Fx.lower")
                                         << QStringLiteral("must be below the upper");
        QTest::newRow("threshold sign")
            << F([](TuningProfile &p) { p.fz.upper = -1.0; }) << QStringLiteral("thresholds_N.Fz.upper")
            << QStringLiteral("above 0");
        QTest::newRow("z finer than robot")
            << F([](TuningProfile &p) { p.increments.z = 0.000001; }) << QStringLiteral("increments.z_mm")
            << QStringLiteral("robot's resolution");
        QTest::newRow("theta zero") << F([](TuningProfile &p) { p.increments.theta = 0.0; })
                                    << QStringLiteral("increments.theta_deg")
                                    << QStringLiteral("greater than 0");
        QTest::newRow("rotation limit")
            << F([](TuningProfile &p) { p.rotation.limit = 4.0; })
            << QStringLiteral("rotation_search.limit_deg") << QStringLiteral("180");
        QTest::newRow("spiral radius")
            << F([](TuningProfile &p) { p.spiral.maxRadius = 0.0001; })
            << QStringLiteral("spiral.max_radius_mm") << QStringLiteral("one pitch");
        QTest::newRow("contact factor")
            << F([](TuningProfile &p) { p.termination.contactForceFactor = 0.5; })
            << QStringLiteral("termination.contact_force_factor") << QStringLiteral("1 or more");
        QTest::newRow("max moves") << F([](TuningProfile &p) { p.termination.maxMoves = 0; })
                                   << QStringLiteral("termination.max_moves") << QStringLiteral("1 or more");
        QTest::newRow("start spread")
            << F([](TuningProfile &p) { p.startMoves.lateralSpread = -1.0; })
            << QStringLiteral("start_moves.lateral_spread_mm") << QStringLiteral("greater than 0");
        QTest::newRow("search sizes") << F([](TuningProfile &p) {
            p.searchSizes = {2, 1};
        }) << QStringLiteral("search_sizes[1]")
                                      << QStringLiteral("strictly increasing");
        QTest::newRow("empty name") << F([](TuningProfile &p) { p.name = QStringLiteral("  "); })
                                    << QStringLiteral("name") << QStringLiteral("must not be empty");
    }
    void badFieldIsRefusedByName()
    {
        QFETCH(std::function<void(TuningProfile &)>, edit);
        QFETCH(QString, field);
        QFETCH(QString, message);
        TuningProfile p = named(QStringLiteral("bad"));
        edit(p);
        ProfileStore store(*m_db);
        auto saved = store.save(p, engineer());
        QVERIFY(!saved);
        QCOMPARE(saved.error().field, field);
        QVERIFY2(saved.error().message.contains(message), qPrintable(saved.error().toString()));
        QVERIFY(store.list()->empty());
        QCOMPARE(auditRows(*m_db, QStringLiteral("profile.save")), 0);
    }

    void batchLockRefusesActivation()
    {
        ProfileStore store(*m_db);
        QVERIFY(store.save(named(QStringLiteral("locked")), engineer()));
        {
            auto lock = BatchLock::acquire(*m_db, QStringLiteral("batch of 200 learned assemblies"));
            QVERIFY2(lock, qPrintable(lock ? QString() : lock.error().toString()));
            QCOMPARE(BatchLock::liveLeases(*m_db)->size(), std::size_t(1));
            auto act = store.activate(QStringLiteral("locked"), 1, engineer());
            QVERIFY(!act);
            QVERIFY2(act.error().message.contains(QStringLiteral("while a batch runs")),
                     qPrintable(act.error().message));
            QVERIFY(act.error().message.contains(QStringLiteral("batch of 200 learned assemblies")));
            // One lease per cell.
            auto second = BatchLock::acquire(*m_db, QStringLiteral("another"));
            QVERIFY(!second);
            QVERIFY(second.error().message.contains(QStringLiteral("already held")));
            // Another cell is free.
            QVERIFY(BatchLock::acquire(*m_db, QStringLiteral("cell 2 batch"), QStringLiteral("cell-2")));
            QVERIFY(store.active()->info.builtIn);
        }
        QVERIFY(BatchLock::liveLeases(*m_db)->empty());
        QVERIFY(store.activate(QStringLiteral("locked"), 1, engineer()));
    }

    void staleLeaseIsIgnored()
    {
        // A pid that existed and is gone: a child process, finished and reaped.
        QProcess child;
        child.start(QStringLiteral("true"));
        QVERIFY(child.waitForStarted(30000));
        const qint64 pid = child.processId();
        QVERIFY(child.waitForFinished(30000));
        QVERIFY(pid > 0);
        QSqlQuery q(m_db->connection());
        q.prepare(QStringLiteral("INSERT INTO batch_locks (id, cell, pid, host, what, started_at) "
                                 "VALUES (1, 'default', ?, ?, 'crashed batch', '2026-01-01T00:00:00.000Z')"));
        q.addBindValue(pid);
        q.addBindValue(QSysInfo::machineHostName());
        QVERIFY(q.exec());
        BatchLease lease;
        lease.pid = pid;
        lease.host = QSysInfo::machineHostName();
        QVERIFY(BatchLock::isStale(lease));

        ProfileStore store(*m_db);
        QVERIFY(store.save(named(QStringLiteral("after-crash")), engineer()));
        auto act = store.activate(QStringLiteral("after-crash"), 1, engineer());
        QVERIFY2(act, qPrintable(act ? QString() : act.error().toString()));
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM batch_locks")) && q.next());
        QCOMPARE(q.value(0).toInt(), 0); // removed on the way

        // A lease of another host cannot be checked: it counts as live.
        lease.host = QStringLiteral("other-host-") + QSysInfo::machineHostName();
        QVERIFY(!BatchLock::isStale(lease));
        // This very process is alive.
        lease.host = QSysInfo::machineHostName();
        lease.pid = QCoreApplication::applicationPid();
        QVERIFY(!BatchLock::isStale(lease));
    }

    void lockMovesAndReleases()
    {
        auto lock = BatchLock::acquire(*m_db, QStringLiteral("moved"));
        QVERIFY(lock);
        BatchLock held = std::move(lock).value();
        QCOMPARE(BatchLock::liveLeases(*m_db)->size(), std::size_t(1));
        QVERIFY(held.release());
        QVERIFY(BatchLock::liveLeases(*m_db)->empty());
    }
};

QTEST_GUILESS_MAIN(TestProfileStore)
#include "tst_profilestore.moc"
