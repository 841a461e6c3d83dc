#include "core/storage/Schema.h"
#include "ui/AppContext.h"
#include "ui/DatabasePanel.h"

#include "tests/support/SchemaFiles.h"

#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using sc::core::storage::Schema;
using sc::ui::AppContext;
using sc::ui::DatabasePanel;

namespace {
constexpr int kAnswerWaitMs = 30000; ///< a bound on a hung inspection, not a timing check
}

/// @brief The Database panel shows a file as it is — an older schema too — and leaves it as it was.
class TestDatabasePanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void showsTheFileWithoutChangingIt_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<bool>("wal");
        QTest::newRow("current, WAL") << Schema::latestVersion() << true;
        QTest::newRow("schema 3, WAL") << 3 << true;
        QTest::newRow("schema 5, rollback journal") << 5 << false;
    }

    void showsTheFileWithoutChangingIt()
    {
        QFETCH(int, version);
        QFETCH(bool, wal);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("plant.db"));
        QVERIFY(sc::tests::makeSchemaFile(path, version, wal));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);
        {
            AppContext context;
            context.databasePath = path;
            DatabasePanel panel(context);
            QSignalSpy refreshed(&panel, &DatabasePanel::refreshed);
            panel.refresh(true);
            QVERIFY(refreshed.wait(kAnswerWaitMs));
            const auto *schema = panel.findChild<QLabel *>(QStringLiteral("databaseSchema"));
            QVERIFY(schema);
            QVERIFY2(schema->text().startsWith(QString::number(version) + QLatin1Char(' ')),
                     qPrintable(schema->text()));
            QCOMPARE(panel.findChild<QLabel *>(QStringLiteral("databaseIntegrity"))->text(),
                     QStringLiteral("ok"));
        }
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }
};

QTEST_MAIN(TestDatabasePanel)
#include "tst_databasepanel.moc"
