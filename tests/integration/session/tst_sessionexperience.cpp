// The GUI's cell worker and the experience database (issue 5: it "loads on start and can be
// exported, imported and reset"): export, reset and import go through the worker, which holds the
// experience the learned strategy follows, so the next batch learns from what was imported; a
// change made by another connection (the CLI, another GUI) is picked up at the next batch; the
// commands are refused while a batch runs and below the engineer level. Real SQLite files.
#include "core/access/Session.h"
#include "core/learning/ExperienceBase.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"

#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <optional>

using namespace sc::core;

namespace {
constexpr int kTimeoutMs = 120000;
} // namespace

class TestSessionExperience : public QObject
{
    Q_OBJECT

    struct Observed
    {
        session::CellState state = session::CellState::Disconnected;
        std::optional<std::pair<bool, QString>> job;
        qint64 examples = -1;
        qint64 states = -1;
        QList<assembly::AssemblyResult> results;
        int batches = 0;
    };

    static void observe(session::CellSession &cell, Observed &o, QObject *context)
    {
        connect(&cell, &session::CellSession::stateChanged, context,
                [&o](session::CellState s, const QString &) { o.state = s; });
        connect(&cell, &session::CellSession::experienceJobFinished, context,
                [&o](bool ok, const QString &message) {
                    o.job = std::pair {ok, message};
                });
        connect(&cell, &session::CellSession::experienceChanged, context,
                [&o](qint64 examples, qint64 states) {
                    o.examples = examples;
                    o.states = states;
                });
        connect(&cell, &session::CellSession::assemblyFinished, context,
                [&o](const assembly::AssemblyResult &r) { o.results << r; });
        connect(&cell, &session::CellSession::batchFinished, context, [&o] { ++o.batches; });
    }

    /// A cell worker on a fresh SQLite file in a scratch folder, watched from the first signal.
    struct ObservedCell
    {
        explicit ObservedCell(QObject *context)
            : cell(optionsFor(path))
        {
            observe(cell, o, context);
        }
        static session::CellSession::Options optionsFor(const QString &database)
        {
            session::CellSession::Options options;
            options.databasePath = database;
            return options;
        }
        QTemporaryDir dir;
        QString path = dir.filePath(QStringLiteral("cell.db"));
        Observed o;
        session::CellSession cell;
    };

    /// Runs a learned batch of @p n on seed 1 and waits for its end.
    static void runBatch(session::CellSession &cell, Observed &o, int n)
    {
        o.results.clear();
        const int before = o.batches;
        session::BatchRequest request;
        request.assemblies = n;
        request.seed = 1;
        cell.startBatch(request, access::Session::accessControlDisabled());
        QTRY_VERIFY_WITH_TIMEOUT(o.batches > before, kTimeoutMs);
        QCOMPARE(o.results.size(), n);
    }

    static std::pair<bool, QString> waitForJob(Observed &o)
    {
        [&] { QTRY_VERIFY_WITH_TIMEOUT(o.job.has_value(), kTimeoutMs); }();
        const auto job = o.job.value_or(std::pair {false, QStringLiteral("no answer")});
        o.job.reset();
        return job;
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void exportResetImportThroughTheWorker()
    {
        ObservedCell c(this);
        session::CellSession &cell = c.cell;
        Observed &o = c.o;
        QTRY_COMPARE_WITH_TIMEOUT(o.state, session::CellState::Idle, kTimeoutMs);
        runBatch(cell, o, 20);
        QTRY_VERIFY_WITH_TIMEOUT(o.examples > 0, kTimeoutMs);
        const qint64 examples = o.examples;
        const qint64 states = o.states;
        QCOMPARE(states, o.results.last().experienceStates);

        const QString csv = c.dir.filePath(QStringLiteral("experience.csv"));
        cell.exportExperience(csv, access::Session::accessControlDisabled());
        auto job = waitForJob(o);
        QVERIFY2(job.first, qPrintable(job.second));
        QVERIFY(QFile::exists(csv));

        cell.resetExperience(access::Session::accessControlDisabled());
        job = waitForJob(o);
        QVERIFY2(job.first, qPrintable(job.second));
        QTRY_COMPARE_WITH_TIMEOUT(o.examples, qint64 {0}, kTimeoutMs);
        QCOMPARE(o.states, qint64 {0});

        cell.importExperience(csv, false, access::Session::accessControlDisabled());
        job = waitForJob(o);
        QVERIFY2(job.first, qPrintable(job.second));
        QTRY_COMPARE_WITH_TIMEOUT(o.examples, examples, kTimeoutMs);
        QCOMPARE(o.states, states);

        // The next batch learns from the imported examples: it starts from their states.
        runBatch(cell, o, 1);
        QVERIFY(o.results.first().experienceStates >= states);

        // Appending the same file doubles the examples, not the states they cover.
        cell.importExperience(csv, true, access::Session::accessControlDisabled());
        job = waitForJob(o);
        QVERIFY2(job.first, qPrintable(job.second));
        QTRY_VERIFY_WITH_TIMEOUT(o.examples > 2 * examples, kTimeoutMs);

        // A bad file changes nothing, and says which line.
        const QString bad = c.dir.filePath(QStringLiteral("bad.csv"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "# splinecell-experience 1\nsequence,assembly,step,phase,Fx,Fy,Fz,Mx,My,Mz,move,e\n1,0,0,x\n");
        f.close();
        const qint64 kept = o.examples;
        cell.importExperience(bad, false, access::Session::accessControlDisabled());
        job = waitForJob(o);
        QVERIFY(!job.first);
        QVERIFY2(job.second.contains(bad + QStringLiteral(":3")), qPrintable(job.second));
        cell.reportExperience();
        QTRY_COMPARE_WITH_TIMEOUT(o.examples, kept, kTimeoutMs);
    }

    void refusedWhileABatchRunsAndBelowEngineer()
    {
        ObservedCell c(this);
        session::CellSession &cell = c.cell;
        Observed &o = c.o;
        QTRY_COMPARE_WITH_TIMEOUT(o.state, session::CellState::Idle, kTimeoutMs);
        runBatch(cell, o, 3);
        QTRY_VERIFY_WITH_TIMEOUT(o.examples > 0, kTimeoutMs);
        const qint64 examples = o.examples;

        // Queued behind the start: the worker sees the reset while the batch runs.
        session::BatchRequest request;
        request.assemblies = 200;
        request.seed = 1;
        cell.startBatch(request, access::Session::accessControlDisabled());
        cell.resetExperience(access::Session::accessControlDisabled());
        auto job = waitForJob(o);
        QVERIFY(!job.first);
        QVERIFY2(job.second.contains(QStringLiteral("a batch is running")), qPrintable(job.second));
        cell.stop();
        QTRY_COMPARE_WITH_TIMEOUT(o.state, session::CellState::Idle, kTimeoutMs);
        QVERIFY(o.examples >= examples);

        const QString csv = c.dir.filePath(QStringLiteral("operator.csv"));
        cell.exportExperience(csv, access::Session::anonymousOperator());
        job = waitForJob(o);
        QVERIFY(!job.first);
        QVERIFY2(job.second.contains(QStringLiteral("engineer")), qPrintable(job.second));
        QVERIFY(!QFile::exists(csv));
        cell.resetExperience(access::Session::anonymousOperator());
        job = waitForJob(o);
        QVERIFY(!job.first);
        cell.reportExperience();
        QTRY_VERIFY_WITH_TIMEOUT(o.examples >= examples, kTimeoutMs);
    }

    void aChangeByAnotherConnectionIsPickedUpAtTheNextBatch()
    {
        ObservedCell c(this);
        session::CellSession &cell = c.cell;
        Observed &o = c.o;
        QTRY_COMPARE_WITH_TIMEOUT(o.state, session::CellState::Idle, kTimeoutMs);
        runBatch(cell, o, 20);
        const qint64 learned = o.results.last().experienceStates;
        QVERIFY(learned > 0);

        // Another connection (as `splinecell-cli experience reset` does) forgets the experience.
        {
            auto db = storage::Database::open(c.path);
            QVERIFY2(static_cast<bool>(db), db ? "" : qPrintable(db.error().toString()));
            storage::ExperienceStore store(**db);
            QVERIFY(store.reset(access::Session::accessControlDisabled(), nullptr));
        }
        // The next assembly starts from an empty experience: all it holds afterwards is its own.
        runBatch(cell, o, 1);
        const assembly::AssemblyResult &r = o.results.first();
        QVERIFY2(
            r.experienceStates < learned,
            qPrintable(
                QStringLiteral("%1 states after the reset, %2 before").arg(r.experienceStates).arg(learned)));
        QVERIFY(r.experienceStates <= r.moves + 1);
        QCOMPARE(o.examples, qint64 {r.success ? 1 : 0});
    }
};

QTEST_GUILESS_MAIN(TestSessionExperience)
#include "tst_sessionexperience.moc"
