// The learned strategy's rules of the cell's physics, one observation at a time (no simulator):
// what it does on a moment-only contact (and when the tip does not follow its steps), when pressed hard,
// after a push that did not ride down or that wound the PCD's torsion spring, and with a side load before the
// insertion. tst_assemblycontroller runs the same rules against the simulated physics.
#include "core/assembly/AssemblyGeometry.h"
#include "core/assembly/LearnedStrategy.h"
#include "core/learning/LevelWeights.h"

#include <QTest>

#include <cmath>

using namespace sc::core;
using learning::Move;
using learning::MoveKind;
using learning::MoveOutcome;
using learning::TaskPhase;

namespace {

/// An observation with these levels (Fx … Mz); the wrench is a reading inside each level's region.
assembly::Observation observe(const learning::TuningProfile &profile, TaskPhase phase,
                              const QList<int> &levels, bool splined, bool thresholdCrossed = false)
{
    assembly::Observation o;
    o.state.phase = phase;
    std::size_t i = 0;
    for (const int l : levels) {
        o.state.levels[i] = static_cast<std::int8_t>(l);
        // 5 N per Fz region, 2 N per Fx/Fy region, 0.1 N·m per moment region: near enough for the
        // strategy, which reads the wrench only to break a tie between Mx and My.
        const double unit = i == 2 ? 5.0 : i < 3 ? 2.0 : 0.1;
        o.wrench.v[i] = l * unit;
        ++i;
    }
    o.e = learning::LevelWeights(profile).evaluate(o.state);
    o.compressed = o.state.level(2) < 0;
    o.thresholdCrossed = thresholdCrossed;
    o.splined = splined;
    return o;
}

/// An experience base that holds one unrelated example, so that no random start move is drawn.
learning::ExperienceBase someExperience()
{
    learning::ExperienceBase base;
    learning::State elsewhere;
    elsewhere.phase = TaskPhase::Insertion;
    elsewhere.levels = {0, 0, -1, 0, 0, 5};
    base.addSequence({{elsewhere.key(), Move(MoveKind::GuardedInsert), 1.0}});
    return base;
}

} // namespace

/// The rules LearnedStrategy applies before the state-by-state learning.
class TestLearnedStrategy : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void momentOnlyContactStepsTowardsTheHole_data()
    {
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<bool>("splined");
        QTest::addColumn<QString>("move");
        // The profile's corrective moves read on the face: Mx > 0 rests at −Y → +Y, My > 0 at +X → −X.
        QTest::newRow("Mx+1, spline -> +Y") << QList<int> {0, 0, -2, 1, 0, 0} << true << QStringLiteral("+Y");
        QTest::newRow("Mx-1, plain -> -Y")
            << QList<int> {0, 0, -2, -1, 0, 0} << false << QStringLiteral("-Y");
        QTest::newRow("My+1, spline -> -X") << QList<int> {0, 0, -2, 0, 1, 0} << true << QStringLiteral("-X");
        QTest::newRow("My-2, plain -> +X")
            << QList<int> {0, 0, -2, 0, -2, 0} << false << QStringLiteral("+X");
        QTest::newRow("Mx+1 My-2: the larger -> +X")
            << QList<int> {0, 0, -2, 1, -2, 0} << true << QStringLiteral("+X");
        QTest::newRow("Mx-2 My+1: the larger -> -Y")
            << QList<int> {0, 0, -2, -2, 1, 0} << false << QStringLiteral("-Y");
    }
    void momentOnlyContactStepsTowardsTheHole()
    {
        QFETCH(QList<int>, levels);
        QFETCH(bool, splined);
        QFETCH(QString, move);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const auto now = observe(profile, TaskPhase::FineMotion, levels, splined);
        const auto m = strategy.nextMove(now, TaskPhase::FineMotion);
        QVERIFY(m);
        QCOMPARE(m->name(), move);
    }

    void theFaceStepIsKeptAndRepeatedWhileTheMomentStays()
    {
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const auto onFace = observe(profile, TaskPhase::FineMotion, {0, 0, -2, 1, 0, 0}, true);
        const auto first = strategy.nextMove(onFace, TaskPhase::FineMotion);
        QVERIFY(first);
        QCOMPARE(first->name(), QStringLiteral("+Y"));
        // Off the face onto the chamfer: a lateral force appears and E rises (a failure by §6.7),
        // yet the same moment says the hole is still that way. Not undone: a second step.
        const auto onChamfer = observe(profile, TaskPhase::FineMotion, {0, 1, -2, 3, 0, 0}, true);
        QVERIFY(onChamfer.e > onFace.e);
        strategy.moveDone(onFace, *first, onChamfer, MoveOutcome::Failed);
        const auto second = strategy.nextMove(onChamfer, TaskPhase::FineMotion);
        QVERIFY(second);
        QCOMPARE(second->name(), QStringLiteral("+Y"));
        // Two steps at most: the next move comes from elsewhere (here the push of a held-up shaft).
        strategy.moveDone(onChamfer, *second, onChamfer, MoveOutcome::Failed);
        const auto third = strategy.nextMove(onChamfer, TaskPhase::FineMotion);
        QVERIFY(third);
        QCOMPARE(third->kind, MoveKind::GuardedInsert);
    }

    void twoFaceStepsTheTipDidNotFollowGoBackAndProbeThePhase_data()
    {
        QTest::addColumn<double>("fxAfterSecond");
        QTest::addColumn<QString>("third");
        // My-1 on the face: +X twice. After the first step Fx is 3.4 N. Held in the hole's entry
        // the second step loads the PCD's lateral spring further (the simulated cell: +2.0-2.5 N);
        // sliding over the face, friction caps the load (at most +0.4 N).
        QTest::newRow("held: +2.1 N, back and probe") << 5.5 << QStringLiteral("-X×2");
        QTest::newRow("held: +1.1 N, back and probe") << 4.5 << QStringLiteral("-X×2");
        QTest::newRow("sliding: +0.2 N, push") << 3.6 << QStringLiteral("free-insert");
        QTest::newRow("sliding: -0.9 N, push") << 2.5 << QStringLiteral("free-insert");
    }
    void twoFaceStepsTheTipDidNotFollowGoBackAndProbeThePhase()
    {
        QFETCH(double, fxAfterSecond);
        QFETCH(QString, third);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const auto onFace = observe(profile, TaskPhase::FineMotion, {0, 0, -2, 0, -1, 0}, true);
        const auto first = strategy.nextMove(onFace, TaskPhase::FineMotion);
        QVERIFY(first);
        QCOMPARE(first->name(), QStringLiteral("+X"));
        auto afterFirst = observe(profile, TaskPhase::FineMotion, {1, 0, -2, 0, -4, 0}, true);
        afterFirst.wrench.v[0] = 3.4;
        strategy.moveDone(onFace, *first, afterFirst, MoveOutcome::Failed);
        const auto second = strategy.nextMove(afterFirst, TaskPhase::FineMotion);
        QVERIFY(second);
        QCOMPARE(second->name(), QStringLiteral("+X"));
        auto afterSecond = observe(profile, TaskPhase::FineMotion, {2, 0, -2, 0, -5, 0}, true);
        afterSecond.wrench.v[0] = fxAfterSecond;
        strategy.moveDone(afterFirst, *second, afterSecond, MoveOutcome::Failed);
        const auto next = strategy.nextMove(afterSecond, TaskPhase::FineMotion);
        QVERIFY(next);
        QCOMPARE(next->name(), third);
        if (next->kind == MoveKind::GuardedInsert)
            return;
        // Back where the approach ended, with the same moment: teeth on teeth over the hole, so
        // the phase probe comes now, not another face step.
        strategy.moveDone(afterSecond, *next, onFace, MoveOutcome::Succeeded);
        const auto probe = strategy.nextMove(onFace, TaskPhase::FineMotion);
        QVERIFY(probe);
        QVERIFY2(probe->isRotation(), qPrintable(probe->name()));
    }

    void aProbeBitesOnlyWhenItLetsTheTipDown_data()
    {
        QTest::addColumn<double>("reliefN");
        QTest::addColumn<QString>("next");
        // The first probe took the Fz level from -2 to -1. Half a Z increment of descent (0.2 mm,
        // 2.9 N at the PCD's 84 lb/in) is a bite: stay at this phase and push. Less is the robot's
        // repeatability moving Fz across a region edge: probe the other end.
        QTest::newRow("6 N off: a bite, push") << 6.0 << QStringLiteral("free-insert");
        QTest::newRow("3 N off: a bite, push") << 3.0 << QStringLiteral("free-insert");
        QTest::newRow("0.8 N off: the other end") << 0.8 << QStringLiteral("-T×15");
        QTest::newRow("2.5 N off: the other end") << 2.5 << QStringLiteral("-T×15");
    }
    void aProbeBitesOnlyWhenItLetsTheTipDown()
    {
        QFETCH(double, reliefN);
        QFETCH(QString, next);
        learning::TuningProfile profile;
        profile.rotation.positiveFirst = true;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const double k = assembly::AssemblyGeometry {}.pcdAxialStiffness;
        auto onTeeth = observe(profile, TaskPhase::FineMotion, {0, 0, -2, 0, 0, 0}, true);
        onTeeth.wrench.v[2] = -10.2;
        onTeeth.heldUpM = 10.2 / k;
        const auto probe = strategy.nextMove(onTeeth, TaskPhase::FineMotion);
        QVERIFY(probe);
        QCOMPARE(probe->name(), QStringLiteral("+T×8"));
        auto eased = observe(profile, TaskPhase::FineMotion, {0, 0, -1, 0, 0, 0}, true);
        eased.wrench.v[2] = -10.2 + reliefN;
        eased.heldUpM = (10.2 - reliefN) / k;
        eased.rotationRad = 8 * profile.increments.theta;
        strategy.moveDone(onTeeth, *probe, eased, MoveOutcome::Succeeded);
        const auto m = strategy.nextMove(eased, TaskPhase::FineMotion);
        QVERIFY(m);
        QCOMPARE(m->name(), next);
    }

    void teethOnTheToothEndsAreProbedNotStepped_data()
    {
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<int>("rest");
        QTest::addColumn<bool>("probe");
        using R = assembly::Observation::TipRest;
        // The approach left the tip at the tooth ends (the entry chamfer's depth): the offset in
        // the entry gives a moment, or a side load, but the hole was found; the phase is wrong.
        QTest::newRow("moment only, tooth ends")
            << QList<int> {0, 0, -2, 1, 0, 0} << int(R::ToothEnds) << true;
        QTest::newRow("side load 3, tooth ends")
            << QList<int> {1, 0, -2, -1, -3, 0} << int(R::ToothEnds) << true;
        // The same readings on the face: a hole missed sideways, stepped towards (or searched).
        QTest::newRow("moment only, face") << QList<int> {0, 0, -2, 1, 0, 0} << int(R::Face) << false;
        QTest::newRow("side load 3, face") << QList<int> {1, 0, -2, -1, -3, 0} << int(R::Face) << false;
        QTest::newRow("moment only, not known") << QList<int> {0, 0, -2, 1, 0, 0} << int(R::Unknown) << false;
    }
    void teethOnTheToothEndsAreProbedNotStepped()
    {
        QFETCH(QList<int>, levels);
        QFETCH(int, rest);
        QFETCH(bool, probe);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        auto now = observe(profile, TaskPhase::FineMotion, levels, true);
        now.tipRest = static_cast<assembly::Observation::TipRest>(rest);
        const auto m = strategy.nextMove(now, TaskPhase::FineMotion);
        QVERIFY(m);
        const int limit = static_cast<int>(std::lround(profile.rotation.limit / profile.increments.theta));
        const bool probed = m->isRotation() && m->steps == limit - 2;
        QVERIFY2(probed == probe, qPrintable(m->name()));
    }

    void teethPartWayDownTheChamfersTurnFirst_data()
    {
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<int>("rest");
        QTest::addColumn<QString>("first");
        using R = assembly::Observation::TipRest;
        // The approach stopped with the teeth part way down the tooth chamfers, the torsion spring
        // wound a little: turn two increments the way that unwinds it (the profile's Mz move),
        // then push.
        QTest::newRow("Mz+1 on the chamfers")
            << QList<int> {0, 0, -2, 0, 0, 1} << int(R::ToothChamfers) << QStringLiteral("-T×2");
        QTest::newRow("Mz-2 on the chamfers, side load")
            << QList<int> {-1, 0, -2, 0, 1, -2} << int(R::ToothChamfers) << QStringLiteral("+T×2");
        // Deeper in with a little Mz: most such phases mesh in one push (seeds 1-48), so push.
        QTest::newRow("Mz+1 deeper") << QList<int> {0, 0, -2, 0, 0, 1} << int(R::Deeper)
                                     << QStringLiteral("free-insert");
        // A push that wound the spring well into its range, deeper in: turn back, then push.
        QTest::newRow("Mz+5 deeper") << QList<int> {-1, 0, -5, 0, 1, 5} << int(R::Deeper)
                                     << QStringLiteral("-T×2");
    }
    void teethPartWayDownTheChamfersTurnFirst()
    {
        QFETCH(QList<int>, levels);
        QFETCH(int, rest);
        QFETCH(QString, first);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        auto now = observe(profile, TaskPhase::FineMotion, levels, true, levels[2] <= -5);
        now.tipRest = static_cast<assembly::Observation::TipRest>(rest);
        const auto m = strategy.nextMove(now, TaskPhase::FineMotion);
        QVERIFY(m);
        QCOMPARE(m->name(), first);
        if (!m->isRotation())
            return;
        // The turn let the teeth slide down (Mz gone, the load eased): the push comes next, not a
        // phase probe of what now looks like teeth resting on teeth.
        auto after = observe(profile, TaskPhase::FineMotion, {0, 0, -1, 0, 0, 0}, true);
        after.tipRest = assembly::Observation::TipRest::Deeper;
        strategy.moveDone(now, *m, after, MoveOutcome::Succeeded);
        const auto next = strategy.nextMove(after, TaskPhase::FineMotion);
        QVERIFY(next);
        QCOMPARE(next->kind, MoveKind::GuardedInsert);
        // Once an assembly: a second such contact is left to the other rules (a push that wound the
        // spring to the guard's stop turns back by their own rule, aPushThatWoundTheTorsionSpring…).
        if (now.tipRest != assembly::Observation::TipRest::ToothChamfers)
            return;
        strategy.moveDone(after, *next, now, MoveOutcome::Stalled);
        const auto again = strategy.nextMove(now, TaskPhase::FineMotion);
        QVERIFY(again);
        QVERIFY2(again->name() != first, qPrintable(again->name()));
    }

    void theProbeOnTeethPressedHardTurnsUnderTheLoad_data()
    {
        QTest::addColumn<QList<int>>("levels");
        // A free insertion stopped at the Fz threshold on the tooth ends, no Mz: the teeth can turn
        // under the load and drop into mesh, so the probe comes at once (no ease-off first).
        QTest::newRow("Fz-5") << QList<int> {0, 0, -5, 0, 0, 0};
        QTest::newRow("Fz-5, small side load") << QList<int> {-1, 1, -5, 1, 1, 0};
        QTest::newRow("Fz-3") << QList<int> {0, 0, -3, 0, 0, 0};
    }
    void theProbeOnTeethPressedHardTurnsUnderTheLoad()
    {
        QFETCH(QList<int>, levels);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const auto pressed = observe(profile, TaskPhase::FineMotion, levels, true, levels[2] <= -5);
        const auto m = strategy.nextMove(pressed, TaskPhase::FineMotion);
        QVERIFY(m);
        QVERIFY2(m->isRotation(), qPrintable(m->name()));
        const int limit = static_cast<int>(std::lround(profile.rotation.limit / profile.increments.theta));
        QCOMPARE(m->steps, limit - 2); // to the probe's end of the rotation range
    }

    void theFreeInsertionComesFirstWhateverTheSideLoad_data()
    {
        QTest::addColumn<int>("phase");
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<bool>("splined");
        // Held up above the hole: a push may ride the chamfer down.
        const int fine = static_cast<int>(TaskPhase::FineMotion);
        QTest::newRow("held up, Fx+3 My-2, spline") << fine << QList<int> {3, 0, -2, 0, -2, 0} << true;
        QTest::newRow("held up, Fy-5 Mx-4, plain") << fine << QList<int> {0, -5, -2, -4, 0, 0} << false;
        QTest::newRow("held up, Fx+2 Mz+3, spline") << fine << QList<int> {2, 0, -1, 0, 0, 3} << true;
        // Entering: the insertion goes on; the chamfers and the PCD take the side load up.
        const int insertion = static_cast<int>(TaskPhase::Insertion);
        QTest::newRow("entering, Fx+4 My+3, spline") << insertion << QList<int> {4, 0, 0, 0, 3, 0} << true;
        QTest::newRow("entering, Fy-3 Mx-5, spline") << insertion << QList<int> {0, -3, -1, -5, 0, 0} << true;
        QTest::newRow("entering, Fx-5, plain") << insertion << QList<int> {-5, 0, 0, 0, 0, 0} << false;
    }
    void theFreeInsertionComesFirstWhateverTheSideLoad()
    {
        QFETCH(int, phase);
        QFETCH(QList<int>, levels);
        QFETCH(bool, splined);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const auto p = static_cast<TaskPhase>(phase);
        const auto m = strategy.nextMove(observe(profile, p, levels, splined), p);
        QVERIFY(m);
        QCOMPARE(m->name(), QStringLiteral("free-insert"));
    }

    void pressedHardEasesOffBeforeMovingSideways_data()
    {
        QTest::addColumn<int>("phaseAfter");
        QTest::addColumn<QList<int>>("levelsAfter");
        QTest::addColumn<QString>("then");
        // Still above the hole: the lateral move chosen for the pressed state (Fx+5 → −X).
        QTest::newRow("eased, still held up") << static_cast<int>(TaskPhase::FineMotion)
                                              << QList<int> {5, 0, -2, 0, -3, 0} << QStringLiteral("-X");
        // Relieved, the shaft slid off the chamfer into the hole: insert, do not move sideways.
        QTest::newRow("eased into the hole")
            << static_cast<int>(TaskPhase::Insertion) << QList<int> {1, 0, 0, 0, -1, 0}
            << QStringLiteral("free-insert");
    }
    void pressedHardEasesOffBeforeMovingSideways()
    {
        QFETCH(int, phaseAfter);
        QFETCH(QList<int>, levelsAfter);
        QFETCH(QString, then);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        // At the Fz threshold with a side load: no push (the threshold is crossed), and no
        // lateral move dragged across the chamfer at 30 N.
        const auto pressed = observe(profile, TaskPhase::FineMotion, {5, 0, -5, 0, -3, 0}, false, true);
        const auto ease = strategy.nextMove(pressed, TaskPhase::FineMotion);
        QVERIFY(ease);
        QCOMPARE(ease->name(), QStringLiteral("-Z×3"));
        const auto p = static_cast<TaskPhase>(phaseAfter);
        const auto eased = observe(profile, p, levelsAfter, false);
        strategy.moveDone(pressed, *ease, eased, MoveOutcome::Succeeded);
        const auto next = strategy.nextMove(eased, p);
        QVERIFY(next);
        QCOMPARE(next->name(), then);
    }

    void aPushThatWoundTheTorsionSpringTurnsBackWithoutEasingOff_data()
    {
        QTest::addColumn<QList<int>>("stalled");
        QTest::addColumn<int>("turn");
        // The tooth chamfers wound the PCD's torsion spring until the push stopped at the Fz
        // threshold: turning the way Mz says unwinds it and lets the teeth slide into mesh, so
        // there is nothing to ease off first.
        QTest::newRow("Mz-5 -> +θ") << QList<int> {0, 0, -5, 0, 0, -5}
                                    << static_cast<int>(MoveKind::PlusTheta);
        QTest::newRow("Mz+5 -> -θ") << QList<int> {0, 0, -5, 0, 0, 5}
                                    << static_cast<int>(MoveKind::MinusTheta);
        QTest::newRow("Mz+4, side load -> -θ")
            << QList<int> {1, 0, -5, 0, -1, 4} << static_cast<int>(MoveKind::MinusTheta);
    }
    void aPushThatWoundTheTorsionSpringTurnsBackWithoutEasingOff()
    {
        QFETCH(QList<int>, stalled);
        QFETCH(int, turn);
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        QList<int> before = stalled;
        before[2] = -2;
        before[5] = stalled[5] > 0 ? 2 : -2;
        const auto held = observe(profile, TaskPhase::FineMotion, before, true);
        const auto push = strategy.nextMove(held, TaskPhase::FineMotion);
        QVERIFY(push);
        QCOMPARE(push->kind, MoveKind::GuardedInsert);
        const auto wound = observe(profile, TaskPhase::FineMotion, stalled, true, true);
        strategy.moveDone(held, *push, wound, MoveOutcome::Stalled);
        const auto next = strategy.nextMove(wound, TaskPhase::FineMotion);
        QVERIFY(next);
        QVERIFY2(static_cast<int>(next->kind) == turn, qPrintable(next->name()));
    }

    void aLongTurnWhilePressedEasesOffFirst()
    {
        // Experience says turn 8° here: further than a search step, so the teeth could be carried
        // past the mesh onto the other flank at 25 N; the load comes off first.
        const learning::TuningProfile profile;
        const auto wound = observe(profile, TaskPhase::FineMotion, {0, 0, -5, 0, 0, -5}, true, true);
        learning::ExperienceBase base;
        base.addSequence({{wound.state.key(), Move(MoveKind::PlusTheta, 8), 3.0}});
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const auto next = strategy.nextMove(wound, TaskPhase::FineMotion);
        QVERIFY(next);
        QVERIFY2(next->kind == MoveKind::RetractZ, qPrintable(next->name()));
    }

    void aPushThatDidNotRideDownIsNotRepeatedBeforeTheShaftMoves()
    {
        const learning::TuningProfile profile;
        const auto base = someExperience();
        assembly::LearnedStrategy strategy(profile, base, 1);
        strategy.beginAssembly(0);
        const auto held = observe(profile, TaskPhase::FineMotion, {2, 0, -2, 0, 0, 0}, false);
        const auto push = strategy.nextMove(held, TaskPhase::FineMotion);
        QVERIFY(push);
        QCOMPARE(push->kind, MoveKind::GuardedInsert);
        // It went a little way down and stopped short of the threshold, still above the hole.
        const auto pushed = observe(profile, TaskPhase::FineMotion, {2, 0, -3, 0, 0, 0}, false);
        strategy.moveDone(held, *push, pushed, MoveOutcome::Progressed);
        for (int i = 0; i < 4; ++i) {
            const auto m = strategy.nextMove(pushed, TaskPhase::FineMotion);
            QVERIFY(m);
            QVERIFY2(m->kind != MoveKind::GuardedInsert, qPrintable(m->name()));
            if (m->isTranslation() || m->isRotation())
                return; // moved otherwise: a push may come again
            strategy.moveDone(pushed, *m, pushed, MoveOutcome::Failed);
        }
        QFAIL("no lateral or rotation move after the push");
    }
};

QTEST_APPLESS_MAIN(TestLearnedStrategy)
#include "tst_learnedstrategy.moc"
