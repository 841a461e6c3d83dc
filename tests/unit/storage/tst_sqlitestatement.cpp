// SqliteStatement: statements on the SQLite handle under a Qt connection, for the rows every
// assembly writes. They must store exactly what QSqlQuery would, join the connection's
// transactions, and fail with SQLite's own message.
#include "core/storage/SqliteStatement.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>
#include <limits>

using sc::core::storage::SqliteStatement;

class TestSqliteStatement : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QSqlDatabase m_db;

    QVariant scalar(const QString &sql)
    {
        QSqlQuery q(m_db);
        if (!q.exec(sql) || !q.next())
            return {};
        return q.value(0);
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        m_db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("tst_sqlitestatement"));
        m_db.setDatabaseName(m_dir.filePath(QStringLiteral("t.db")));
    }
    void init()
    {
        QVERIFY(m_db.open());
        QSqlQuery q(m_db);
        QVERIFY(q.exec(QStringLiteral("DROP TABLE IF EXISTS t")));
        QVERIFY(q.exec(QStringLiteral("CREATE TABLE t (id INTEGER PRIMARY KEY, i INTEGER NOT NULL, r DOUBLE "
                                      "PRECISION, s TEXT, n TEXT)")));
    }
    void cleanupTestCase()
    {
        m_db.close();
        m_db = QSqlDatabase();
        QSqlDatabase::removeDatabase(QStringLiteral("tst_sqlitestatement"));
    }

    void onlyAnOpenSqliteConnectionHasAHandle()
    {
        QVERIFY(SqliteStatement::handleOf(m_db) != nullptr);
        QVERIFY(SqliteStatement::handleOf(QSqlDatabase()) == nullptr);
        QSqlDatabase closed = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("closed"));
        QVERIFY(SqliteStatement::handleOf(closed) == nullptr);
        closed = QSqlDatabase();
        QSqlDatabase::removeDatabase(QStringLiteral("closed"));
        const auto none = SqliteStatement::prepare(nullptr, QStringLiteral("SELECT 1"));
        QVERIFY(!none.hasValue());
    }

    void badSqlIsRefusedWithSqlitesMessage()
    {
        auto s = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                          QStringLiteral("INSERT INTO nowhere VALUES (?)"));
        QVERIFY(!s.hasValue());
        QVERIFY2(s.error().message.contains(QStringLiteral("no such table: nowhere")),
                 qPrintable(s.error().message));
        auto t = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                          QStringLiteral("INSERTT INTO t VALUES (1)"));
        QVERIFY(!t.hasValue());
        QVERIFY2(t.error().message.contains(QStringLiteral("syntax error")), qPrintable(t.error().message));
    }

    void valuesReadBackAsBound_data()
    {
        QTest::addColumn<qint64>("integer");
        QTest::addColumn<double>("real");
        QTest::addColumn<QString>("text");
        QTest::newRow("plain") << qint64(42) << 0.1 << QStringLiteral("learned");
        QTest::newRow("extremes") << std::numeric_limits<qint64>::min()
                                  << std::numeric_limits<double>::denorm_min() << QString();
        QTest::newRow("large key") << qint64(0x7FFF'FFFF'FFFF'FFFF) << -1.2345678901234567e-300
                                   << QStringLiteral("Ø 10 µm, 4.6°");
        QTest::newRow("one ulp") << qint64(-1) << std::nextafter(1.0, 2.0)
                                 << QStringLiteral("'; DROP TABLE t; --");
    }
    void valuesReadBackAsBound()
    {
        QFETCH(qint64, integer);
        QFETCH(double, real);
        QFETCH(QString, text);
        auto s = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                          QStringLiteral("INSERT INTO t (i, r, s, n) VALUES (?, ?, ?, ?)"));
        QVERIFY(s.hasValue());
        QCOMPARE((*s)->parameterCount(), 4);
        (*s)->bindInteger(0, integer);
        (*s)->bindReal(1, real);
        (*s)->bindText(2, text);
        (*s)->bindNull(3);
        QVERIFY2((*s)->exec(), qPrintable((*s)->error()));
        QCOMPARE(scalar(QStringLiteral("SELECT i FROM t")).toLongLong(), integer);
        const double back = scalar(QStringLiteral("SELECT r FROM t")).toDouble();
        QCOMPARE(std::memcmp(&back, &real, sizeof back), 0); // bit for bit
        QCOMPARE(scalar(QStringLiteral("SELECT typeof(r) FROM t")).toString(), QStringLiteral("real"));
        QCOMPARE(scalar(QStringLiteral("SELECT s FROM t")).toString(), text);
        QCOMPARE(scalar(QStringLiteral("SELECT typeof(n) FROM t")).toString(), QStringLiteral("null"));
    }

    void bindingsDoNotOutliveARun()
    {
        auto s = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                          QStringLiteral("INSERT INTO t (i) VALUES (?)"));
        QVERIFY(s.hasValue());
        (*s)->bindInteger(0, 7);
        QVERIFY((*s)->exec());
        // Nothing bound now: i would be NULL, which the table refuses, in SQLite's words.
        QVERIFY(!(*s)->exec());
        QVERIFY2((*s)->error().contains(QStringLiteral("NOT NULL constraint failed: t.i")),
                 qPrintable((*s)->error()));
        QCOMPARE(scalar(QStringLiteral("SELECT COUNT(*) FROM t")).toInt(), 1);
        // The statement is usable again after a failure.
        (*s)->bindInteger(0, 8);
        QVERIFY((*s)->exec());
        QCOMPARE(scalar(QStringLiteral("SELECT SUM(i) FROM t")).toInt(), 15);
    }

    void aRefusedBindFailsItsRun_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("index");
        QTest::newRow("integer past the end") << 0 << 2;
        QTest::newRow("real before the start") << 1 << -1;
        QTest::newRow("text past the end") << 2 << 5;
        QTest::newRow("null past the end") << 3 << 2;
    }
    void aRefusedBindFailsItsRun()
    {
        // Two positions; a bind to a third would otherwise vanish and the row be written without it.
        QFETCH(int, kind);
        QFETCH(int, index);
        auto s = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                          QStringLiteral("INSERT INTO t (i, s) VALUES (?, ?)"));
        QVERIFY(s.hasValue());
        (*s)->bindInteger(0, 1);
        (*s)->bindText(1, QStringLiteral("kept"));
        switch (kind) {
        case 0:
            (*s)->bindInteger(index, 9);
            break;
        case 1:
            (*s)->bindReal(index, 9.0);
            break;
        case 2:
            (*s)->bindText(index, QStringLiteral("lost"));
            break;
        default:
            (*s)->bindNull(index);
            break;
        }
        QVERIFY(!(*s)->exec());
        QVERIFY2((*s)->error().contains(QStringLiteral("binding position %1 of 2").arg(index)),
                 qPrintable((*s)->error()));
        QCOMPARE(scalar(QStringLiteral("SELECT COUNT(*) FROM t")).toInt(), 0);
        // The refusal is spent with that run: the next one binds afresh.
        (*s)->bindInteger(0, 2);
        (*s)->bindText(1, QStringLiteral("next"));
        QVERIFY2((*s)->exec(), qPrintable((*s)->error()));
        QCOMPARE(scalar(QStringLiteral("SELECT s FROM t")).toString(), QStringLiteral("next"));
        // A query fails the same way.
        auto q = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                          QStringLiteral("SELECT COUNT(*) FROM t WHERE i = ?"));
        QVERIFY(q.hasValue());
        (*q)->bindInteger(3, 2);
        QVERIFY(!(*q)->queryInteger());
        QVERIFY((*q)->error().contains(QStringLiteral("binding position 3 of 1")));
    }

    void joinsTheConnectionsTransaction()
    {
        auto s = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                          QStringLiteral("INSERT INTO t (i) VALUES (?)"));
        QVERIFY(s.hasValue());
        QVERIFY(m_db.transaction());
        (*s)->bindInteger(0, 1);
        QVERIFY((*s)->exec());
        QVERIFY(m_db.rollback());
        QCOMPARE(scalar(QStringLiteral("SELECT COUNT(*) FROM t")).toInt(), 0);
        QVERIFY(m_db.transaction());
        (*s)->bindInteger(0, 2);
        QVERIFY((*s)->exec());
        QVERIFY(m_db.commit());
        QCOMPARE(scalar(QStringLiteral("SELECT i FROM t")).toInt(), 2);
    }

    void queryIntegerGivesTheFirstColumnOrNothing()
    {
        auto count = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                              QStringLiteral("SELECT COALESCE(MAX(id), 0) + 1 FROM t"));
        QVERIFY(count.hasValue());
        QCOMPARE((*count)->queryInteger(), std::optional<std::int64_t>(1));
        QSqlQuery q(m_db);
        QVERIFY(q.exec(QStringLiteral("INSERT INTO t (id, i) VALUES (41, 0)")));
        QCOMPARE((*count)->queryInteger(), std::optional<std::int64_t>(42)); // reset after each run
        auto none = SqliteStatement::prepare(SqliteStatement::handleOf(m_db),
                                             QStringLiteral("SELECT i FROM t WHERE 0"));
        QVERIFY(none.hasValue());
        QVERIFY(!(*none)->queryInteger());
        QVERIFY((*none)->error().contains(QStringLiteral("no row")));
    }
};

QTEST_GUILESS_MAIN(TestSqliteStatement)
#include "tst_sqlitestatement.moc"
