#include "core/access/AccessSchema.h"
#include "core/storage/Schema.h"
#include "ui/AppContext.h"
#include "ui/AuditPanel.h"

#include "tests/support/SchemaFiles.h"

#include <QFileInfo>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using sc::core::storage::Schema;
using sc::ui::AppContext;
using sc::ui::AuditPanel;

namespace {
constexpr int kAnswerWaitMs = 30000; ///< a bound on a hung verification, not a timing check
}

/// @brief The Audit log panel verifies a log without changing its file, and says which file is too
/// old to verify and how to upgrade it.
class TestAuditPanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void verifiesWithoutChangingTheFile_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<QStringList>("status");
        const int head = sc::core::access::AccessSchema::headMigration().version;
        QTest::newRow("current") << Schema::latestVersion()
                                 << QStringList {QStringLiteral("The audit log is empty")};
        QTest::newRow("before the log's head")
            << head - 1
            << QStringList {QStringLiteral("Cannot read the audit log"),
                            QStringLiteral("schema version %1").arg(head - 1), QStringLiteral("db migrate")};
    }

    void verifiesWithoutChangingTheFile()
    {
        QFETCH(int, version);
        QFETCH(QStringList, status);
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("audit.db"))).absoluteFilePath();
        QVERIFY(sc::tests::makeSchemaFile(path, version));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);
        {
            AppContext context;
            context.databasePath = path;
            AuditPanel panel(context);
            QSignalSpy refreshed(&panel, &AuditPanel::refreshed);
            panel.refresh();
            QVERIFY(refreshed.wait(kAnswerWaitMs));
            const QString text = panel.findChild<QLabel *>(QStringLiteral("auditStatus"))->text();
            for (const QString &part : status)
                QVERIFY2(text.contains(part), qPrintable(text));
            if (status.size() > 1)
                QVERIFY2(text.contains(path), qPrintable(text));
        }
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }
};

QTEST_MAIN(TestAuditPanel)
#include "tst_auditpanel.moc"
