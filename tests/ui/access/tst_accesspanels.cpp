#include "core/access/AccessControl.h"
#include "core/storage/Database.h"
#include "ui/AppContext.h"
#include "ui/GuiApplication.h"
#include "ui/MainWindow.h"
#include "ui/PanelCatalogue.h"

#include <QAction>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace sc::core::access;
using sc::core::storage::Database;
using sc::ui::AppContext;
using sc::ui::MainWindow;

namespace {
constexpr int kFastIterations = 1000; // the production count is covered by tst_pbkdf2
constexpr int kWaitMs = 20000;
} // namespace

/// @brief Access in the GUI: the fresh-install banner, first admin, log in/out, locked controls,
/// the audit viewer.
class TestAccessPanels : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<AccessControl> m_access;
    std::unique_ptr<MainWindow> m_window;

    template<typename T> T *find(const char *name)
    {
        return m_window->findChild<T *>(QString::fromLatin1(name));
    }

    void showPanel(const QString &id)
    {
        for (int i = 0; i < int(m_window->panels().size()); ++i)
            if (m_window->panels()[std::size_t(i)]->panelId() == id)
                m_window->showPanel(i);
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        sc::ui::GuiApplication::setApplicationIdentity();
        QCoreApplication::setOrganizationName(QStringLiteral("SplineCellAccessTest"));
        QSettings().clear();
        auto db = Database::open(m_dir.filePath(QStringLiteral("access-ui.db")));
        QVERIFY(db);
        m_db = std::move(db).value();
        m_access = std::make_unique<AccessControl>(m_db->path(), kFastIterations);
        AppContext context;
        context.database = m_db.get();
        context.databasePath = m_db->path();
        context.access = m_access.get();
        m_window = std::make_unique<MainWindow>(context, sc::ui::PanelCatalogue::create(context));
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void freshInstallSaysAccessControlIsOff()
    {
        auto *status = find<QLabel>("statusAccess");
        QTRY_COMPARE_WITH_TIMEOUT(status->text(), QStringLiteral("Access control off (no accounts)"),
                                  kWaitMs);
        showPanel(QStringLiteral("accounts"));
        auto *banner = find<QLabel>("accountsBanner");
        QTRY_VERIFY_WITH_TIMEOUT(banner->text().contains(QStringLiteral("Access control is off")), kWaitMs);
        QVERIFY(find<QPushButton>("accountAdd")->isEnabled());
        QVERIFY(!find<QAction>("actionLogin")->isEnabled()); // nothing to log in to yet
    }

    void emptyAuditLogHasNothingToVerify()
    {
        showPanel(QStringLiteral("audit"));
        auto *status = find<QLabel>("auditStatus");
        QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("nothing to verify")), kWaitMs);
        // The columns span the table, the last one taking what the others leave.
        auto *table = find<QTableWidget>("auditTable");
        QTRY_COMPARE_WITH_TIMEOUT(table->horizontalHeader()->length(), table->viewport()->width(), kWaitMs);
        showPanel(QStringLiteral("accounts")); // the audit panel reads the log again when next shown
    }

    void addingTheFirstAdminSwitchesAccessControlOn()
    {
        find<QLineEdit>("accountName")->setText(QStringLiteral("root"));
        auto *level = find<QComboBox>("accountLevel");
        QCOMPARE(level->currentText(), QStringLiteral("admin"));
        find<QLineEdit>("accountPassword")->setText(QStringLiteral("root-password"));
        QTest::mouseClick(find<QPushButton>("accountAdd"), Qt::LeftButton);
        auto *table = find<QTableWidget>("accountsTable");
        QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 1, kWaitMs);
        QTRY_COMPARE_WITH_TIMEOUT(find<QLabel>("statusAccess")->text(),
                                  QStringLiteral("Operator (not logged in)"), kWaitMs);
        QVERIFY(!find<QPushButton>("accountAdd")->isEnabled()); // operators cannot manage accounts
        QVERIFY(
            find<QLabel>("accountsLockedReason")->text().contains(QStringLiteral("needs the admin level")));
        QVERIFY(find<QAction>("actionLogin")->isEnabled());
    }

    void wrongPasswordIsRefusedInTheDialog()
    {
        find<QAction>("actionLogin")->trigger();
        QWidget *dialog = nullptr;
        QTRY_VERIFY_WITH_TIMEOUT(
            (dialog = m_window->findChild<QWidget *>(QStringLiteral("loginDialog"))) != nullptr, kWaitMs);
        dialog->findChild<QLineEdit *>(QStringLiteral("loginName"))->setText(QStringLiteral("root"));
        dialog->findChild<QLineEdit *>(QStringLiteral("loginPassword"))->setText(QStringLiteral("not-it"));
        QTest::mouseClick(dialog->findChild<QPushButton *>(QStringLiteral("loginOk")), Qt::LeftButton);
        auto *message = dialog->findChild<QLabel *>(QStringLiteral("loginMessage"));
        QTRY_VERIFY_WITH_TIMEOUT(message->text().contains(QStringLiteral("wrong password")), kWaitMs);
        QCOMPARE(find<QLabel>("statusAccess")->text(), QStringLiteral("Operator (not logged in)"));

        dialog->findChild<QLineEdit *>(QStringLiteral("loginPassword"))
            ->setText(QStringLiteral("root-password"));
        QTest::mouseClick(dialog->findChild<QPushButton *>(QStringLiteral("loginOk")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(find<QLabel>("statusAccess")->text(), QStringLiteral("Admin: root"),
                                  kWaitMs);
        QVERIFY(find<QPushButton>("accountAdd")->isEnabled());
    }

    void idleLogoutReturnsToOperator()
    {
        m_access->setIdleLogoutSeconds(60);
        const QDateTime t = QDateTime::currentDateTimeUtc();
        m_access->noteActivity(t);
        m_access->checkIdle(t.addSecs(59));
        QCOMPARE(m_access->session().user, QStringLiteral("root"));
        m_access->checkIdle(t.addSecs(61));
        QTRY_COMPARE_WITH_TIMEOUT(find<QLabel>("statusAccess")->text(),
                                  QStringLiteral("Operator (not logged in)"), kWaitMs);
        QVERIFY(!find<QPushButton>("accountAdd")->isEnabled());
    }

    void auditPanelShowsTheChangeAndAnIntactChain()
    {
        showPanel(QStringLiteral("audit"));
        auto *table = find<QTableWidget>("auditTable");
        QTRY_COMPARE_WITH_TIMEOUT(table->rowCount(), 1, kWaitMs);
        QCOMPARE(table->item(0, 4)->text(), QStringLiteral("user.add"));
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("(access control off)"));
        QVERIFY(find<QLabel>("auditStatus")->text().contains(QStringLiteral("intact")));
    }

    void cleanupTestCase()
    {
        m_window.reset();
        m_access.reset();
        m_db.reset();
    }
};

QTEST_MAIN(TestAccessPanels)
#include "tst_accesspanels.moc"
