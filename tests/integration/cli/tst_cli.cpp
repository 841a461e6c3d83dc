#include "core/storage/Schema.h"

#include "splinecell/Version.h"

#include "tests/support/ProgramRun.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sc::tests::ProgramRun;

Run runProgram(const QString &program, const QStringList &args, const QString &workDir = {})
{
    sc::tests::ProgramOptions o;
    o.dataHome = QDir::tempPath() + QStringLiteral("/splinecell-cli-test-data");
    o.workDir = workDir;
    o.offscreen = true;
    return sc::tests::runProgram(program, args, o);
}

Run cli(const QStringList &args)
{
    return runProgram(QStringLiteral(SPLINECELL_CLI_PATH), args);
}

} // namespace

/// @brief splinecell-cli and splinecell as a user runs them: exit codes, JSON shape, refusals.
class TestCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void exitCodes_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("stderrContains");
        QTest::newRow("no command") << QStringList {} << 2 << "no command";
        QTest::newRow("unknown command")
            << QStringList {QStringLiteral("frobnicate")} << 2 << "unknown command 'frobnicate'";
        QTest::newRow("missing sub-command") << QStringList {QStringLiteral("db")} << 2 << "db check";
        QTest::newRow("unknown option")
            << QStringList {QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--nope")} << 2
            << "nope";
        QTest::newRow("stray argument")
            << QStringList {QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("extra")} << 2
            << "extra";
        QTest::newRow("help") << QStringList {QStringLiteral("--help")} << 0 << "";
        QTest::newRow("command help")
            << QStringList {QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--help")} << 0
            << "";
        QTest::newRow("version") << QStringList {QStringLiteral("--version")} << 0 << "";
    }

    void exitCodes()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, stderrContains);
        const Run r = cli(args);
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(QString::fromUtf8(r.err).contains(stderrContains), r.err.constData());
    }

    /// --help and usage errors name the command: "Usage: splinecell-cli calibrate check …".
    void usageNamesTheCommand_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("usage"); // the whole usage line
        QTest::newRow("help, one positional")
            << QStringList {"calibrate", "check", "--help"} << 0
            << "Usage: splinecell-cli calibrate check [options] LOADING.csv";
        QTest::newRow("help, two positionals") << QStringList {"profile", "diff", "--help"} << 0
                                               << "Usage: splinecell-cli profile diff [options] A B";
        QTest::newRow("help, no positional")
            << QStringList {"db", "check", "-h"} << 0 << "Usage: splinecell-cli db check [options]";
        QTest::newRow("one word") << QStringList {"mesh-sim", "--help"} << 0
                                  << "Usage: splinecell-cli mesh-sim [options]";
        QTest::newRow("the command's own usage error")
            << QStringList {"calibrate", "check"} << 2
            << "Usage: splinecell-cli calibrate check [options] LOADING.csv";
        QTest::newRow("unknown option")
            << QStringList {"db", "check", "--nope"} << 2 << "Usage: splinecell-cli db check [options]";
        QTest::newRow("missing option")
            << QStringList {"mesh-sim", "--p-first=0.9"} << 2 << "Usage: splinecell-cli mesh-sim [options]";
        QTest::newRow("usage error with --json") << QStringList {"profile", "diff", "only-one", "--json"} << 2
                                                 << "Usage: splinecell-cli profile diff [options] A B";
    }
    void usageNamesTheCommand()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, usage);
        const Run r = cli(args);
        QCOMPARE(r.exitCode, exitCode);
        // Help on stdout, a usage error's usage on stderr (stdout holds only the JSON, if asked).
        const QByteArray &stream = exitCode == 0 ? r.out : r.err;
        const QList<QByteArray> lines = stream.split('\n');
        QVERIFY2(lines.contains(usage.toUtf8()), stream.constData());
        if (exitCode == 0)
            QCOMPARE(QString::fromUtf8(lines.first()), usage);
        if (args.contains(QStringLiteral("--json"))) {
            const QJsonObject o = QJsonDocument::fromJson(r.out).object();
            QCOMPARE(o.value(QStringLiteral("exit_code")).toInt(), 2);
            QVERIFY(!r.out.contains("Usage:"));
        }
    }

    /// Every command of the list: its --help starts with its own words.
    void everyCommandsHelpNamesIt()
    {
        const Run list = cli({QStringLiteral("--help")});
        QCOMPARE(list.exitCode, 0);
        QStringList commands;
        bool inList = false;
        for (const QString &line : QString::fromUtf8(list.out).split(QLatin1Char('\n'))) {
            if (line == QLatin1String("Commands:")) {
                inList = true;
                continue;
            }
            if (inList && line.isEmpty())
                break;
            if (inList)
                commands << line.trimmed().section(QStringLiteral("  "), 0, 0);
        }
        QVERIFY(commands.size() > 20);
        for (const QString &command : commands) {
            const Run r = cli(command.split(QLatin1Char(' ')) + QStringList {QStringLiteral("--help")});
            QCOMPARE(r.exitCode, 0);
            const QString first = QString::fromUtf8(r.out.left(r.out.indexOf('\n')));
            QVERIFY2(first.startsWith(QStringLiteral("Usage: splinecell-cli ") + command
                                      + QStringLiteral(" [options]")),
                     qPrintable(command + QStringLiteral(": ") + first));
        }
    }

    void dbCheckCreatesAndReportsJson()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("new.db"));
        const Run r = cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), path,
                           QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(r.out, &error);
        QVERIFY2(error.error == QJsonParseError::NoError, r.out.constData());
        const QJsonObject o = doc.object();
        QCOMPARE(o.value(QStringLiteral("path")).toString(), QFileInfo(path).absoluteFilePath());
        QCOMPARE(o.value(QStringLiteral("schema_version")).toInt(),
                 sc::core::storage::Schema::latestVersion());
        QCOMPARE(o.value(QStringLiteral("integrity")).toString(), QStringLiteral("ok"));
        QCOMPARE(o.value(QStringLiteral("journal_mode")).toString(), QStringLiteral("wal"));
        QVERIFY(o.value(QStringLiteral("tables")).toObject().contains(QStringLiteral("schema_version")));
        QVERIFY(QFile::exists(path));

        const Run human = cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), path});
        QCOMPARE(human.exitCode, 0);
        QVERIFY(human.out.contains("schema version"));
        QVERIFY(human.out.contains("opened read-only, nothing changed")); // the second look only reads
    }

    void dbCheckRefusesRandomBytes()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("random.db"));
        QByteArray bytes(8192, '\0');
        QRandomGenerator gen(99);
        for (char &c : bytes)
            c = char(gen.bounded(256));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(bytes);
        }
        const Run r = cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), path,
                           QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(QString::fromUtf8(r.err).contains(QFileInfo(path).absoluteFilePath()), r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(r.out)
                     .object()
                     .value(QStringLiteral("error"))
                     .toObject()
                     .value(QStringLiteral("file"))
                     .toString(),
                 QFileInfo(path).absoluteFilePath());
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), bytes);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList {QStringLiteral("random.db")});
    }

    void jsonFailuresStillPrintOneDocument_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::newRow("unknown option") << QStringList {QStringLiteral("db"), QStringLiteral("check"),
                                                        QStringLiteral("--bogus"), QStringLiteral("--json")}
                                        << 2;
        QTest::newRow("missing option")
            << QStringList {QStringLiteral("learn"), QStringLiteral("--json")} << 2;
        QTest::newRow("missing file")
            << QStringList {QStringLiteral("calibrate"), QStringLiteral("coupling"),
                            QStringLiteral("/nonexistent/g.json"), QStringLiteral("--json")}
            << 1;
    }
    void jsonFailuresStillPrintOneDocument()
    {
        // A script reads exactly one document from stdout, success or not.
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        const Run r = cli(args);
        QCOMPARE(r.exitCode, exitCode);
        QJsonParseError parsed;
        const QJsonDocument doc = QJsonDocument::fromJson(r.out, &parsed);
        QVERIFY2(parsed.error == QJsonParseError::NoError, r.out.constData());
        QCOMPARE(doc.object().value(QStringLiteral("exit_code")).toInt(), exitCode);
        const QString message = doc.object()
                                    .value(QStringLiteral("error"))
                                    .toObject()
                                    .value(QStringLiteral("message"))
                                    .toString();
        QVERIFY(!message.isEmpty());
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData()); // the same words on stderr
    }

    void aMistypedDbPathIsNotAnEmptyDatabase_data()
    {
        QTest::addColumn<QStringList>("command");
        QTest::addColumn<QString>("file"); // relative to the temporary folder
        QTest::addColumn<QString>("says");
        QTest::newRow("audit verify reads") << QStringList {QStringLiteral("audit"), QStringLiteral("verify")}
                                            << QStringLiteral("typo.db") << QStringLiteral("only reads");
        QTest::newRow("user list reads") << QStringList {QStringLiteral("user"), QStringLiteral("list")}
                                         << QStringLiteral("typo.db") << QStringLiteral("only reads");
        QTest::newRow("profile list reads") << QStringList {QStringLiteral("profile"), QStringLiteral("list")}
                                            << QStringLiteral("typo.db") << QStringLiteral("only reads");
        QTest::newRow("db check makes no folders")
            << QStringList {QStringLiteral("db"), QStringLiteral("check")}
            << QStringLiteral("no/such/dir/x.db") << QStringLiteral("does not exist");
        QTest::newRow("learn makes no folders")
            << QStringList {QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("1")}
            << QStringLiteral("no/such/dir/x.db") << QStringLiteral("does not exist");
    }
    void aMistypedDbPathIsNotAnEmptyDatabase()
    {
        // A reading command on a file that is not there would report on an empty database made
        // up on the spot ("audit log intact: 0 records"); a writing one makes the file, but only in
        // a folder that exists.
        QFETCH(QStringList, command);
        QFETCH(QString, file);
        QFETCH(QString, says);
        QTemporaryDir dir;
        const QString path = dir.filePath(file);
        const Run r = cli(command << QStringLiteral("--db") << path);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(QString::fromUtf8(r.err).contains(QFileInfo(path).absoluteFilePath()), r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(says), r.err.constData());
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), QStringList {});
    }

    void guiVersionAndHelpNeedNoDisplay()
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(SPLINECELL_GUI_PATH), {QStringLiteral("--version")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(p.readAllStandardOutput().contains(sc::kVersion));
    }

    void guiScreenshotsWriteOnePngPerPanel()
    {
        QTemporaryDir dir;
        const QString shots = dir.filePath(QStringLiteral("shots"));
        const Run r = runProgram(QStringLiteral(SPLINECELL_GUI_PATH),
                                 {QStringLiteral("--db"), dir.filePath(QStringLiteral("gui.db")),
                                  QStringLiteral("--screenshots"), shots});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QStringList pngs = QDir(shots).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
        QVERIFY(!pngs.isEmpty());
        QCOMPARE(pngs.size(), QString::fromUtf8(r.out).split(QLatin1Char('\n'), Qt::SkipEmptyParts).size());
        QVERIFY(pngs.first().startsWith(QStringLiteral("01-")));
        for (const QString &png : pngs) {
            QFile f(QDir(shots).filePath(png));
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY2(f.size() > 10000 && f.read(8) == QByteArray("\x89PNG\r\n\x1a\n", 8), qPrintable(png));
        }
    }

    void guiScreenshotsWithoutDbLeaveTheUsersDatabaseAlone()
    {
        // The screenshot batch goes into a scratch database, never into the default one.
        QTemporaryDir dir;
        const QString dataHome = dir.filePath(QStringLiteral("data"));
        QVERIFY(QDir().mkpath(dataHome));
        sc::tests::ProgramOptions options;
        options.dataHome = dataHome;
        options.offscreen = true;
        const Run r = sc::tests::runProgram(
            QStringLiteral(SPLINECELL_GUI_PATH),
            {QStringLiteral("--screenshots"), dir.filePath(QStringLiteral("s"))}, options);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(!QDir(dir.filePath(QStringLiteral("s"))).entryList({QStringLiteral("*.png")}).isEmpty());
        QCOMPARE(QDir(dataHome).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), QStringList {});
    }

    void guiRefusesBadDatabase()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.db"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("not a database at all, just text");
        }
        const Run r = runProgram(QStringLiteral(SPLINECELL_GUI_PATH),
                                 {QStringLiteral("--db"), path, QStringLiteral("--screenshots"),
                                  dir.filePath(QStringLiteral("s"))});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(QString::fromUtf8(r.err).contains(QFileInfo(path).absoluteFilePath()));
        QVERIFY(!QDir(dir.filePath(QStringLiteral("s"))).exists());
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
