#include "core/access/AccountStore.h"
#include "core/access/AuditLog.h"
#include "core/storage/Database.h"

#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace sc::core::access;
using sc::core::storage::Database;

namespace {
constexpr int kFastIterations = 1000; // the production count is exercised in tst_pbkdf2
}

/// @brief Accounts: first admin, levels enforced, lock-out, audit records of every change.
class TestAccountStore : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<Database> m_db;
    QDateTime m_now;
    std::unique_ptr<AccountStore> m_store;

    Session admin() const { return Session::loggedIn(QStringLiteral("root"), AccessLevel::Admin, m_now); }

private Q_SLOTS:
    void init()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_dir = std::make_unique<QTemporaryDir>();
        auto db = Database::open(m_dir->filePath(QStringLiteral("accounts.db")));
        QVERIFY(db);
        m_db = std::move(db).value();
        m_now = QDateTime(QDate(2026, 12, 12), QTime(8, 0), Qt::UTC);
        m_store = std::make_unique<AccountStore>(
            *m_db, [this] { return m_now; }, kFastIterations);
    }
    void cleanup()
    {
        m_store.reset();
        m_db.reset();
        m_dir.reset();
    }

    void freshInstallHasAccessControlOff()
    {
        QCOMPARE(*m_store->hasAccounts(), false);
        const Session s = *m_store->startupSession();
        QVERIFY(s.accessControlOff);
        QVERIFY(s.allows(Permission::ManageAccounts));
        QCOMPARE(s.describe(), QStringLiteral("Access control off (no accounts)"));
    }

    void firstAccountMustBeAdmin()
    {
        const Session off = Session::accessControlDisabled();
        auto refused
            = m_store->add(off, QStringLiteral("bob"), AccessLevel::Operator, QStringLiteral("password1"));
        QVERIFY(!refused);
        QCOMPARE(refused.error().field, QStringLiteral("level"));
        QVERIFY(m_store->add(off, QStringLiteral("root"), AccessLevel::Admin, QStringLiteral("password1")));
        const Session s = *m_store->startupSession();
        QVERIFY(!s.accessControlOff);
        QVERIFY(s.level == AccessLevel::Operator); // once an account exists, start at operator
    }

    void levelsAreEnforced_data()
    {
        QTest::addColumn<int>("level");
        QTest::addColumn<int>("permission");
        QTest::addColumn<bool>("allowed");
        const auto row = [](const char *name, AccessLevel l, Permission p, bool a) {
            QTest::newRow(name) << int(l) << int(p) << a;
        };
        row("operator runs production", AccessLevel::Operator, Permission::RunProduction, true);
        row("operator accepts calibration", AccessLevel::Operator, Permission::AcceptCalibration, false);
        row("operator edits profile", AccessLevel::Operator, Permission::EditProfile, false);
        row("operator resets experience", AccessLevel::Operator, Permission::ManageExperience, false);
        row("technician accepts calibration", AccessLevel::Technician, Permission::AcceptCalibration, true);
        row("technician activates profile", AccessLevel::Technician, Permission::ActivateProfile, false);
        row("engineer activates profile", AccessLevel::Engineer, Permission::ActivateProfile, true);
        row("engineer resets experience", AccessLevel::Engineer, Permission::ManageExperience, true);
        row("engineer manages accounts", AccessLevel::Engineer, Permission::ManageAccounts, false);
        row("admin manages accounts", AccessLevel::Admin, Permission::ManageAccounts, true);
    }

    void levelsAreEnforced()
    {
        QFETCH(int, level);
        QFETCH(int, permission);
        QFETCH(bool, allowed);
        const Session s = Session::loggedIn(QStringLiteral("u"), AccessLevel(level), m_now);
        QCOMPARE(s.allows(Permission(permission)), allowed);
        const auto r = s.require(Permission(permission));
        QCOMPARE(bool(r), allowed);
        if (!allowed)
            QVERIFY(r.error().message.contains(QStringLiteral("permission denied")));
    }

    void onlyAdminsManageAccounts()
    {
        QVERIFY(m_store->add(Session::accessControlDisabled(), QStringLiteral("root"), AccessLevel::Admin,
                             QStringLiteral("password1")));
        const Session engineer = Session::loggedIn(QStringLiteral("eve"), AccessLevel::Engineer, m_now);
        auto refused = m_store->add(engineer, QStringLiteral("mallory"), AccessLevel::Admin,
                                    QStringLiteral("password1"));
        QVERIFY(!refused);
        QVERIFY(refused.error().message.contains(QStringLiteral("manage accounts")));
        QVERIFY(!m_store->add(Session::anonymousOperator(), QStringLiteral("x"), AccessLevel::Operator,
                              QStringLiteral("password1")));
        QCOMPARE(m_store->list()->size(), 1);
    }

    void badAccountInputIsRefused_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("password");
        QTest::addColumn<QString>("field");
        QTest::newRow("empty name") << QString() << QStringLiteral("password1") << QStringLiteral("name");
        QTest::newRow("space in name")
            << QStringLiteral("a b") << QStringLiteral("password1") << QStringLiteral("name");
        QTest::newRow("short password")
            << QStringLiteral("alice") << QStringLiteral("short") << QStringLiteral("password");
        QTest::newRow("duplicate name")
            << QStringLiteral("root") << QStringLiteral("password1") << QStringLiteral("name");
    }

    void badAccountInputIsRefused()
    {
        QFETCH(QString, name);
        QFETCH(QString, password);
        QFETCH(QString, field);
        QVERIFY(m_store->add(Session::accessControlDisabled(), QStringLiteral("root"), AccessLevel::Admin,
                             QStringLiteral("password1")));
        auto r = m_store->add(admin(), name, AccessLevel::Operator, password);
        QVERIFY(!r);
        QCOMPARE(r.error().field, field);
        QCOMPARE(m_store->list()->size(), 1);
    }

    void loginAndLockout()
    {
        QVERIFY(m_store->add(Session::accessControlDisabled(), QStringLiteral("root"), AccessLevel::Admin,
                             QStringLiteral("password1")));
        QVERIFY(m_store->add(admin(), QStringLiteral("tess"), AccessLevel::Technician,
                             QStringLiteral("gauge-bridge")));

        auto ok = m_store->login(QStringLiteral("tess"), QStringLiteral("gauge-bridge"));
        QVERIFY(ok);
        QVERIFY(ok->level == AccessLevel::Technician);
        QCOMPARE(ok->user, QStringLiteral("tess"));

        auto unknown = m_store->login(QStringLiteral("nobody"), QStringLiteral("gauge-bridge"));
        auto wrong = m_store->login(QStringLiteral("tess"), QStringLiteral("wrong-one"));
        QVERIFY(!unknown && !wrong);
        QCOMPARE(unknown.error().message, wrong.error().message); // does not reveal which names exist

        for (int i = 1; i < AccountStore::kMaxFailedAttempts - 1; ++i)
            QVERIFY(!m_store->login(QStringLiteral("tess"), QStringLiteral("wrong-one")));
        auto locking = m_store->login(QStringLiteral("tess"), QStringLiteral("wrong-one"));
        QVERIFY(locking.error().message.contains(QStringLiteral("now locked")));
        auto locked = m_store->login(QStringLiteral("tess"), QStringLiteral("gauge-bridge"));
        QVERIFY(!locked);
        QVERIFY(locked.error().message.contains(QStringLiteral("locked")));

        m_now = m_now.addSecs(AccountStore::kLockoutSeconds + 1);
        QVERIFY(m_store->login(QStringLiteral("tess"), QStringLiteral("gauge-bridge")));
    }

    void lastAdminCannotBeRemovedOrDemoted()
    {
        QVERIFY(m_store->add(Session::accessControlDisabled(), QStringLiteral("root"), AccessLevel::Admin,
                             QStringLiteral("password1")));
        QVERIFY(
            m_store->add(admin(), QStringLiteral("op"), AccessLevel::Operator, QStringLiteral("password1")));
        QVERIFY(!m_store->remove(admin(), QStringLiteral("root")));
        QVERIFY(!m_store->setLevel(admin(), QStringLiteral("root"), AccessLevel::Engineer));
        QVERIFY(m_store->setLevel(admin(), QStringLiteral("op"), AccessLevel::Engineer));
        QVERIFY(m_store->remove(admin(), QStringLiteral("op")));
        QVERIFY(!m_store->remove(admin(), QStringLiteral("op")));
    }

    void removingTheOnlyAccountSwitchesAccessControlOff()
    {
        QVERIFY(m_store->add(Session::accessControlDisabled(), QStringLiteral("root"), AccessLevel::Admin,
                             QStringLiteral("password1")));
        QVERIFY(!m_store->setLevel(admin(), QStringLiteral("root"),
                                   AccessLevel::Operator)); // nobody could manage
        QVERIFY(m_store->remove(admin(), QStringLiteral("root")));
        QVERIFY(m_store->startupSession()->accessControlOff);
    }

    void ownPasswordOnly()
    {
        QVERIFY(m_store->add(Session::accessControlDisabled(), QStringLiteral("root"), AccessLevel::Admin,
                             QStringLiteral("password1")));
        QVERIFY(
            m_store->add(admin(), QStringLiteral("op"), AccessLevel::Operator, QStringLiteral("password1")));
        QVERIFY(
            m_store->add(admin(), QStringLiteral("op2"), AccessLevel::Operator, QStringLiteral("password1")));
        const Session op = *m_store->login(QStringLiteral("op"), QStringLiteral("password1"));
        QVERIFY(m_store->setPassword(op, QStringLiteral("op"), QStringLiteral("new-password")));
        QVERIFY(!m_store->setPassword(op, QStringLiteral("op2"), QStringLiteral("new-password")));
        QVERIFY(m_store->login(QStringLiteral("op"), QStringLiteral("new-password")));
        QVERIFY(!m_store->login(QStringLiteral("op"), QStringLiteral("password1")));
    }

    void everyChangeIsAudited()
    {
        QVERIFY(m_store->add(Session::accessControlDisabled(), QStringLiteral("root"), AccessLevel::Admin,
                             QStringLiteral("password1")));
        QVERIFY(
            m_store->add(admin(), QStringLiteral("op"), AccessLevel::Operator, QStringLiteral("password1")));
        QVERIFY(m_store->setLevel(admin(), QStringLiteral("op"), AccessLevel::Technician));
        QVERIFY(m_store->setPassword(admin(), QStringLiteral("op"), QStringLiteral("password2")));
        QVERIFY(m_store->remove(admin(), QStringLiteral("op")));
        QVERIFY(!m_store->add(Session::anonymousOperator(), QStringLiteral("z"), AccessLevel::Operator,
                              QStringLiteral("password1")));
        QSqlDatabase c = m_db->connection();
        auto records = AuditLog::list(c);
        QVERIFY(records);
        QStringList actions;
        for (auto it = records->rbegin(); it != records->rend(); ++it)
            actions << it->action;
        QCOMPARE(actions,
                 (QStringList {QStringLiteral("user.add"), QStringLiteral("user.add"),
                               QStringLiteral("user.level"), QStringLiteral("user.password"),
                               QStringLiteral("user.remove")}));
        QCOMPARE(records->last().actor, QStringLiteral("(access control off)"));
        QCOMPARE(records->first().actor, QStringLiteral("root"));
        QCOMPARE(records->at(2).before, QStringLiteral("level operator"));
        QCOMPARE(records->at(2).after, QStringLiteral("level technician"));
        QVERIFY(AuditLog::verify(c)->ok);
    }
};

QTEST_GUILESS_MAIN(TestAccountStore)
#include "tst_accountstore.moc"
