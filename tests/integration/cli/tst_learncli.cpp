// `splinecell-cli learn` (issue 5): the JSON document exactly as specified, the oracle as a
// lower bound, accumulation across runs in one database file, --fresh needing the engineer
// level, and usage errors.
#include "tests/support/ProgramRun.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sc::tests::ProgramRun;

Run cli(const QStringList &args, const QString &password = {}, const QByteArray &stdinText = {})
{
    sc::tests::ProgramOptions o;
    o.stdinText = stdinText;
    o.password = password;
    o.dataHome = QDir::tempPath() + QStringLiteral("/splinecell-learn-test-data");
    o.timeoutMs = 300000;
    return sc::tests::runCli(args, o);
}

qint64 assembliesIn(const QString &path)
{
    qint64 n = -1;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("learn-count"));
        db.setDatabaseName(path);
        if (db.open()) {
            QSqlQuery q(QStringLiteral("SELECT COUNT(*) FROM assemblies"), db);
            if (q.next())
                n = q.value(0).toLongLong();
        }
    }
    QSqlDatabase::removeDatabase(QStringLiteral("learn-count"));
    return n;
}

} // namespace

class TestLearnCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void jsonDocument_data()
    {
        QTest::addColumn<QString>("strategy");
        QTest::addColumn<QString>("part");
        QTest::newRow("learned spline") << "learned"
                                        << "spline";
        QTest::newRow("fixed spline") << "fixed"
                                      << "spline";
        QTest::newRow("learned plain") << "learned"
                                       << "plain";
        QTest::newRow("fixed plain") << "fixed"
                                     << "plain";
    }
    void jsonDocument()
    {
        QFETCH(QString, strategy);
        QFETCH(QString, part);
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("learn.db"));
        const Run r
            = cli({QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("25"),
                   QStringLiteral("--seed"), QStringLiteral("1"), QStringLiteral("--strategy"), strategy,
                   QStringLiteral("--part"), part, QStringLiteral("--db"), db, QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QJsonParseError pe;
        const QJsonObject doc = QJsonDocument::fromJson(r.out, &pe).object();
        QCOMPARE(pe.error, QJsonParseError::NoError);
        QCOMPARE(doc.keys(), (QStringList {QStringLiteral("assemblies"), QStringLiteral("summary")}));
        const QJsonArray list = doc.value(QStringLiteral("assemblies")).toArray();
        QCOMPARE(list.size(), 25);
        const QStringList keys {"abort_reason", "cycle_time_s", "index",      "moves",         "new_states",
                                "oracle_moves", "success",      "task_moves", "visited_states"};
        int successes = 0;
        for (int i = 0; i < list.size(); ++i) {
            const QJsonObject a = list[i].toObject();
            QCOMPARE(a.keys(), keys);
            QCOMPARE(a.value(QStringLiteral("index")).toInt(), i);
            const bool ok = a.value(QStringLiteral("success")).toBool();
            successes += ok ? 1 : 0;
            QCOMPARE(a.value(QStringLiteral("abort_reason")).isNull(), ok);
            const int moves = a.value(QStringLiteral("moves")).toInt();
            QVERIFY(a.value(QStringLiteral("task_moves")).toInt() <= moves);
            QVERIFY(a.value(QStringLiteral("new_states")).toInt()
                    <= a.value(QStringLiteral("visited_states")).toInt());
            QVERIFY(a.value(QStringLiteral("oracle_moves")).toInt() >= 2); // approach + insertion at least
            // The oracle is the physical limit: no success may use fewer moves.
            if (ok)
                QVERIFY2(moves >= a.value(QStringLiteral("oracle_moves")).toInt(),
                         qPrintable(QString::number(i)));
            QVERIFY(a.value(QStringLiteral("cycle_time_s")).toDouble() > 0.0);
        }
        const QJsonObject s = doc.value(QStringLiteral("summary")).toObject();
        QCOMPARE(s.keys(),
                 (QStringList {"gi_l", "gi_s", "mean_moves_first10", "mean_moves_last20", "success_rate"}));
        QCOMPARE(s.value(QStringLiteral("success_rate")).toDouble(), successes / 25.0);
        QVERIFY(s.value(QStringLiteral("gi_s")).toDouble() > 0.0
                && s.value(QStringLiteral("gi_s")).toDouble() <= 1.0);
        QCOMPARE(assembliesIn(db), 25);
    }

    void sameSeedSameParts()
    {
        // Same seed, same parts: the oracle (from the parts' true errors) is identical for both strategies.
        QTemporaryDir dir;
        QList<QList<int>> oracles;
        for (const char *strategy : {"learned", "fixed"}) {
            const Run r
                = cli({QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("15"),
                       QStringLiteral("--strategy"), QString::fromLatin1(strategy), QStringLiteral("--db"),
                       dir.filePath(QString::fromLatin1(strategy) + QStringLiteral(".db")),
                       QStringLiteral("--json")});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QList<int> o;
            for (const auto &a :
                 QJsonDocument::fromJson(r.out).object().value(QStringLiteral("assemblies")).toArray())
                o << a.toObject().value(QStringLiteral("oracle_moves")).toInt();
            oracles << o;
        }
        QCOMPARE(oracles[0], oracles[1]);
    }

    void inductionIgnoresTheExamplesLearnedDoesNot()
    {
        // --strategy induction is the learned strategy without its examples: on a database that
        // has learned from 30 assemblies it makes the same moves as on an empty one, while the
        // learned strategy, on a copy of the same database, follows its examples somewhere.
        QTemporaryDir dir;
        const QString taught = dir.filePath(QStringLiteral("taught.db"));
        Run r = cli({QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("30"),
                     QStringLiteral("--db"), taught});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(QFile::copy(taught, dir.filePath(QStringLiteral("taught2.db"))));
        const auto moves = [&](const QString &strategy, const QString &db) {
            const Run run
                = cli({QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("15"),
                       QStringLiteral("--seed"), QStringLiteral("2"), QStringLiteral("--strategy"), strategy,
                       QStringLiteral("--db"), dir.filePath(db), QStringLiteral("--json")});
            QList<int> m;
            for (const auto &a :
                 QJsonDocument::fromJson(run.out).object().value(QStringLiteral("assemblies")).toArray())
                m << a.toObject().value(QStringLiteral("moves")).toInt();
            return m;
        };
        const QList<int> inductionTaught = moves(QStringLiteral("induction"), QStringLiteral("taught.db"));
        const QList<int> inductionEmpty = moves(QStringLiteral("induction"), QStringLiteral("empty.db"));
        const QList<int> learnedTaught = moves(QStringLiteral("learned"), QStringLiteral("taught2.db"));
        QCOMPARE(inductionTaught.size(), 15);
        QCOMPARE(inductionTaught, inductionEmpty);
        QVERIFY(learnedTaught != inductionTaught);
        // It stores no examples of its own.
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("induction"));
        {
            db.setDatabaseName(dir.filePath(QStringLiteral("empty.db")));
            QVERIFY(db.open());
            QSqlQuery q(QStringLiteral("SELECT COUNT(*) FROM experience_sequences"), db);
            QVERIFY(q.next());
            QCOMPARE(q.value(0).toInt(), 0);
        }
        db = QSqlDatabase();
        QSqlDatabase::removeDatabase(QStringLiteral("induction"));
    }

    void accumulatesAndFresh()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("acc.db"));
        const QStringList base {QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("5"),
                                QStringLiteral("--db"), db};
        QCOMPARE(cli(base).exitCode, 0);
        QCOMPARE(cli(base).exitCode, 0);
        QCOMPARE(assembliesIn(db), 10); // the history accumulates across runs
        // With access control off, --fresh is allowed (and audited).
        Run fresh = cli(base + QStringList {QStringLiteral("--fresh")});
        QVERIFY2(fresh.exitCode == 0, fresh.err.constData());
        // Once an account exists, an operator may not start from an empty experience database.
        const Run added = cli({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("boss"),
                               QStringLiteral("admin"), QStringLiteral("--db"), db},
                              {}, "correct horse battery\n");
        QVERIFY2(added.exitCode == 0, added.err.constData());
        const Run refused = cli(base + QStringList {QStringLiteral("--fresh")});
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains("engineer"), refused.err.constData());
        QCOMPARE(assembliesIn(db), 15); // nothing was run
    }

    void usageErrors_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("no count") << QStringList {} << "--assemblies is required";
        QTest::newRow("zero") << QStringList {"--assemblies", "0"} << "from 1 to 1000000";
        QTest::newRow("letters") << QStringList {"--assemblies", "ten"} << "from 1 to 1000000";
        QTest::newRow("strategy") << QStringList {"--assemblies", "2", "--strategy", "smart"}
                                  << "'learned', 'fixed' or 'induction'";
        QTest::newRow("part") << QStringList {"--assemblies", "2", "--part", "gear"} << "'spline' or 'plain'";
        QTest::newRow("seed") << QStringList {"--assemblies", "2", "--seed", "-x"} << "--seed";
    }
    void usageErrors()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const Run r = cli(QStringList {QStringLiteral("learn")} + args
                          + QStringList {QStringLiteral("--db"), dir.filePath(QStringLiteral("u.db"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestLearnCli)
#include "tst_learncli.moc"
