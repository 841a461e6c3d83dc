#include "core/learning/AssemblyRecord.h"
#include "core/learning/TuningProfile.h"
#include "core/profiles/Replay.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core::learning;
using namespace sc::core::profiles;

namespace {

/// A move with the given wrench (Fx…Mz), a quiet recorded state (as a coarse profile would
/// have recorded it) in @p after, and @p before as the recorded phase before it.
MoveRecord move(int index, TaskPhase before, TaskPhase after, std::array<double, 6> wrench)
{
    MoveRecord m;
    m.index = index;
    m.phase = after;
    m.move = Move(MoveKind::PlusX);
    m.wrench.v = wrench;
    m.stateBefore.phase = before;
    m.state.phase = after;
    m.outcome = MoveOutcome::Progressed;
    return m;
}

/// The fixture, with the states each move takes under the thesis edges worked out by hand:
/// Fx/Fy edges 2,4,6,8,10 N; Fz compression 5,10,15,20,25 N; Mz 0.035…0.175 N·m; thresholds
/// Fx/Fy ±10 N, Fz −30/+10 N (TuningProfile defaults).
std::vector<AssemblyRecord> fixture()
{
    using P = TaskPhase;
    AssemblyRecord a; // S0 (approach, quiet) → S1 → S3 → S4 → S5
    a.ordinal = 0;
    a.profileName = QStringLiteral("recorded");
    a.success = true;
    a.moves = {
        move(0, P::Approach, P::Approach, {0, 0, -12, 0, 0, 0}), // S1: Fz −2
        move(1, P::FineMotion, P::FineMotion, {3, 0, -12, 0, 0, 0}), // S3: Fx +1, Fz −2
        move(2, P::FineMotion, P::FineMotion, {11, 0, -31, 0, 0, 0}), // S4: Fx +5, Fz −5; crosses Fx and Fz
        move(3, P::FineMotion, P::Insertion, {0, 0, 0, 0, 0, 0}), // S5: insertion, quiet
    };
    AssemblyRecord b; // S0 → S1 → S6 → S7
    b.ordinal = 1;
    b.profileName = QStringLiteral("recorded");
    b.success = true;
    b.moves = {
        move(0, P::Approach, P::Approach, {0, 0, -12, 0, 0, 0}), // S1 again
        move(1, P::FineMotion, P::FineMotion, {0, 0, -6, 0, 0, -0.15}), // S6: Fz −1, Mz −4
        move(2, P::FineMotion, P::FineMotion, {0, 10.0, 0, 0, 0, 0}), // S7: Fy +5; 10 N is not beyond +10 N
    };
    return {a, b};
}

int bin(int level)
{
    return level + kMaxLevel;
}

} // namespace

/// @brief Replay counts on a recorded fixture, every expected number worked out by hand.
class TestReplay : public QObject
{
    Q_OBJECT

private:
    static void checkFixtureCounts(const ReplayResult &r)
    {
        QCOMPARE(r.assemblies, 2);
        QCOMPARE(r.moves, 7);
        // S0, S1, S3, S4, S5 (A) and S6, S7 (B).
        QCOMPARE(r.distinctStates, 7);
        // A: 5 visited, 5 new; B: S0, S1, S6, S7 visited, S6 and S7 new: (5 + 2) / (5 + 4).
        QVERIFY(r.giL.has_value());
        QCOMPARE(*r.giL, 7.0 / 9.0);
        // Recorded states are quiet: {approach, fine motion, insertion}; A 3 of 3 new, B 0 of 2.
        QCOMPARE(r.recordedDistinctStates, 3);
        QCOMPARE(*r.recordedGiL, 3.0 / 5.0);
        // Every move but A's last (quiet insertion) reads differently from the record.
        QCOMPARE(r.statesChanged, 6);
        QCOMPARE(r.thresholdCrossings, 1);
        QCOMPARE(r.thresholdCrossingsPerAxis[0], 1);
        QCOMPARE(r.thresholdCrossingsPerAxis[1], 0);
        QCOMPARE(r.thresholdCrossingsPerAxis[2], 1);
        // Fz levels after each move: A −2, −2, −5, 0; B −2, −1, 0.
        const auto &fz = r.levelHistogram[2];
        QCOMPARE(fz[bin(-5)], 1);
        QCOMPARE(fz[bin(-2)], 3);
        QCOMPARE(fz[bin(-1)], 1);
        QCOMPARE(fz[bin(0)], 2);
        const auto &fx = r.levelHistogram[0];
        QCOMPARE(fx[bin(0)], 5);
        QCOMPARE(fx[bin(1)], 1);
        QCOMPARE(fx[bin(5)], 1);
        QCOMPARE(r.levelHistogram[1][bin(5)], 1);
        QCOMPARE(r.levelHistogram[5][bin(-4)], 1);
        QCOMPARE(r.levelHistogram[5][bin(0)], 6);
        QCOMPARE(r.readings[2].size(), std::size_t(7));
        QCOMPARE(r.readings[5][5], -0.15);
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void countsOnTheFixture() { checkFixtureCounts(Replay::run(fixture(), TuningProfile {})); }

    void tighterFzThresholdCrossesMore()
    {
        TuningProfile p;
        p.fz.lower = -11.0;
        const ReplayResult r = Replay::run(fixture(), p);
        // Fz below −11 N: A's moves 0, 1, 2 and B's move 0.
        QCOMPARE(r.thresholdCrossingsPerAxis[2], 4);
        QCOMPARE(r.thresholdCrossings, 4);
        QCOMPARE(r.distinctStates, 7); // edges unchanged
    }

    void coarserEdgesMergeStates()
    {
        TuningProfile p;
        // Fz compression regions of 20 N: −12 and −6 are level 0, −31 is level 1.
        p.edges[2].negative = {20.0, 40.0, 60.0, 80.0, 100.0};
        const ReplayResult r = Replay::run(fixture(), p);
        // A: S0, (approach quiet) again, Fx+1, Fx+5 Fz−1, insertion quiet → {A0, FMFx1, FMFx5Fz1, I0};
        // B: A0, (FM Mz−4), (FM Fy+5) → 6 distinct.
        QCOMPARE(r.distinctStates, 6);
        QCOMPARE(r.levelHistogram[2][bin(0)], 6);
        QCOMPARE(r.levelHistogram[2][bin(-1)], 1);
    }

    void replaysFromTheDatabaseAndSelects()
    {
        QTemporaryDir dir;
        auto db = sc::core::storage::Database::open(dir.filePath(QStringLiteral("replay.db")));
        QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
        qint64 secondId = 0;
        {
            sc::core::storage::ExperienceStore store(**db);
            for (AssemblyRecord a : fixture()) {
                auto ok = store.persistAssembly(a, nullptr);
                QVERIFY2(ok, qPrintable(ok ? QString() : ok.error().toString()));
                secondId = a.id;
            }
        }
        auto all = Replay::run(**db, TuningProfile {});
        QVERIFY2(all, qPrintable(all ? QString() : all.error().toString()));
        checkFixtureCounts(*all);

        auto one = Replay::run(**db, TuningProfile {}, {secondId});
        QVERIFY(one);
        QCOMPARE(one->assemblies, 1);
        QCOMPARE(one->moves, 3);
        QCOMPARE(one->distinctStates, 4); // S0, S1, S6, S7
        QCOMPARE(*one->giL, 1.0);

        auto missing = Replay::run(**db, TuningProfile {}, {secondId + 100});
        QVERIFY(!missing);
        QVERIFY(missing.error().message.contains(QStringLiteral("no assembly")));
    }

    void nothingRecordedGivesZeros()
    {
        const ReplayResult r = Replay::run({}, TuningProfile {});
        QCOMPARE(r.moves, 0);
        QCOMPARE(r.distinctStates, 0);
        QVERIFY(!r.giL.has_value());
    }
};

QTEST_GUILESS_MAIN(TestReplay)
#include "tst_replay.moc"
