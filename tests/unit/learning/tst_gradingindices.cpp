#include "core/learning/GradingIndices.h"

#include <QTest>

#include <vector>

using namespace sc::core::learning;

namespace {

State st(int fx, TaskPhase phase = TaskPhase::FineMotion)
{
    State s;
    s.phase = phase;
    s.levels[0] = static_cast<std::int8_t>(fx);
    return s;
}

/// Moves whose states are Fx levels: start state, then the state after each move; outcomes as given.
std::vector<MoveRecord> moves(int start, const std::vector<std::pair<int, MoveOutcome>> &steps)
{
    std::vector<MoveRecord> out;
    State before = st(start);
    int i = 0;
    for (const auto &[after, outcome] : steps) {
        MoveRecord r;
        r.index = i++;
        r.stateBefore = before;
        r.state = st(after);
        r.outcome = outcome;
        out.push_back(r);
        before = r.state;
    }
    return out;
}

} // namespace

/// GI_S and GI_L as §7.3.2 defines them, on hand-counted assemblies.
class TestGradingIndices : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void tally()
    {
        std::unordered_set<StateKey> visited;
        using O = MoveOutcome;
        // States 3 → 2 → 3 → 1 → 0: distinct {3, 2, 1, 0} = 4, all new.
        const auto a = moves(3, {{2, O::Succeeded}, {3, O::Failed}, {1, O::Succeeded}, {0, O::Progressed}});
        const AssemblyTally t0 = GradingIndices::tally(0, a, visited);
        QCOMPARE(t0.moves, 4);
        QCOMPARE(t0.taskMoves, 3);
        QCOMPARE(t0.visitedStates, 4);
        QCOMPARE(t0.newStates, 4);
        // States 2 → 4 → 5 → 0 with a stall and a retract: distinct {2, 4, 5, 0}, new {4, 5}.
        const auto b = moves(2, {{4, O::Stalled}, {5, O::Failed}, {0, O::Retracted}});
        const AssemblyTally t1 = GradingIndices::tally(1, b, visited);
        QCOMPARE(t1.moves, 3);
        QCOMPARE(t1.taskMoves, 0);
        QCOMPARE(t1.visitedStates, 4);
        QCOMPARE(t1.newStates, 2);
        QCOMPARE(GradingIndices::giL(t1).value(), 0.5);
        QCOMPARE(GradingIndices::giS(t1, 0).value(), 0.0);
        // The same phase matters: Fx level 2 in insertion is another state.
        const auto c = std::vector<MoveRecord> {[] {
            MoveRecord r;
            r.stateBefore = st(2, TaskPhase::Insertion);
            r.state = st(2, TaskPhase::Insertion);
            r.outcome = MoveOutcome::Progressed;
            return r;
        }()};
        const AssemblyTally t2 = GradingIndices::tally(2, c, visited);
        QCOMPARE(t2.visitedStates, 1);
        QCOMPARE(t2.newStates, 1);
    }

    void perAssembly_data()
    {
        QTest::addColumn<int>("ordinal");
        QTest::addColumn<int>("moves");
        QTest::addColumn<int>("taskMoves");
        QTest::addColumn<int>("visited");
        QTest::addColumn<int>("fresh");
        QTest::addColumn<double>("giS"); // −1: excluded / undefined
        QTest::addColumn<double>("giL"); // −1: undefined
        QTest::newRow("first assembly is excluded from GI_S") << 0 << 10 << 5 << 8 << 8 << -1.0 << 1.0;
        QTest::newRow("15th (ordinal 14) still excluded") << 14 << 10 << 5 << 8 << 2 << -1.0 << 0.25;
        QTest::newRow("16th counts") << 15 << 10 << 5 << 8 << 2 << 0.5 << 0.25;
        QTest::newRow("perfect") << 40 << 7 << 7 << 7 << 0 << 1.0 << 0.0;
        QTest::newRow("no moves") << 40 << 0 << 0 << 0 << 0 << -1.0 << -1.0;
        QTest::newRow("thesis 7.3.4 row 18: 3 extra of 7")
            << 17 << 7 << 4 << 7 << 3 << 4.0 / 7.0 << 3.0 / 7.0;
    }
    void perAssembly()
    {
        QFETCH(int, ordinal);
        QFETCH(int, moves);
        QFETCH(int, taskMoves);
        QFETCH(int, visited);
        QFETCH(int, fresh);
        QFETCH(double, giS);
        QFETCH(double, giL);
        const AssemblyTally t {ordinal, moves, taskMoves, visited, fresh};
        const auto s = GradingIndices::giS(t, 15);
        const auto l = GradingIndices::giL(t);
        QCOMPARE(s.has_value(), giS >= 0);
        if (s)
            QVERIFY(qFuzzyCompare(1.0 + *s, 1.0 + giS));
        QCOMPARE(l.has_value(), giL >= 0);
        if (l)
            QVERIFY(qFuzzyCompare(1.0 + *l, 1.0 + giL));
    }

    void summaryIsRatioOfSums()
    {
        std::vector<AssemblyTally> t;
        // 15 excluded assemblies with poor GI_S, then three counted ones.
        for (int i = 0; i < 15; ++i)
            t.push_back({i, 100, 10, 50, 40});
        t.push_back({15, 10, 9, 10, 1});
        t.push_back({16, 20, 18, 10, 0});
        t.push_back({17, 10, 10, 5, 0});
        const auto s = GradingIndices::summarise(t, 15);
        QCOMPARE(s.gradedForGiS, 3);
        QVERIFY(qFuzzyCompare(*s.giS, 37.0 / 40.0));
        // GI_L over everything: (15·40 + 1) / (15·50 + 25)
        QVERIFY(qFuzzyCompare(*s.giL, 601.0 / 775.0));
        // A window (the last two) passed as a sub-span keeps its ordinals.
        const auto w = GradingIndices::summarise(std::span<const AssemblyTally>(t).last(2), 15);
        QVERIFY(qFuzzyCompare(*w.giS, 28.0 / 30.0));
        QCOMPARE(*w.giL, 0.0);
        const auto none = GradingIndices::summarise(std::span<const AssemblyTally>(t).first(15), 15);
        QVERIFY(!none.giS.has_value());
    }
};

QTEST_GUILESS_MAIN(TestGradingIndices)
#include "tst_gradingindices.moc"
