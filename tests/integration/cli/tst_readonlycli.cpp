#include "core/access/AccessSchema.h"
#include "core/access/AuditLog.h"
#include "core/access/Session.h"
#include "core/live/TareStore.h"
#include "core/profiles/ProfileStore.h"
#include "core/storage/CalibrationStore.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"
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

using sc::core::storage::Database;
using sc::core::storage::Schema;

namespace {

using Run = sc::tests::ProgramRun;

Run cli(const QStringList &args)
{
    sc::tests::ProgramOptions o;
    o.dataHome = QDir::tempPath() + QStringLiteral("/splinecell-readonlycli-test-data");
    return sc::tests::runCli(args, o);
}

/// A command that only reads, and the oldest schema that has what it reads.
struct ReadingCommand
{
    const char *name;
    QStringList args;
    int requiredVersion;
    int exitOnCurrent; ///< what it answers on a current file (propose: nothing recorded to use)
};

std::vector<ReadingCommand> readingCommands()
{
    using namespace sc::core;
    const int audit = access::AccessSchema::migration().version;
    const int head = access::AccessSchema::headMigration().version;
    const int calibrations = storage::CalibrationStore::migration().version;
    const int profiles = profiles::ProfileStore::migration().version;
    const int payloads = live::TareStore::migration().version;
    const int experience = storage::ExperienceStore::migration().version;
    return {
        {"db check", {"db", "check"}, 0, 0},
        {"audit verify", {"audit", "verify"}, head, 0},
        {"audit list", {"audit", "list"}, audit, 0},
        {"calibrate list", {"calibrate", "list"}, calibrations, 0},
        {"payload show", {"payload", "show"}, payloads, 0},
        {"experience show", {"experience", "show"}, experience, 0},
        {"profile list", {"profile", "list"}, profiles, 0},
        {"profile show", {"profile", "show", "thesis-default"}, profiles, 0},
        {"profile diff", {"profile", "diff", "thesis-default", "thesis-default"}, profiles, 0},
        {"profile whatif", {"profile", "whatif", "thesis-default", "--assemblies", "1"}, profiles, 0},
        {"profile propose", {"profile", "propose"}, profiles, 1},
        {"replay", {"replay", "--profile", "thesis-default"}, profiles, 0},
    };
}

/// The kinds of file the commands meet; "missing" is no file at all.
enum class Kind { CurrentWal, CurrentRollback, Schema6, Schema3, Newer, Missing };

/// Makes @p path of @p kind; a current one holds audit records, so that verify has a chain.
bool makeFile(Kind kind, const QString &path)
{
    using namespace sc::core;
    switch (kind) {
    case Kind::CurrentWal:
    case Kind::CurrentRollback: {
        if (!sc::tests::makeSchemaFile(path, Schema::latestVersion()))
            return false;
        {
            auto db = Database::open(path);
            if (!db)
                return false;
            QSqlDatabase c = (*db)->connection();
            const auto s = access::Session::loggedIn(QStringLiteral("eng"), access::AccessLevel::Engineer,
                                                     QDateTime::currentDateTimeUtc());
            for (int i = 0; i < 3; ++i)
                if (!access::AuditLog::append(c, s, QStringLiteral("profile.activate"),
                                              QStringLiteral("profile p%1").arg(i), QStringLiteral("a"),
                                              QStringLiteral("b")))
                    return false;
            if (kind == Kind::CurrentRollback) {
                QSqlQuery q(c);
                if (!q.exec(QStringLiteral("PRAGMA journal_mode = DELETE")))
                    return false;
            }
        }
        return !QFileInfo::exists(path + QStringLiteral("-wal"));
    }
    case Kind::Schema6:
        return sc::tests::makeSchemaFile(path, 6);
    case Kind::Schema3:
        return sc::tests::makeSchemaFile(path, 3, false);
    case Kind::Newer:
        return sc::tests::makeFutureSchemaFile(path, Schema::latestVersion() + 1);
    case Kind::Missing:
        return true;
    }
    return false;
}

int schemaOf(Kind kind)
{
    switch (kind) {
    case Kind::Schema6:
        return 6;
    case Kind::Schema3:
        return 3;
    case Kind::Newer:
        return Schema::latestVersion() + 1;
    default:
        return Schema::latestVersion();
    }
}

} // namespace

Q_DECLARE_METATYPE(Kind)

/// @brief Every CLI command that only reads a database leaves the file byte for byte as it was,
/// creates nothing beside it, and refuses what it cannot read naming the file.
class TestReadOnlyCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void leavesTheFileAsItWas_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<Kind>("kind");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QStringList>("stderrContains"); ///< besides the file's path, on failure
        const std::pair<Kind, const char *> kinds[] = {
            {Kind::CurrentWal, "current schema, WAL"},
            {Kind::CurrentRollback, "current schema, rollback journal"},
            {Kind::Schema6, "schema 6"},
            {Kind::Schema3, "schema 3"},
            {Kind::Newer, "newer schema"},
            {Kind::Missing, "missing file"},
        };
        for (const ReadingCommand &c : readingCommands()) {
            for (const auto &[kind, kindName] : kinds) {
                // db check makes a missing file, a new current one: there is nothing to keep.
                if (kind == Kind::Missing && c.args.first() == QLatin1String("db"))
                    continue;
                int exitCode = c.exitOnCurrent;
                QStringList err;
                if (kind == Kind::Missing) {
                    exitCode = 1;
                    err = {QStringLiteral("no such database")};
                } else if (kind == Kind::Newer) {
                    exitCode = 1;
                    err = {QStringLiteral("newer SplineCell"),
                           QStringLiteral("schema version %1").arg(schemaOf(kind))};
                } else if (schemaOf(kind) < c.requiredVersion) {
                    exitCode = 1;
                    err = {QStringLiteral("schema version %1").arg(schemaOf(kind)),
                           QStringLiteral("added in schema version %1").arg(c.requiredVersion),
                           QStringLiteral("splinecell-cli db migrate")};
                }
                QTest::addRow("%s / %s", c.name, kindName) << c.args << kind << exitCode << err;
            }
        }
    }

    void leavesTheFileAsItWas()
    {
        QFETCH(QStringList, args);
        QFETCH(Kind, kind);
        QFETCH(int, exitCode);
        QFETCH(QStringList, stderrContains);
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("plant.db"))).absoluteFilePath();
        QVERIFY(makeFile(kind, path));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);

        const Run r = cli(args << QStringLiteral("--db") << path);
        QVERIFY2(r.exitCode == exitCode, r.err.constData());
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries); // no -wal, -shm or -journal appeared
        const QString err = QString::fromUtf8(r.err);
        if (exitCode != 0 && !stderrContains.isEmpty())
            QVERIFY2(err.contains(path), r.err.constData());
        for (const QString &part : stderrContains)
            QVERIFY2(err.contains(part), r.err.constData());
    }

    void dbCheckReportsAnOlderSchemaWithoutUpgradingIt()
    {
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("old.db"))).absoluteFilePath();
        QVERIFY(sc::tests::makeSchemaFile(path, 3));
        const QByteArray before = sc::tests::fileDigest(path);
        Run r = cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), path,
                     QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("schema_version")).toInt(), 3);
        QCOMPARE(o.value(QStringLiteral("latest_schema_version")).toInt(), Schema::latestVersion());
        QCOMPARE(o.value(QStringLiteral("migrations_applied")).toInt(), 0);
        QCOMPARE(o.value(QStringLiteral("read_only")).toBool(), true);
        QCOMPARE(o.value(QStringLiteral("journal_mode")).toString(), QStringLiteral("wal"));
        QVERIFY(!o.value(QStringLiteral("tables")).toObject().contains(QStringLiteral("users")));
        r = cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), path});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.out.contains("older, left as it is") && r.out.contains("db migrate"), r.out.constData());
        QCOMPARE(sc::tests::fileDigest(path), before);
    }

    void readingTheDefaultDatabaseDoesNotCreateIt()
    {
        QTemporaryDir dir;
        sc::tests::ProgramOptions o;
        o.dataHome = dir.path();
        const Run r = sc::tests::runCli({QStringLiteral("audit"), QStringLiteral("verify")}, o);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no database here yet"), r.err.constData());
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), QStringList {});
    }
};

QTEST_GUILESS_MAIN(TestReadOnlyCli)
#include "tst_readonlycli.moc"
