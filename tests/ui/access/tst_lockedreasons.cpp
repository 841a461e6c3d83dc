#include "core/access/AccessControl.h"
#include "core/storage/Database.h"
#include "ui/AppContext.h"
#include "ui/ElementCalibrationPanel.h"
#include "ui/GuiApplication.h"
#include "ui/LockedReasonLabel.h"
#include "ui/MainWindow.h"
#include "ui/PanelCatalogue.h"

#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace sc::core::access;
using sc::core::storage::Database;
using sc::ui::AppContext;
using sc::ui::ElementCalibrationPanel;
using sc::ui::LockedReasonLabel;
using sc::ui::MainWindow;

namespace {
constexpr int kFastIterations = 1000; // the production count is covered by tst_pbkdf2
constexpr int kWaitMs = 20000;
const QString kAcceptReason = QStringLiteral("Accepting a calibration needs the technician level — log in");
const QString kAccountsReason = QStringLiteral("Managing accounts needs the admin level");
} // namespace

/// @brief Locked controls say why: the reason appears when the level is too low and goes away
/// when someone with the level logs in, in the Element calibration and Accounts panels.
class TestLockedReasons : public QObject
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

    /// Waits until the status bar shows @p who.
    void waitForSession(const QString &who)
    {
        QTRY_COMPARE_WITH_TIMEOUT(find<QLabel>("statusAccess")->text(), who, kWaitMs);
    }

    void loginAs(const QString &name, const QString &password, const QString &who)
    {
        m_access->login(name, password);
        waitForSession(who);
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        sc::ui::GuiApplication::setApplicationIdentity();
        QCoreApplication::setOrganizationName(QStringLiteral("SplineCellLockedReasonsTest"));
        QSettings().clear();
        auto db = Database::open(m_dir.filePath(QStringLiteral("locked.db")));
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

    void reasonTextNamesTheLevelAndWhoIsLoggedIn()
    {
        QCOMPARE(LockedReasonLabel::reason(Permission::AcceptCalibration, Session::accessControlDisabled()),
                 QString());
        QCOMPARE(
            LockedReasonLabel::reason(Permission::AcceptCalibration, Session::anonymousOperator()),
            QStringLiteral("Accepting a calibration needs the technician level — log in (File → Log in)."));
        const Session tech = Session::loggedIn(QStringLiteral("tess"), AccessLevel::Technician,
                                               QDateTime::currentDateTimeUtc());
        QCOMPARE(LockedReasonLabel::reason(Permission::AcceptCalibration, tech), QString());
        QCOMPARE(
            LockedReasonLabel::reason(Permission::ManageExperience, tech),
            QStringLiteral("Changing the experience database needs the engineer level; Technician: tess — "
                           "log in as an engineer or higher (File → Log in)."));
    }

    void accessControlOffLocksNothing()
    {
        waitForSession(QStringLiteral("Access control off (no accounts)"));
        QVERIFY(find<LockedReasonLabel>("acceptLockedReason")->isHidden());
        QVERIFY(find<QPushButton>("acceptButton")->isEnabled());
        QVERIFY(find<LockedReasonLabel>("accountsLockedReason")->isHidden());
        QVERIFY(find<QPushButton>("accountAdd")->isEnabled());
    }

    void operatorSeesWhyAcceptAndAccountsAreLocked()
    {
        m_access->addAccount(QStringLiteral("root"), AccessLevel::Admin, QStringLiteral("root-password"));
        waitForSession(QStringLiteral("Operator (not logged in)"));
        loginAs(QStringLiteral("root"), QStringLiteral("root-password"), QStringLiteral("Admin: root"));
        QSignalSpy done(m_access.get(), &AccessControl::operationFinished);
        m_access->addAccount(QStringLiteral("tess"), AccessLevel::Technician,
                             QStringLiteral("tess-password"));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, kWaitMs);
        QVERIFY2(done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
        m_access->logout();
        waitForSession(QStringLiteral("Operator (not logged in)"));

        auto *acceptReason = find<LockedReasonLabel>("acceptLockedReason");
        QTRY_VERIFY_WITH_TIMEOUT(!acceptReason->isHidden(), kWaitMs);
        QVERIFY2(acceptReason->text().startsWith(kAcceptReason), qPrintable(acceptReason->text()));
        QVERIFY(!find<QPushButton>("acceptButton")->isEnabled());
        QCOMPARE(find<QPushButton>("acceptButton")->toolTip(), acceptReason->text());
        auto *accountsReason = find<LockedReasonLabel>("accountsLockedReason");
        QVERIFY(!accountsReason->isHidden());
        QVERIFY(accountsReason->text().startsWith(kAccountsReason));
        for (const char *control : {"accountAdd", "accountRemove", "accountSetLevel"})
            QVERIFY2(!find<QPushButton>(control)->isEnabled(), control);
        QVERIFY(!find<QLineEdit>("accountName")->isEnabled());
    }

    void coreStillRefusesTheOperator()
    {
        // The button is locked, but a call that gets past it is refused in core.
        auto *panel = m_window->findChild<ElementCalibrationPanel *>(QStringLiteral("element-calibration"));
        QVERIFY(panel);
        QVERIFY(panel->loadShippedTables(2).hasValue());
        find<QLineEdit>("sensorSerialEdit")->setText(QStringLiteral("WS-LOCKED"));
        QSignalSpy failed(panel, &ElementCalibrationPanel::calibrationAcceptFailed);
        QSignalSpy accepted(panel, &ElementCalibrationPanel::calibrationAccepted);
        QVERIFY(panel->acceptCalibration().hasValue());
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, kWaitMs);
        QVERIFY2(failed.first().at(0).toString().contains(QStringLiteral("permission denied")),
                 qPrintable(failed.first().at(0).toString()));
        QCOMPARE(accepted.count(), 0);
    }

    void technicianUnlocksAcceptOnly()
    {
        loginAs(QStringLiteral("tess"), QStringLiteral("tess-password"), QStringLiteral("Technician: tess"));
        auto *acceptReason = find<LockedReasonLabel>("acceptLockedReason");
        QTRY_VERIFY_WITH_TIMEOUT(acceptReason->isHidden(), kWaitMs);
        QVERIFY(find<QPushButton>("acceptButton")->isEnabled());
        auto *accountsReason = find<LockedReasonLabel>("accountsLockedReason");
        QVERIFY(!accountsReason->isHidden());
        QVERIFY2(accountsReason->text().contains(QStringLiteral("Technician: tess — log in as an admin")),
                 qPrintable(accountsReason->text()));
        QVERIFY(!find<QPushButton>("accountAdd")->isEnabled());

        // Now the same acceptance goes through.
        auto *panel = m_window->findChild<ElementCalibrationPanel *>(QStringLiteral("element-calibration"));
        QVERIFY(panel);
        QSignalSpy accepted(panel, &ElementCalibrationPanel::calibrationAccepted);
        QVERIFY(panel->acceptCalibration().hasValue());
        QTRY_COMPARE_WITH_TIMEOUT(accepted.count(), 1, kWaitMs);
    }

    void logoutLocksAgainAndAdminUnlocksEverything()
    {
        m_access->logout();
        waitForSession(QStringLiteral("Operator (not logged in)"));
        auto *acceptReason = find<LockedReasonLabel>("acceptLockedReason");
        QTRY_VERIFY_WITH_TIMEOUT(!acceptReason->isHidden(), kWaitMs);
        QVERIFY(acceptReason->text().startsWith(kAcceptReason));
        QVERIFY(!find<QPushButton>("acceptButton")->isEnabled());

        loginAs(QStringLiteral("root"), QStringLiteral("root-password"), QStringLiteral("Admin: root"));
        QTRY_VERIFY_WITH_TIMEOUT(acceptReason->isHidden(), kWaitMs);
        QVERIFY(find<LockedReasonLabel>("accountsLockedReason")->isHidden());
        QVERIFY(find<QPushButton>("acceptButton")->isEnabled());
        QVERIFY(find<QPushButton>("accountAdd")->isEnabled());
        QCOMPARE(find<QPushButton>("acceptButton")->toolTip(),
                 QStringLiteral("Store the six element fits as a new calibration version"));
    }

    void cleanupTestCase()
    {
        m_window.reset();
        m_access.reset();
        m_db.reset();
    }
};

QTEST_MAIN(TestLockedReasons)
#include "tst_lockedreasons.moc"
