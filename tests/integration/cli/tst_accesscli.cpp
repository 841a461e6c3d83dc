#include "tests/support/ProgramRun.h"
#include <QDir>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sc::tests::ProgramRun;

Run cli(const QStringList &args, const QByteArray &stdinText = {}, const QString &password = {})
{
    return sc::tests::runCliTyping(args, stdinText, password);
}

} // namespace

/// @brief Accounts and the audit log from the command line, as an admin would use them.
class TestAccessCli : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;

    QStringList withDb(QStringList args) const
    {
        return args << QStringLiteral("--db") << m_db << QStringLiteral("--json");
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_db = m_dir.filePath(QStringLiteral("access.db"));
        QVERIFY(cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), m_db}).exitCode
                == 0); // a fresh file: the reading commands below do not create one
    }

    void freshInstallSaysAccessControlIsOff()
    {
        const Run r = cli(withDb({QStringLiteral("user"), QStringLiteral("list")}));
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(r.out).object().value(QStringLiteral("access_control")).toString(),
                 QStringLiteral("off"));
        const Run human = cli({QStringLiteral("user"), QStringLiteral("list"), QStringLiteral("--db"), m_db});
        QVERIFY(human.out.contains("Access control is OFF"));
    }

    void firstAdminThenLevelsAreEnforced()
    {
        QCOMPARE(cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("root"),
                             QStringLiteral("admin")}),
                     "root-password\n")
                     .exitCode,
                 0);
        // Now access control is on: nobody logged in is an operator and cannot add accounts.
        Run r = cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("op"),
                            QStringLiteral("operator")}),
                    "op-password\n");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("permission denied"), r.err.constData());

        r = cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("op"),
                        QStringLiteral("operator"), QStringLiteral("--user"), QStringLiteral("root")}),
                "op-password\n", QStringLiteral("wrong-password"));
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("wrong password"));

        r = cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("op"),
                        QStringLiteral("operator"), QStringLiteral("--user"), QStringLiteral("root")}),
                "op-password\n", QStringLiteral("root-password"));
        QCOMPARE(r.exitCode, 0);

        r = cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("op2"),
                        QStringLiteral("engineer"), QStringLiteral("--user"), QStringLiteral("op")}),
                "op2-password\n", QStringLiteral("op-password"));
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("permission denied"));

        r = cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("x"),
                        QStringLiteral("wizard"), QStringLiteral("--user"), QStringLiteral("root")}),
                "x-password\n", QStringLiteral("root-password"));
        QCOMPARE(r.exitCode, 2);
    }

    void aMissingPasswordIsNotAWrongOne()
    {
        // Five wrong passwords lock an account; five runs with no password at all must not.
        for (int i = 0; i < 6; ++i) {
            const Run r = cli({QStringLiteral("user"), QStringLiteral("list"), QStringLiteral("--db"), m_db,
                               QStringLiteral("--user"), QStringLiteral("root")});
            QCOMPARE(r.exitCode, 1);
            QVERIFY2(r.err.contains("no password given for 'root'"), r.err.constData());
        }
        const Run r = cli({QStringLiteral("user"), QStringLiteral("list"), QStringLiteral("--db"), m_db,
                           QStringLiteral("--user"), QStringLiteral("root")},
                          {}, QStringLiteral("root-password"));
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }

    void auditVerifyPassesThenDetectsAnEditedRow()
    {
        Run r = cli(withDb({QStringLiteral("audit"), QStringLiteral("verify")}));
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("ok")).toBool(), true);
        QCOMPARE(o.value(QStringLiteral("records")).toInt(), 2); // root and op added

        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("tamper"));
            db.setDatabaseName(m_db);
            QVERIFY(db.open());
            QSqlQuery q(db);
            QVERIFY(q.exec(QStringLiteral("DROP TRIGGER audit_log_no_update")));
            QVERIFY(
                q.exec(QStringLiteral("UPDATE audit_log SET after_summary = 'level admin' WHERE id = 2")));
            db.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("tamper"));

        r = cli(withDb({QStringLiteral("audit"), QStringLiteral("verify")}));
        QCOMPARE(r.exitCode, 1);
        const QJsonObject bad = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(bad.value(QStringLiteral("ok")).toBool(), false);
        QCOMPARE(bad.value(QStringLiteral("first_bad_id")).toInt(), 2);
        QVERIFY(r.err.contains("row 2"));
    }

    void auditListShowsWhoDidWhat()
    {
        const Run r = cli(withDb({QStringLiteral("audit"), QStringLiteral("list"), QStringLiteral("--limit"),
                                  QStringLiteral("1")}));
        QCOMPARE(r.exitCode, 0);
        const auto records
            = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("records")).toArray();
        QCOMPARE(records.size(), 1);
        QCOMPARE(records.first().toObject().value(QStringLiteral("actor")).toString(),
                 QStringLiteral("root"));
        QCOMPARE(cli(withDb({QStringLiteral("audit"), QStringLiteral("list"), QStringLiteral("--limit"),
                             QStringLiteral("0")}))
                     .exitCode,
                 2);
    }
};

QTEST_GUILESS_MAIN(TestAccessCli)
#include "tst_accesscli.moc"
