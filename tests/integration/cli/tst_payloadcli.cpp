// `splinecell-cli payload show|set` on a real SQLite file: nothing saved, set in mm → stored in
// m and shown back in mm, audited; bad values refused naming the field with the usage exit
// code and nothing written; an operator refused once accounts exist.
#include "core/live/TareStore.h"
#include "core/storage/Database.h"

#include "tests/support/ProgramRun.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

using Run = sc::tests::ProgramRun;

Run cli(const QStringList &args, const QByteArray &stdinText = {}, const QString &password = {})
{
    return sc::tests::runCliTyping(args, stdinText, password);
}

} // namespace

class TstPayloadCli : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;

    QStringList withDb(QStringList args) const { return args << QStringLiteral("--db") << m_db; }
    QStringList set(const QString &mass, const QString &com) const
    {
        return withDb({QStringLiteral("payload"), QStringLiteral("set"), QStringLiteral("--mass"), mass,
                       QStringLiteral("--com"), com, QStringLiteral("--json")});
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_db = m_dir.filePath(QStringLiteral("payload.db"));
        QVERIFY(cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), m_db}).exitCode
                == 0); // a fresh file: the reading commands below do not create one
    }

    void showsNoneOnAFreshDatabase()
    {
        Run r = cli(withDb({QStringLiteral("payload"), QStringLiteral("show"), QStringLiteral("--json")}));
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QVERIFY2(o.contains(QStringLiteral("payload")), r.out.constData());
        QVERIFY(o.value(QStringLiteral("payload")).isNull());
        r = cli(withDb({QStringLiteral("payload"), QStringLiteral("show")}));
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("no payload saved"), r.out.constData());
    }

    void setStoresMetresAndShowsMillimetres()
    {
        Run r = cli(set(QStringLiteral("1.2"), QStringLiteral("15,-10,-80")));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QJsonObject p = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("payload")).toObject();
        QCOMPARE(p.value(QStringLiteral("mass_kg")).toDouble(), 1.2);

        r = cli(withDb({QStringLiteral("payload"), QStringLiteral("show"), QStringLiteral("--json")}));
        QCOMPARE(r.exitCode, 0);
        p = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("payload")).toObject();
        const QJsonArray com = p.value(QStringLiteral("com_mm")).toArray();
        QCOMPARE(com.size(), 3);
        QVERIFY(std::abs(com[0].toDouble() - 15.0) < 1e-9);
        QVERIFY(std::abs(com[1].toDouble() + 10.0) < 1e-9);
        QVERIFY(std::abs(com[2].toDouble() + 80.0) < 1e-9);
        QCOMPARE(p.value(QStringLiteral("saved_by")).toString(), QStringLiteral("(access control off)"));

        r = cli(withDb({QStringLiteral("payload"), QStringLiteral("show")}));
        QVERIFY2(r.out.contains("1.200 kg at (15.0, -10.0, -80.0) mm"), r.out.constData());

        // Stored in SI, and audited.
        auto db = sc::core::storage::Database::open(m_db);
        QVERIFY(db.hasValue());
        auto latest = sc::core::live::TareStore(**db).latestPayload();
        QVERIFY(latest.hasValue() && latest->has_value());
        QVERIFY(std::abs((*latest)->payload.comZ + 0.080) < 1e-12);
        r = cli(withDb({QStringLiteral("audit"), QStringLiteral("list"), QStringLiteral("--json")}));
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("payload.save"), r.out.constData());
    }

    void badValuesNameTheField_data()
    {
        QTest::addColumn<QString>("mass");
        QTest::addColumn<QString>("com");
        QTest::addColumn<QString>("field");
        QTest::newRow("mass not a number")
            << QStringLiteral("heavy") << QStringLiteral("0,0,-80") << QStringLiteral("mass");
        QTest::newRow("mass NaN") << QStringLiteral("nan") << QStringLiteral("0,0,-80")
                                  << QStringLiteral("mass");
        QTest::newRow("mass infinite")
            << QStringLiteral("inf") << QStringLiteral("0,0,-80") << QStringLiteral("mass");
        QTest::newRow("mass negative")
            << QStringLiteral("-0.5") << QStringLiteral("0,0,-80") << QStringLiteral("mass");
        QTest::newRow("mass too large")
            << QStringLiteral("25") << QStringLiteral("0,0,-80") << QStringLiteral("mass");
        QTest::newRow("com two numbers")
            << QStringLiteral("1") << QStringLiteral("0,-80") << QStringLiteral("com");
        QTest::newRow("com x not a number")
            << QStringLiteral("1") << QStringLiteral("a,0,-80") << QStringLiteral("com x");
        QTest::newRow("com y NaN") << QStringLiteral("1") << QStringLiteral("0,nan,-80")
                                   << QStringLiteral("com y");
        QTest::newRow("com z out of range")
            << QStringLiteral("1") << QStringLiteral("0,0,-1500") << QStringLiteral("com z");
    }

    void badValuesNameTheField()
    {
        QFETCH(QString, mass);
        QFETCH(QString, com);
        QFETCH(QString, field);
        const QByteArray before
            = cli(withDb({QStringLiteral("payload"), QStringLiteral("show"), QStringLiteral("--json")})).out;
        const Run r = cli(set(mass, com));
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(QStringLiteral("field '%1'").arg(field).toUtf8()), r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object(); // --json: the error's document
        const QJsonObject error = o.value(QStringLiteral("error")).toObject();
        QVERIFY2(error.value(QStringLiteral("field")).toString() == field
                     || error.value(QStringLiteral("message"))
                            .toString()
                            .contains(QStringLiteral("'%1'").arg(field)),
                 r.out.constData());
        QCOMPARE(o.value(QStringLiteral("exit_code")).toInt(), 2);
        const QByteArray after
            = cli(withDb({QStringLiteral("payload"), QStringLiteral("show"), QStringLiteral("--json")})).out;
        QCOMPARE(after, before); // nothing written
    }

    void missingOptionIsAUsageError()
    {
        const Run r = cli(withDb({QStringLiteral("payload"), QStringLiteral("set"), QStringLiteral("--mass"),
                                  QStringLiteral("1")}));
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--com is required"), r.err.constData());
    }

    void operatorIsRefusedEngineerIsNot()
    {
        QCOMPARE(cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("root"),
                             QStringLiteral("admin")}),
                     "root-password\n")
                     .exitCode,
                 0);
        QCOMPARE(cli(withDb({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("eve"),
                             QStringLiteral("engineer"), QStringLiteral("--user"), QStringLiteral("root")}),
                     "eve-password\n", QStringLiteral("root-password"))
                     .exitCode,
                 0);
        Run r = cli(set(QStringLiteral("0.9"), QStringLiteral("0,0,-60")));
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("permission denied") && r.err.contains("engineer"), r.err.constData());

        r = cli(set(QStringLiteral("0.9"), QStringLiteral("0,0,-60"))
                    << QStringLiteral("--user") << QStringLiteral("eve"),
                {}, QStringLiteral("eve-password"));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject p
            = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("payload")).toObject();
        QCOMPARE(p.value(QStringLiteral("saved_by")).toString(), QStringLiteral("eve"));
    }
};

QTEST_GUILESS_MAIN(TstPayloadCli)
#include "tst_payloadcli.moc"
