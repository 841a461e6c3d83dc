#include "core/storage/Schema.h"

#include "tests/support/ProgramRun.h"
#include "tests/support/SchemaFiles.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using sc::core::storage::Schema;

namespace {

sc::tests::ProgramRun cli(const QStringList &args)
{
    sc::tests::ProgramOptions o;
    o.dataHome = QDir::tempPath() + QStringLiteral("/splinecell-dbmigratecli-test-data");
    return sc::tests::runCli(args, o);
}

} // namespace

/// @brief `db migrate`: the command that upgrades an older file, which reading commands name.
class TestDbMigrateCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void upgradesAnOlderFile_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<bool>("wal");
        QTest::newRow("schema 3, WAL") << 3 << true;
        QTest::newRow("schema 6, rollback journal") << 6 << false;
        QTest::newRow("current") << Schema::latestVersion() << true;
    }

    void upgradesAnOlderFile()
    {
        QFETCH(int, version);
        QFETCH(bool, wal);
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("old.db"))).absoluteFilePath();
        QVERIFY(sc::tests::makeSchemaFile(path, version, wal));
        auto r = cli({QStringLiteral("db"), QStringLiteral("migrate"), QStringLiteral("--db"), path,
                      QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("schema_version_before")).toInt(), version);
        QCOMPARE(o.value(QStringLiteral("schema_version")).toInt(), Schema::latestVersion());
        QCOMPARE(o.value(QStringLiteral("migrations_applied")).toInt(), Schema::latestVersion() - version);
        // Now what needed the newer schema reads it.
        r = cli({QStringLiteral("audit"), QStringLiteral("verify"), QStringLiteral("--db"), path});
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }

    void refusesWhatItMustNotTouch_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("message");
        QTest::newRow("missing") << QStringLiteral("missing") << QStringLiteral("no such database");
        QTest::newRow("newer") << QStringLiteral("newer") << QStringLiteral("newer SplineCell");
    }

    void refusesWhatItMustNotTouch()
    {
        QFETCH(QString, kind);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("x.db"))).absoluteFilePath();
        if (kind == QLatin1String("newer"))
            QVERIFY(sc::tests::makeFutureSchemaFile(path, Schema::latestVersion() + 1));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);
        const auto r = cli({QStringLiteral("db"), QStringLiteral("migrate"), QStringLiteral("--db"), path});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(path.toUtf8()) && r.err.contains(message.toUtf8()), r.err.constData());
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }
};

QTEST_GUILESS_MAIN(TestDbMigrateCli)
#include "tst_dbmigratecli.moc"
