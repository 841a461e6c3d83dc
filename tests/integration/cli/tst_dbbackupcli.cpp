// `splinecell-cli db backup FILE` on real SQLite files: the copy holds the same assemblies and
// experience as the database; an existing FILE is refused and left as it was; usage errors and a
// mistyped --db are refused without creating anything.
#include "tests/support/ProgramRun.h"
#include "tests/support/SchemaFiles.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sc::tests::ProgramRun;

Run cli(const QStringList &args)
{
    return sc::tests::runCli(args, {});
}

QJsonObject experienceOf(const QString &db)
{
    const Run r = cli({QStringLiteral("experience"), QStringLiteral("show"), QStringLiteral("--db"), db,
                       QStringLiteral("--json")});
    QJsonObject o = QJsonDocument::fromJson(r.out).object();
    o.remove(QStringLiteral("database"));
    return o;
}

} // namespace

class TstDbBackupCli : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_db;

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_db = m_dir.filePath(QStringLiteral("cell.db"));
        const Run r = cli({QStringLiteral("learn"), QStringLiteral("--assemblies"), QStringLiteral("8"),
                           QStringLiteral("--db"), m_db});
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }

    void copiesTheDatabase()
    {
        const QString copy = m_dir.filePath(QStringLiteral("copy.db"));
        const Run r = cli({QStringLiteral("db"), QStringLiteral("backup"), copy, QStringLiteral("--db"), m_db,
                           QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("backup")).toString(), copy);
        QVERIFY(o.value(QStringLiteral("schema_version")).toInt() > 0);
        QCOMPARE(o.value(QStringLiteral("size_bytes")).toInteger(), QFileInfo(copy).size());
        const QJsonObject source = experienceOf(m_db);
        QCOMPARE(source.value(QStringLiteral("assemblies")).toInt(), 8);
        QCOMPARE(experienceOf(copy), source);
    }

    void anOlderFileIsCopiedAsItIs()
    {
        // A backup before an upgrade: the source is read, not migrated; the copy keeps its schema.
        QTemporaryDir dir;
        const QString old = dir.filePath(QStringLiteral("old.db"));
        QVERIFY(sc::tests::makeSchemaFile(old, 3));
        const QByteArray before = sc::tests::fileDigest(old);
        const QStringList entries = sc::tests::folderEntries(old);
        const QString copy = QDir(dir.path()).filePath(QStringLiteral("copies/old-copy.db"));
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("copies")));
        const Run r = cli({QStringLiteral("db"), QStringLiteral("backup"), copy, QStringLiteral("--db"), old,
                           QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QStringLiteral("schema_version")).toInt(), 3);
        QCOMPARE(sc::tests::fileDigest(old), before);
        QCOMPARE(sc::tests::folderEntries(old), entries);
    }

    void refuses_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("says");
        QTest::newRow("no file") << QStringList {} << 2 << "name the file to write";
        QTest::newRow("two files") << QStringList {QStringLiteral("a.db"), QStringLiteral("b.db")} << 2
                                   << "unexpected argument 'b.db'";
        QTest::newRow("existing file") << QStringList {QStringLiteral("@taken")} << 1 << "already exists";
    }
    void refuses()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, says);
        const QString taken = m_dir.filePath(QStringLiteral("taken.db"));
        QFile f(taken);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("keep me");
        f.close();
        args.replaceInStrings(QStringLiteral("@taken"), taken);
        const Run r = cli(QStringList {QStringLiteral("db"), QStringLiteral("backup")} + args
                          + QStringList {QStringLiteral("--db"), m_db});
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(QString::fromUtf8(r.err).contains(says), r.err.constData());
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("keep me"));
    }

    void aMistypedDatabaseIsNotCreated()
    {
        const QString typo = m_dir.filePath(QStringLiteral("cel.db"));
        const QString copy = m_dir.filePath(QStringLiteral("never.db"));
        const Run r
            = cli({QStringLiteral("db"), QStringLiteral("backup"), copy, QStringLiteral("--db"), typo});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no such database"), r.err.constData());
        QVERIFY(!QFile::exists(typo));
        QVERIFY(!QFile::exists(copy));
    }
};

QTEST_GUILESS_MAIN(TstDbBackupCli)
#include "tst_dbbackupcli.moc"
