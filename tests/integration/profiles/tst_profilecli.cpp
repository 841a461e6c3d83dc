#include "core/access/AccountStore.h"
#include "core/learning/AssemblyRecord.h"
#include "core/learning/Discretiser.h"
#include "core/learning/TuningProfile.h"
#include "core/learning/TuningProfileJson.h"
#include "core/profiles/BatchLock.h"
#include "core/profiles/NoiseFloor.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"

#include "tests/support/ProgramRun.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace sc::core;
using sc::core::learning::TuningProfile;

namespace {

struct Run : sc::tests::ProgramRun
{
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

Run cli(const QStringList &args, const QString &password = {})
{
    sc::tests::ProgramOptions o;
    o.password = password;
    return {sc::tests::runCli(args, o)};
}

/// @p count assemblies of 8 moves each with known wrenches: 3 moves with Fz beyond −30 N in all.
std::vector<learning::AssemblyRecord> recording(int count)
{
    using namespace sc::core::learning;
    const Discretiser d {TuningProfile {}};
    std::vector<AssemblyRecord> out;
    for (int n = 0; n < count; ++n) {
        AssemblyRecord a;
        a.ordinal = n;
        a.profileName = QStringLiteral("recorded");
        a.success = true;
        for (int i = 0; i < 8; ++i) {
            MoveRecord m;
            m.index = i;
            m.phase = i < 4 ? TaskPhase::FineMotion : TaskPhase::Insertion;
            m.move = Move(i < 4 ? MoveKind::PlusX : MoveKind::InsertZ);
            const double s = std::sin(0.7 * (n * 8 + i));
            m.wrench.v = {6.0 * s, -4.0 * s, -2.0 - 3.0 * (i + n % 3), 0.2 * s, -0.15 * s, 0.05 * s};
            if (n == 0 && i >= 5)
                m.wrench[2] = -35.0;
            m.stateBefore.phase = m.phase;
            m.state = d.discretise(m.wrench, m.phase);
            m.outcome = MoveOutcome::Progressed;
            a.moves.push_back(m);
        }
        out.push_back(a);
    }
    return out;
}

} // namespace

/// @brief `splinecell-cli profile …` and `replay` end to end, with --json.
class TestProfileCli : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;
    QString m_candidate;
    QString m_other;

    QStringList withDb(QStringList args) const
    {
        return args << QStringLiteral("--db") << m_db << QStringLiteral("--json");
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_db = m_dir.filePath(QStringLiteral("cli.db"));
        auto db = storage::Database::open(m_db);
        QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
        storage::ExperienceStore store(**db);
        for (auto a : recording(5))
            QVERIFY(store.persistAssembly(a, nullptr));
        TuningProfile candidate;
        candidate.name = QStringLiteral("cand");
        candidate.edges[2].negative = {4.0, 8.0, 12.0, 16.0, 20.0};
        m_candidate = m_dir.filePath(QStringLiteral("cand.json"));
        QVERIFY(learning::TuningProfileJson::write(m_candidate, candidate));
        candidate.increments.z = 0.0005;
        m_other = m_dir.filePath(QStringLiteral("other.json"));
        QVERIFY(learning::TuningProfileJson::write(m_other, candidate));
    }

    void validateGoodAndBad()
    {
        Run r = cli(
            {QStringLiteral("profile"), QStringLiteral("validate"), m_candidate, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json().value(QStringLiteral("valid")).toBool(), true);
        const QString bad
            = QStringLiteral(SPLINECELL_SOURCE_DIR "/tests/data/bad/profile/weights-rising.json");
        r = cli({QStringLiteral("profile"), QStringLiteral("validate"), bad, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);
        const QJsonObject e = r.json().value(QStringLiteral("error")).toObject();
        QCOMPARE(e.value(QStringLiteral("field")).toString(), QStringLiteral("weights[3]"));
        QVERIFY(r.err.contains("weights-rising.json"));
        QVERIFY(r.err.contains("field 'weights[3]'"));
        QCOMPARE(cli({QStringLiteral("profile"), QStringLiteral("validate")}).exitCode, 2);
    }

    void theBuiltInDefaultCanBeShownAndDiffed()
    {
        // A fresh database: nothing stored, the thesis' settings run. An engineer starts a
        // candidate from them, so they can be shown and diffed by name like a stored profile.
        const QString db = m_dir.filePath(QStringLiteral("builtin.db"));
        QVERIFY(cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), db}).exitCode
                == 0); // a fresh file: the reading commands below do not create one
        const auto on = [&](QStringList args) {
            args << QStringLiteral("--db") << db << QStringLiteral("--json");
            return cli(args);
        };
        Run r = on({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("thesis-default")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject info = r.json().value(QStringLiteral("info")).toObject();
        QCOMPARE(info.value(QStringLiteral("built_in")).toBool(), true);
        QCOMPARE(info.value(QStringLiteral("active")).toBool(), true);
        QCOMPARE(r.json().value(QStringLiteral("profile")).toObject(),
                 learning::TuningProfileJson::toJson(learning::TuningProfile {}));
        r = cli({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("thesis-default"),
                 QStringLiteral("--db"), db});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("built in"));
        // Only its own version exists.
        r = on({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("thesis-default@2")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("no profile 'thesis-default' version 2"));
        // The candidate differs from it in one edge and its name.
        r = on({QStringLiteral("profile"), QStringLiteral("diff"), QStringLiteral("thesis-default"),
                m_candidate});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QStringList fields;
        for (const auto &c : r.json().value(QStringLiteral("changes")).toArray())
            fields << c.toObject().value(QStringLiteral("field")).toString();
        QVERIFY2(fields.contains(QStringLiteral("name")), qPrintable(fields.join(u',')));
        QVERIFY2(fields.contains(QStringLiteral("edges.Fz.negative[0]")), qPrintable(fields.join(u',')));
    }

    void saveListShowDiffActivate()
    {
        Run r = cli(withDb({QStringLiteral("profile"), QStringLiteral("list")}));
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.json().value(QStringLiteral("profiles")).toArray().isEmpty());
        QCOMPARE(
            r.json().value(QStringLiteral("active")).toObject().value(QStringLiteral("built_in")).toBool(),
            true);

        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("save"), m_candidate}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(r.json().value(QStringLiteral("version")).toInt(), 1);
        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("save"), m_other}));
        QCOMPARE(r.json().value(QStringLiteral("version")).toInt(), 2);

        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("cand")}));
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json().value(QStringLiteral("info")).toObject().value(QStringLiteral("version")).toInt(),
                 2);
        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("cand"),
                        QStringLiteral("--version"), QStringLiteral("1")}));
        QCOMPARE(r.json()
                     .value(QStringLiteral("profile"))
                     .toObject()
                     .value(QStringLiteral("increments"))
                     .toObject()
                     .value(QStringLiteral("z_mm"))
                     .toDouble(),
                 0.4);
        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("nope")}));
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("no profile 'nope'"));

        // Stored against stored, and a stored one against a file.
        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("diff"), QStringLiteral("cand@1"),
                        QStringLiteral("cand@2")}));
        QCOMPARE(r.exitCode, 0);
        QStringList fields;
        for (const auto &c : r.json().value(QStringLiteral("changes")).toArray())
            fields << c.toObject().value(QStringLiteral("field")).toString();
        QCOMPARE(fields, (QStringList {QStringLiteral("increments.z_mm"), QStringLiteral("version")}));
        r = cli(withDb(
            {QStringLiteral("profile"), QStringLiteral("diff"), QStringLiteral("cand@1"), m_candidate}));
        QCOMPARE(r.json().value(QStringLiteral("identical")).toBool(), true);
        // Two files need no database.
        r = cli({QStringLiteral("profile"), QStringLiteral("diff"), m_candidate, m_other,
                 QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json().value(QStringLiteral("changes")).toArray().size(), 1);

        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("activate"), QStringLiteral("cand"),
                        QStringLiteral("--version"), QStringLiteral("1")}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(r.json().value(QStringLiteral("active")).toBool(), true);
        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("list")}));
        QCOMPARE(r.json().value(QStringLiteral("active")).toObject().value(QStringLiteral("version")).toInt(),
                 1);
        QCOMPARE(r.json().value(QStringLiteral("profiles")).toArray().size(), 2);
    }

    void activationRefusedWhileABatchRuns()
    {
        auto db = storage::Database::open(m_db);
        QVERIFY(db);
        auto lock = profiles::BatchLock::acquire(**db, QStringLiteral("test batch"));
        QVERIFY2(lock, qPrintable(lock ? QString() : lock.error().toString()));
        Run r
            = cli(withDb({QStringLiteral("profile"), QStringLiteral("activate"), QStringLiteral("cand@2")}));
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("while a batch runs"), r.err.constData());
        QVERIFY(r.err.contains("test batch"));
        QVERIFY(lock->release());
        r = cli(withDb({QStringLiteral("profile"), QStringLiteral("activate"), QStringLiteral("cand@2")}));
        QCOMPARE(r.exitCode, 0);
    }

    void replayCountsTheRecording()
    {
        Run r = cli(withDb({QStringLiteral("replay"), QStringLiteral("--profile"), m_candidate}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject c = r.json().value(QStringLiteral("candidate")).toObject();
        QCOMPARE(c.value(QStringLiteral("assemblies")).toInt(), 5);
        QCOMPARE(c.value(QStringLiteral("moves")).toInt(), 40);
        // Assembly 0's moves 5, 6, 7 press with 35 N, beyond −30 N; nothing else comes near.
        QCOMPARE(c.value(QStringLiteral("threshold_crossings_per_axis"))
                     .toObject()
                     .value(QStringLiteral("Fz"))
                     .toInt(),
                 3);
        QVERIFY(r.json().contains(QStringLiteral("active")));
        r = cli(withDb({QStringLiteral("replay"), QStringLiteral("--profile"), m_candidate,
                        QStringLiteral("--assemblies"), QStringLiteral("2,3")}));
        QCOMPARE(
            r.json().value(QStringLiteral("candidate")).toObject().value(QStringLiteral("moves")).toInt(),
            16);
        QCOMPARE(cli(withDb({QStringLiteral("replay")})).exitCode, 2);
        r = cli(
            withDb({QStringLiteral("replay"), QStringLiteral("--profile"), QStringLiteral("missing.json")}));
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("missing.json"));
    }

    void proposeRespectsTheNoiseFloor()
    {
        const QString out = m_dir.filePath(QStringLiteral("proposed.json"));
        Run r = cli(
            withDb({QStringLiteral("profile"), QStringLiteral("propose"), QStringLiteral("--out"), out}));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        auto written = learning::TuningProfileJson::read(out);
        QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
        QCOMPARE(written->name, QStringLiteral("cand-proposed")); // base: the active profile, cand@2
        const QJsonObject axes = r.json().value(QStringLiteral("axes")).toObject();
        auto sigma = profiles::NoiseFloor::thesisSensor();
        QVERIFY(sigma);
        const QStringList names {QStringLiteral("Fx"), QStringLiteral("Fy"), QStringLiteral("Fz"),
                                 QStringLiteral("Mx"), QStringLiteral("My"), QStringLiteral("Mz")};
        for (int a = 0; a < 6; ++a) {
            const QJsonObject axis = axes.value(names[a]).toObject();
            QVERIFY(!axis.value(QStringLiteral("reasoning")).toArray().isEmpty());
            for (const QString &side : {QStringLiteral("negative"), QStringLiteral("positive")}) {
                const QJsonArray e = axis.value(side).toArray();
                double previous = 0.0;
                for (const auto &v : e) {
                    QVERIFY(v.toDouble() - previous >= 3.0 * (*sigma)[std::size_t(a)] * (1.0 - 1e-9));
                    previous = v.toDouble();
                }
            }
        }
    }

    void whatIfComparesOnTheSameParts()
    {
        // A fresh database: the active profile is the built-in thesis default.
        const QString db = m_dir.filePath(QStringLiteral("whatif.db"));
        const QString thesis = m_dir.filePath(QStringLiteral("thesis.json"));
        QVERIFY(learning::TuningProfileJson::write(thesis, TuningProfile {}));
        const QStringList args {QStringLiteral("profile"),
                                QStringLiteral("whatif"),
                                thesis,
                                QStringLiteral("--assemblies"),
                                QStringLiteral("3"),
                                QStringLiteral("--seed"),
                                QStringLiteral("4"),
                                QStringLiteral("--db"),
                                db,
                                QStringLiteral("--json")};
        QVERIFY(cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), db}).exitCode
                == 0); // a fresh file: the reading commands below do not create one
        Run r = cli(args);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray candidate
            = r.json().value(QStringLiteral("candidate")).toObject().value(QStringLiteral("moves")).toArray();
        const QJsonArray active
            = r.json().value(QStringLiteral("active")).toObject().value(QStringLiteral("moves")).toArray();
        QCOMPARE(candidate.size(), 3);
        // The same profile on the same seeded parts learns the same way.
        QCOMPARE(candidate, active);
        QCOMPARE(cli(args)
                     .json()
                     .value(QStringLiteral("candidate"))
                     .toObject()
                     .value(QStringLiteral("moves"))
                     .toArray(),
                 candidate);
        // Human text into a log (stderr is no terminal here): the table, and no progress lines.
        QStringList human = args;
        human.removeAll(QStringLiteral("--json"));
        const Run text = cli(human);
        QVERIFY2(text.exitCode == 0, text.err.constData());
        QVERIFY(!text.out.isEmpty());
        QVERIFY2(!text.err.contains("simulated"), text.err.constData());
        QCOMPARE(cli({QStringLiteral("profile"), QStringLiteral("whatif"), thesis,
                      QStringLiteral("--assemblies"), QStringLiteral("0")})
                     .exitCode,
                 2);
    }

    void levelsAreEnforcedForSaveAndActivate()
    {
        const QString db = m_dir.filePath(QStringLiteral("accounts.db"));
        {
            auto d = storage::Database::open(db);
            QVERIFY(d);
            access::AccountStore accounts(**d);
            QVERIFY(accounts.add(access::Session::accessControlDisabled(), QStringLiteral("root"),
                                 access::AccessLevel::Admin, QStringLiteral("root-password")));
            const auto root = access::Session::loggedIn(QStringLiteral("root"), access::AccessLevel::Admin,
                                                        QDateTime::currentDateTimeUtc());
            QVERIFY(accounts.add(root, QStringLiteral("otto"), access::AccessLevel::Operator,
                                 QStringLiteral("otto-password")));
            QVERIFY(accounts.add(root, QStringLiteral("erin"), access::AccessLevel::Engineer,
                                 QStringLiteral("erin-password")));
        }
        const QStringList save {
            QStringLiteral("profile"), QStringLiteral("save"), m_candidate, QStringLiteral("--db"), db,
            QStringLiteral("--json")};
        Run r = cli(save);
        QCOMPARE(r.exitCode, 1); // nobody logged in: operator
        r = cli(QStringList(save) << QStringLiteral("--user") << QStringLiteral("otto"),
                QStringLiteral("otto-password"));
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("engineer"), r.err.constData());
        r = cli(QStringList(save) << QStringLiteral("--user") << QStringLiteral("erin"),
                QStringLiteral("erin-password"));
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(r.json().value(QStringLiteral("created_by")).toString(), QStringLiteral("erin"));
        const QStringList activate {QStringLiteral("profile"),
                                    QStringLiteral("activate"),
                                    QStringLiteral("cand"),
                                    QStringLiteral("--db"),
                                    db,
                                    QStringLiteral("--user")};
        r = cli(QStringList(activate) << QStringLiteral("otto"), QStringLiteral("otto-password"));
        QCOMPARE(r.exitCode, 1);
        r = cli(QStringList(activate) << QStringLiteral("erin"), QStringLiteral("erin-password"));
        QCOMPARE(r.exitCode, 0);
        r = cli({QStringLiteral("audit"), QStringLiteral("list"), QStringLiteral("--db"), db,
                 QStringLiteral("--json")});
        QVERIFY(r.out.contains("profile.save"));
        QVERIFY(r.out.contains("profile.activate"));
    }
};

QTEST_GUILESS_MAIN(TestProfileCli)
#include "tst_profilecli.moc"
