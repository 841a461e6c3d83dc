#include "core/storage/DatabaseInspector.h"
#include "core/storage/Schema.h"

#include "tests/support/SchemaFiles.h"

#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using sc::core::storage::DatabaseInfo;
using sc::core::storage::DatabaseInspector;
using sc::core::storage::Schema;

/// @brief What the Database panel shows comes from an inspection that leaves the file as it was:
/// no WAL switch, no migration, nothing beside it — and any schema shown as it is.
class TestDatabaseInspector : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void inspectsWithoutChangingTheFile_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<bool>("wal");
        QTest::addColumn<bool>("full");
        QTest::newRow("current, WAL, quick") << Schema::latestVersion() << true << false;
        QTest::newRow("current, WAL, full") << Schema::latestVersion() << true << true;
        QTest::newRow("current, rollback journal") << Schema::latestVersion() << false << true;
        QTest::newRow("schema 3, WAL") << 3 << true << true;
        QTest::newRow("schema 1, rollback journal") << 1 << false << false;
    }

    void inspectsWithoutChangingTheFile()
    {
        QFETCH(int, version);
        QFETCH(bool, wal);
        QFETCH(bool, full);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("plant.db"));
        QVERIFY(sc::tests::makeSchemaFile(path, version, wal));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);

        DatabaseInspector inspector;
        QSignalSpy inspected(&inspector, &DatabaseInspector::inspected);
        QSignalSpy failed(&inspector, &DatabaseInspector::failed);
        inspector.inspect(path, full);
        QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
        QCOMPARE(inspected.size(), 1);
        const auto info = inspected.first().first().value<DatabaseInfo>();
        QCOMPARE(info.schemaVersion, version); // as the file has it, not migrated
        QCOMPARE(info.latestSchemaVersion, Schema::latestVersion());
        QCOMPARE(info.journalMode, wal ? QStringLiteral("wal") : QStringLiteral("delete"));
        QVERIFY(info.integrityOk);
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }

    void refusalsNameTheFile_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("message");
        QTest::newRow("missing") << QStringLiteral("missing") << QStringLiteral("does not exist");
        QTest::newRow("newer schema") << QStringLiteral("newer")
                                      << QStringLiteral("schema version %1").arg(Schema::latestVersion() + 1);
    }

    void refusalsNameTheFile()
    {
        QFETCH(QString, kind);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("plant.db"))).absoluteFilePath();
        if (kind == QLatin1String("newer"))
            QVERIFY(sc::tests::makeFutureSchemaFile(path, Schema::latestVersion() + 1));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);

        DatabaseInspector inspector;
        QSignalSpy failed(&inspector, &DatabaseInspector::failed);
        inspector.inspect(path, false);
        QCOMPARE(failed.size(), 1);
        const QString text = failed.first().first().toString();
        QVERIFY2(text.contains(path) && text.contains(message), qPrintable(text));
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries); // a missing file was not created
    }
};

QTEST_GUILESS_MAIN(TestDatabaseInspector)
#include "tst_databaseinspector.moc"
