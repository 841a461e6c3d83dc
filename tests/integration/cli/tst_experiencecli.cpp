// `splinecell-cli experience show|export|import|reset` on real SQLite files: what 20 learned
// assemblies stored goes out to a CSV file and comes back after a reset, with the same states
// and best moves; a bad file, a mistyped path and a running batch change nothing and say why;
// an operator is refused once accounts exist (engineer level, enforced in core).
#include "core/learning/ExperienceBase.h"
#include "core/profiles/BatchLock.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"

#include "tests/support/ProgramRun.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sc::tests::ProgramRun;

Run cli(const QStringList &args, const QByteArray &stdinText = {}, const QString &password = {})
{
    return sc::tests::runCliTyping(args, stdinText, password);
}

QJsonObject json(const Run &r)
{
    return QJsonDocument::fromJson(r.out).object();
}

} // namespace

class TstExperienceCli : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;

    QStringList withDb(QStringList args) const
    {
        return args << QStringLiteral("--db") << m_db << QStringLiteral("--json");
    }
    QJsonObject show() const
    {
        const Run r = cli(withDb({QStringLiteral("experience"), QStringLiteral("show")}));
        return r.exitCode == 0 ? json(r) : QJsonObject {};
    }
    /// Best move and remaining E of every state with a stored example, read through the product.
    QMap<quint64, QString> bestMoves() const
    {
        QMap<quint64, QString> out;
        auto db = sc::core::storage::Database::open(m_db);
        if (!db)
            return out;
        sc::core::learning::ExperienceBase base;
        if (!sc::core::storage::ExperienceStore(**db).load(base))
            return out;
        for (const auto &seq : base.sequences())
            for (const auto &step : seq.steps)
                if (const auto best = base.lookup(step.state))
                    out.insert(step.state,
                               best->move.name() + QLatin1Char(' ')
                                   + QString::number(best->remainingE, 'g', 17));
        return out;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_db = m_dir.filePath(QStringLiteral("cell.db"));
        const Run r = cli({QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("20"),
                           QStringLiteral("--seed"), QStringLiteral("1"), QStringLiteral("--db"), m_db});
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }

    void exportResetImportRoundTrip()
    {
        const QJsonObject before = show();
        QCOMPARE(before.value(QStringLiteral("assemblies")).toInt(), 20);
        const int examples = before.value(QStringLiteral("examples")).toInt();
        QVERIFY(examples > 0);
        QCOMPARE(before.value(QStringLiteral("imported_examples")).toInt(), 0);
        const auto best = bestMoves();
        QCOMPARE(best.size(), before.value(QStringLiteral("example_states")).toInt());

        const QString csv = m_dir.filePath(QStringLiteral("cell-experience.csv"));
        Run r = cli(withDb({QStringLiteral("experience"), QStringLiteral("export"), csv}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(json(r).value(QStringLiteral("examples")).toInt(), examples);

        r = cli(withDb({QStringLiteral("experience"), QStringLiteral("reset")}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(json(r).value(QStringLiteral("forgotten_examples")).toInt(), examples);
        QJsonObject now = show();
        QCOMPARE(now.value(QStringLiteral("examples")).toInt(), 0);
        QCOMPARE(now.value(QStringLiteral("example_states")).toInt(), 0);
        QCOMPARE(now.value(QStringLiteral("assemblies")).toInt(), 20); // the history stays

        r = cli(withDb({QStringLiteral("experience"), QStringLiteral("import"), csv}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(json(r).value(QStringLiteral("imported_examples")).toInt(), examples);
        now = show();
        QCOMPARE(now.value(QStringLiteral("examples")).toInt(), examples);
        QCOMPARE(now.value(QStringLiteral("imported_examples")).toInt(), examples);
        QCOMPARE(bestMoves(), best);

        // --append keeps them and adds the file's again; the best moves stay the same.
        r = cli(withDb(
            {QStringLiteral("experience"), QStringLiteral("import"), csv, QStringLiteral("--append")}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(show().value(QStringLiteral("examples")).toInt(), 2 * examples);
        QCOMPARE(bestMoves(), best);
        // And a plain import replaces again.
        QCOMPARE(cli(withDb({QStringLiteral("experience"), QStringLiteral("import"), csv})).exitCode, 0);
        QCOMPARE(show().value(QStringLiteral("examples")).toInt(), examples);
    }

    void aBadFileChangesNothing_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("says");
        const QByteArray head
            = "# splinecell-experience 1\nsequence,assembly,step,phase,Fx,Fy,Fz,Mx,My,Mz,move,e\n";
        QTest::newRow("not an export")
            << QByteArray("time_s,Fx\n") << 1 << "not a SplineCell experience export";
        QTest::newRow("short row") << head + "1,0,0,approach\n" << 3 << "";
        QTest::newRow("level out of range")
            << head + "1,0,0,approach,0,0,0,0,0,0,approach,0\n1,0,1,insertion,9,0,0,0,0,0,+X,1\n"
            << 4 << "";
        QTest::newRow("unknown move") << head + "1,0,0,approach,0,0,0,0,0,0,sideways,0\n" << 3 << "";
    }
    void aBadFileChangesNothing()
    {
        QFETCH(QByteArray, content);
        QFETCH(int, line);
        QFETCH(QString, says);
        const QString bad = m_dir.filePath(QStringLiteral("bad.csv"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(content);
        f.close();
        const QJsonObject before = show();
        const auto best = bestMoves();
        const Run r = cli(withDb({QStringLiteral("experience"), QStringLiteral("import"), bad}));
        QCOMPARE(r.exitCode, 1);
        const QJsonObject error = json(r).value(QStringLiteral("error")).toObject();
        QCOMPARE(error.value(QStringLiteral("file")).toString(), bad);
        QCOMPARE(error.value(QStringLiteral("line")).toInt(), line);
        QVERIFY2(error.value(QStringLiteral("message")).toString().contains(says), r.out.constData());
        QCOMPARE(show(), before);
        QCOMPARE(bestMoves(), best);
    }

    void mistakesAreRefused_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("says");
        QTest::newRow("export: no file")
            << QStringList {QStringLiteral("export")} << 2 << "name the file to write";
        QTest::newRow("import: no file")
            << QStringList {QStringLiteral("import")} << 2 << "name the file to read";
        QTest::newRow("import: two files")
            << QStringList {QStringLiteral("import"), QStringLiteral("a.csv"), QStringLiteral("b.csv")} << 2
            << "unexpected argument 'b.csv'";
        QTest::newRow("reset: an argument") << QStringList {QStringLiteral("reset"), QStringLiteral("all")}
                                            << 2 << "unexpected argument 'all'";
        QTest::newRow("import: missing file")
            << QStringList {QStringLiteral("import"), QStringLiteral("/nonexistent/x.csv")} << 1
            << "/nonexistent/x.csv";
        QTest::newRow("export: folder missing")
            << QStringList {QStringLiteral("export"), QStringLiteral("/nonexistent/x.csv")} << 1
            << "/nonexistent/x.csv";
    }
    void mistakesAreRefused()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, says);
        const QJsonObject before = show();
        const Run r = cli(withDb(QStringList {QStringLiteral("experience")} + args));
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(QString::fromUtf8(r.err).contains(says), r.err.constData());
        QCOMPARE(show(), before);
    }

    void aMistypedDatabaseIsNotCreated_data()
    {
        QTest::addColumn<QString>("command");
        QTest::newRow("show") << "show";
        QTest::newRow("import") << "import";
        QTest::newRow("reset") << "reset";
    }
    void aMistypedDatabaseIsNotCreated()
    {
        QFETCH(QString, command);
        const QString typo = m_dir.filePath(QStringLiteral("cel.db"));
        QStringList args {QStringLiteral("experience"), command};
        if (command == QLatin1String("import"))
            args << m_dir.filePath(QStringLiteral("cell-experience.csv"));
        const Run r = cli(args << QStringLiteral("--db") << typo);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no such database"), r.err.constData());
        QVERIFY(!QFile::exists(typo));
    }

    void refusedWhileABatchRuns_data()
    {
        QTest::addColumn<QString>("command");
        QTest::newRow("import") << "import";
        QTest::newRow("reset") << "reset";
    }
    void refusedWhileABatchRuns()
    {
        QFETCH(QString, command);
        const QString csv = m_dir.filePath(QStringLiteral("cell-experience.csv"));
        QStringList args {QStringLiteral("experience"), command};
        if (command == QLatin1String("import"))
            args << csv;
        const QJsonObject before = show();
        {
            // This process holds the cell's lease, as a running batch does.
            auto db = sc::core::storage::Database::open(m_db);
            QVERIFY(db);
            auto lease = sc::core::profiles::BatchLock::acquire(
                **db, QStringLiteral("batch of 5 learned assemblies"));
            QVERIFY2(lease, qPrintable(lease ? QString() : lease.error().toString()));
            const Run r = cli(withDb(args));
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("while a batch runs") && r.err.contains("batch of 5 learned assemblies"),
                     r.err.constData());
            QCOMPARE(show(), before);
        }
        // The batch has ended: accepted.
        QCOMPARE(cli(withDb(args)).exitCode, 0);
    }

    void operatorIsRefused()
    {
        const QString db = m_dir.filePath(QStringLiteral("accounts.db"));
        const auto with = [&](QStringList args) { return args << QStringLiteral("--db") << db; };
        QCOMPARE(cli(with({QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("5")}))
                     .exitCode,
                 0);
        QCOMPARE(cli(with({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("root"),
                           QStringLiteral("admin")}),
                     "root-password\n")
                     .exitCode,
                 0);
        QCOMPARE(cli(with({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("olga"),
                           QStringLiteral("operator"), QStringLiteral("--user"), QStringLiteral("root")}),
                     "olga-password\n", QStringLiteral("root-password"))
                     .exitCode,
                 0);
        const QString csv = m_dir.filePath(QStringLiteral("olga.csv"));
        const QStringList asOlga {QStringLiteral("--user"), QStringLiteral("olga")};
        for (const QStringList &args :
             {QStringList {QStringLiteral("export"), csv},
              QStringList {QStringLiteral("import"), m_dir.filePath(QStringLiteral("cell-experience.csv"))},
              QStringList {QStringLiteral("reset")}}) {
            const Run before
                = cli(with({QStringLiteral("experience"), QStringLiteral("show"), QStringLiteral("--json")}));
            const Run r = cli(with(QStringList {QStringLiteral("experience")} + args + asOlga), {},
                              QStringLiteral("olga-password"));
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("permission denied") && r.err.contains("engineer"), r.err.constData());
            QCOMPARE(
                cli(with({QStringLiteral("experience"), QStringLiteral("show"), QStringLiteral("--json")}))
                    .out,
                before.out);
        }
        QVERIFY(!QFile::exists(csv));
        // The administrator is above the engineer.
        const Run r = cli(with({QStringLiteral("experience"), QStringLiteral("export"), csv,
                                QStringLiteral("--user"), QStringLiteral("root")}),
                          {}, QStringLiteral("root-password"));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(QFile::exists(csv));
    }
};

QTEST_GUILESS_MAIN(TstExperienceCli)
#include "tst_experiencecli.moc"
