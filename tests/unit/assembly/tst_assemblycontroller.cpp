// The assembly controller on the simulated cell (issue 5): phases, termination, stops and the
// safety of every abort (the shaft retracted, or no motion at all after an e-stop).
#include "core/assembly/AssemblyController.h"
#include "core/assembly/FixedStrategy.h"
#include "core/assembly/LearnedStrategy.h"
#include "core/assembly/OracleMoves.h"
#include "core/device/CancelToken.h"
#include "core/learning/ExampleSequence.h"
#include "core/learning/ExperienceBase.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"

#include <QTest>

#include <memory>

using namespace sc::core;
using learning::MoveKind;
using learning::MoveOutcome;
using learning::TaskPhase;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// A simulated cell with the part errors given, and a controller on it.
struct Rig
{
    std::shared_ptr<sim::SimulatedCell> cell;
    std::unique_ptr<sim::SimulatedRobotLink> robot;
    std::unique_ptr<sim::SimulatedSensorLink> sensor;
    std::unique_ptr<assembly::ForceReader> forces;
    std::unique_ptr<assembly::AssemblyController> controller;
    learning::TuningProfile profile;

    explicit Rig(const sim::PartErrors &errors, bool spline = true,
                 learning::TuningProfile p = learning::TuningProfile {})
        : profile(std::move(p))
    {
        sim::SimulatedCellConfig c;
        c.part = spline ? sim::PartProfile::spline() : sim::PartProfile::plain();
        c.robot.errorsEnabled = false;
        auto made = sim::SimulatedCell::create(c);
        if (!made)
            qFatal("%s", qPrintable(made.error().toString()));
        cell = std::move(*made);
        cell->setPartErrors(errors);
        robot = std::make_unique<sim::SimulatedRobotLink>(cell);
        sensor = std::make_unique<sim::SimulatedSensorLink>(cell);
        if (!robot->open() || !sensor->open())
            qFatal("cannot open the simulated links");
        forces = std::make_unique<assembly::ForceReader>(*sensor, cell->chain());
        controller = std::make_unique<assembly::AssemblyController>(*robot, *forces, profile,
                                                                    assembly::AssemblyGeometry::of(c));
    }
};

sim::PartErrors errors(double dxMm, double dyMm, double phaseDeg)
{
    sim::PartErrors e;
    e.dx = dxMm * 1e-3;
    e.dy = dyMm * 1e-3;
    e.phase = phaseDeg * kDeg;
    return e;
}

/// One line a move (move, state before -> after, outcome), for failure messages.
QString traceOf(const learning::AssemblyRecord &rec)
{
    QString trace;
    for (const auto &m : rec.moves)
        trace += QStringLiteral("%1 %2 -> %3 (%4)\n")
                     .arg(m.move.name(), m.stateBefore.toString(), m.state.toString())
                     .arg(static_cast<int>(m.outcome));
    return trace;
}

/// The learned strategy, keeping the observation it was given after the approach.
class ApproachRecorder : public assembly::AssemblyStrategy
{
public:
    ApproachRecorder(const learning::TuningProfile &profile, const learning::ExperienceBase &base)
        : m_inner(profile, base, 1)
    { }
    QString name() const override { return m_inner.name(); }
    void beginAssembly(int ordinal) override
    {
        m_afterApproach.reset();
        m_inner.beginAssembly(ordinal);
    }
    void restarted() override { m_inner.restarted(); }
    std::optional<learning::Move> nextMove(const assembly::Observation &now,
                                           learning::TaskPhase phase) override
    {
        if (!m_afterApproach)
            m_afterApproach = now;
        return m_inner.nextMove(now, phase);
    }
    void moveDone(const assembly::Observation &before, const learning::Move &move,
                  const assembly::Observation &after, learning::MoveOutcome outcome) override
    {
        m_inner.moveDone(before, move, after, outcome);
    }
    std::optional<assembly::Observation> m_afterApproach;

private:
    assembly::LearnedStrategy m_inner;
};

learning::ExperienceBase unrelatedExperience()
{
    learning::ExperienceBase base; // one unrelated example: no random start move
    learning::State elsewhere;
    elsewhere.phase = TaskPhase::Insertion;
    elsewhere.levels = {0, 0, -1, 0, 0, 5};
    base.addSequence({{elsewhere.key(), learning::Move(MoveKind::GuardedInsert), 1.0}});
    return base;
}

/// One assembly of @p rig's part by the learned strategy, with no random start move.
learning::AssemblyRecord runLearned(Rig &rig)
{
    const auto base = unrelatedExperience();
    assembly::LearnedStrategy strategy(rig.profile, base, 1);
    return rig.controller->run(strategy, 0);
}

/// Checks what every record of every assembly must satisfy.
void checkRecords(const learning::AssemblyRecord &rec)
{
    QVERIFY(!rec.moves.empty());
    QCOMPARE(rec.moves.front().move.kind, MoveKind::GuardedApproach);
    for (std::size_t i = 0; i < rec.moves.size(); ++i)
        QCOMPARE(rec.moves[i].index, int(i));
}

} // namespace

class TestAssemblyController : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void centredPartGoesStraightIn_data()
    {
        QTest::addColumn<bool>("spline");
        QTest::addColumn<bool>("learned");
        QTest::newRow("spline, fixed") << true << false;
        QTest::newRow("spline, learned") << true << true;
        QTest::newRow("plain, fixed") << false << false;
        QTest::newRow("plain, learned") << false << true;
    }
    void centredPartGoesStraightIn()
    {
        QFETCH(bool, spline);
        QFETCH(bool, learned);
        Rig rig(errors(0, 0, 0), spline);
        learning::ExperienceBase base;
        assembly::LearnedStrategy ls(rig.profile, base, 1);
        assembly::FixedStrategy fs(rig.profile);
        assembly::AssemblyStrategy &strategy = learned ? static_cast<assembly::AssemblyStrategy &>(ls) : fs;
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY2(rec.success, qPrintable(rec.abortReason));
        checkRecords(rec);
        // No fine motion: the approach ends past the chamfers without a contact force.
        QCOMPARE(rec.moves.front().outcome, MoveOutcome::Progressed);
        if (learned) {
            // Nothing in the way: the free insertion is one guarded command (§5.7).
            QCOMPARE(int(rec.moves.size()), 2);
            QCOMPARE(rec.moves[1].move.kind, MoveKind::GuardedInsert);
        } else {
            for (const auto &m : rec.moves)
                QVERIFY(m.move.kind == MoveKind::GuardedApproach || m.move.kind == MoveKind::InsertZ);
            // ALGO1's Z steps of 0.4 mm (§7.3.1) from the 2 mm the approach ends at to the 25 mm bottom.
            const int steps = int(rec.moves.size()) - 1;
            QVERIFY2(steps >= 55 && steps <= 62, qPrintable(QString::number(steps)));
        }
        // Ended at the bottom (§6.5) with 3× the contact force or the bottom's slope.
        const auto &last = rec.moves.back();
        QVERIFY(-last.commanded.z
                >= rig.cell->config().part.holeDepthM - rig.profile.termination.bottomTolerance);
        QVERIFY(last.wrench.fz() <= -rig.profile.termination.pointContactForce);
        QVERIFY(rec.cycleTimeS > 0.0);
        // Unloaded: out of the hole at the approach height.
        QVERIFY(rig.cell->reportedPose().z >= 4.9e-3);
    }

    void faceLandingIsCorrectedLaterally()
    {
        // 1.5 mm off in +X: beyond the chamfers (W = 1 mm, Eq. 5.2), so the shaft lands on the face.
        Rig rig(errors(-1.5, 0, 0), false);
        learning::ExperienceBase base;
        assembly::LearnedStrategy strategy(rig.profile, base, 1);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY2(rec.success, qPrintable(rec.abortReason));
        checkRecords(rec);
        QCOMPARE(rec.moves.front().outcome, MoveOutcome::Progressed);
        QCOMPARE(rec.moves[1].phase, TaskPhase::FineMotion);
        bool lateral = false;
        for (const auto &m : rec.moves)
            lateral = lateral || m.move.isTranslation();
        QVERIFY(lateral);
    }

    void splinePhaseIsSearched()
    {
        // 8° off in phase: teeth on teeth, beyond what the tooth chamfers capture (§5.6).
        Rig rig(errors(0, 0, 8), true);
        assembly::FixedStrategy strategy(rig.profile);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY2(rec.success, qPrintable(rec.abortReason));
        int rotations = 0;
        for (const auto &m : rec.moves)
            rotations += m.move.isRotation() ? 1 : 0;
        QVERIFY(rotations >= 3); // ALGO1's 1° steps, clockwise first
        QVERIFY(std::abs(rig.cell->partErrors().phase - 8 * kDeg) < 1e-12);
    }

    void teethOnTeethAreProbedAtBothEnds_data()
    {
        QTest::addColumn<double>("phaseDeg");
        // Beyond the tooth-chamfer capture (±4.6° for the default spline) on either side.
        QTest::newRow("+8°") << 8.0;
        QTest::newRow("-8°") << -8.0;
        QTest::newRow("+6°") << 6.0;
        QTest::newRow("-9.5°") << -9.5;
    }
    void teethOnTeethAreProbedAtBothEnds()
    {
        QFETCH(double, phaseDeg);
        Rig rig(errors(0, 0, phaseDeg), true);
        learning::ExperienceBase base; // nothing learned yet: no force says which way
        assembly::LearnedStrategy strategy(rig.profile, base, 1);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY2(rec.success, qPrintable(rec.abortReason));
        checkRecords(rec);
        int rotations = 0;
        for (const auto &m : rec.moves)
            rotations += m.move.isRotation() ? 1 : 0;
        // Two probes near the ends of ±10° find the phase whichever way it lies.
        QVERIFY2(rotations >= 1 && rotations <= 2, qPrintable(QString::number(rotations)));
    }

    void offCentreAtTheWrongPhaseIsFound_data()
    {
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("dyMm");
        QTest::addColumn<double>("phaseDeg");
        QTest::addColumn<int>("maxMoves"); // 0: no bound
        // Beyond the lateral capture (1.106 mm measured, OracleMoves) and beyond the tooth-chamfer
        // capture (4.6°) at once: the hole is missed, and then the phase.
        QTest::newRow("missed, +X, +8°") << 1.3 << 0.0 << 8.0 << 0;
        QTest::newRow("missed, -Y, -8°") << 0.0 << -1.3 << -8.0 << 0;
        QTest::newRow("missed, diagonal, +7°") << -0.95 << 0.95 << 7.0 << 0;
        // Inside the lateral capture but off centre: at the right end the teeth bite (Fz eases)
        // while the offset raises a side load (E rises). Approach, at most two probes, the
        // side-load corrections, the insertion: no spiral (a spiral takes 30 moves or more;
        // before the probe was judged by Fz, "+X, -6.6°" took 96).
        QTest::newRow("biting, +X, -6.6°") << 0.85 << 0.0 << -6.6 << 10;
        QTest::newRow("biting, -Y, +6.5°") << 0.0 << -0.8 << 6.5 << 10;
        QTest::newRow("biting, diagonal, -7.5°") << 0.55 << 0.55 << -7.5 << 10;
    }
    void offCentreAtTheWrongPhaseIsFound()
    {
        QFETCH(double, dxMm);
        QFETCH(double, dyMm);
        QFETCH(double, phaseDeg);
        QFETCH(int, maxMoves);
        Rig rig(errors(dxMm, dyMm, phaseDeg), true);
        learning::ExperienceBase base;
        assembly::LearnedStrategy strategy(rig.profile, base, 1);
        const auto rec = rig.controller->run(strategy, 0);
        const QString trace = traceOf(rec);
        QVERIFY2(rec.success, qPrintable(rec.abortReason + QLatin1Char('\n') + trace));
        checkRecords(rec);
        for (const auto &m : rec.moves)
            QVERIFY(std::abs(m.commanded.theta)
                    <= rig.profile.rotation.limit + 2 * rig.profile.increments.theta + 1e-9);
        if (maxMoves > 0)
            QVERIFY2(rec.moves.size() <= std::size_t(maxMoves), qPrintable(trace));
    }

    void aPushOnTheToothChamfersMeshesWithoutATurn_data()
    {
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("phaseDeg");
        // Within what the tooth chamfers turn the shaft under one push (3.0-3.2° here, the
        // approach having stopped first): the push winds the PCD's torsion spring past 60 % of its
        // range before the teeth mesh. Stopping it at 60 %, as the guard did, cost a turn and a
        // second push (3 moves); at 70 % approach and push do it.
        QTest::newRow("+3.0°") << 0.0 << 3.0;
        QTest::newRow("+3.1°") << 0.0 << 3.1;
        QTest::newRow("+3.2°") << 0.0 << 3.2;
        QTest::newRow("-3.0°") << 0.0 << -3.0;
        QTest::newRow("-3.2°") << 0.0 << -3.2;
        QTest::newRow("0.6 mm off, +3.2°") << -0.6 << 3.2;
    }
    void aPushOnTheToothChamfersMeshesWithoutATurn()
    {
        QFETCH(double, dxMm);
        QFETCH(double, phaseDeg);
        Rig rig(errors(dxMm, 0, phaseDeg), true);
        const auto rec = runLearned(rig);
        const QString trace = traceOf(rec);
        QVERIFY2(rec.success, qPrintable(rec.abortReason + QLatin1Char('\n') + trace));
        checkRecords(rec);
        QVERIFY2(rec.moves.size() == 2, qPrintable(trace));
        // Never past the torsion spring's 5° range (Table IV; 34 lb·in/rad, PcdProfile).
        const double rangeNm = 34.0 * 4.4482216152605 * 0.0254 * (5.0 * kDeg);
        for (const auto &m : rec.moves)
            QVERIFY2(std::abs(m.wrench.mz()) < rangeNm, qPrintable(trace));
    }

    void noPushAloneMeshesBeyondThePushAngle_data()
    {
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("phaseDeg");
        QTest::addColumn<bool>("learned");
        // Inside the lateral capture, between what a push from the approach meshes (3.53°) and
        // the tooth chamfers (4.60°): the count says a turn is needed, and no strategy does it
        // with approach and push alone.
        QTest::newRow("centred, +3.6°, learned") << 0.0 << 3.6 << true;
        QTest::newRow("centred, -4.0°, learned") << 0.0 << -4.0 << true;
        QTest::newRow("0.6 mm off, +4.3°, learned") << 0.6 << 4.3 << true;
        QTest::newRow("1.0 mm off, -4.55°, learned") << -1.0 << -4.55 << true;
        QTest::newRow("centred, +3.6°, fixed") << 0.0 << 3.6 << false;
        QTest::newRow("0.6 mm off, -4.3°, fixed") << 0.6 << -4.3 << false;
    }
    void noPushAloneMeshesBeyondThePushAngle()
    {
        QFETCH(double, dxMm);
        QFETCH(double, phaseDeg);
        QFETCH(bool, learned);
        Rig rig(errors(dxMm, 0, phaseDeg), true);
        const auto capture = assembly::OracleMoves::measureCapture(rig.cell->config(), rig.profile.fz.lower);
        const auto count = assembly::OracleMoves::count(*rig.cell, rig.profile, capture);
        QCOMPARE(count.lateral, 0);
        QCOMPARE(count.rotation, 1);
        const auto base = unrelatedExperience();
        assembly::LearnedStrategy learnedStrategy(rig.profile, base, 1);
        assembly::FixedStrategy fixedStrategy(rig.profile);
        assembly::AssemblyStrategy &strategy
            = learned ? static_cast<assembly::AssemblyStrategy &>(learnedStrategy) : fixedStrategy;
        const auto rec = rig.controller->run(strategy, 0);
        const QString trace = traceOf(rec);
        QVERIFY2(rec.success, qPrintable(rec.abortReason + QLatin1Char('\n') + trace));
        QVERIFY2(static_cast<int>(rec.moves.size()) >= count.total(), qPrintable(trace));
    }

    void theApproachTellsWhereTheTipRests_data()
    {
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("phaseDeg");
        QTest::addColumn<int>("rest");
        using R = assembly::Observation::TipRest;
        QTest::newRow("missed sideways: on the face") << 1.5 << 0.0 << int(R::Face);
        QTest::newRow("teeth on teeth: the tooth ends") << 0.0 << -7.0 << int(R::ToothEnds);
        QTest::newRow("off centre, teeth on teeth") << 0.7 << 8.0 << int(R::ToothEnds);
        QTest::newRow("4.2°: on the tooth chamfers") << 0.0 << 4.2 << int(R::ToothChamfers);
        QTest::newRow("off centre, -4.3°") << 0.5 << -4.3 << int(R::ToothChamfers);
        // Within what the approach itself meshes: nothing holds the tip up, nothing to tell.
        QTest::newRow("1°: in") << 0.3 << 1.0 << int(R::Unknown);
    }
    void theApproachTellsWhereTheTipRests()
    {
        QFETCH(double, dxMm);
        QFETCH(double, phaseDeg);
        QFETCH(int, rest);
        Rig rig(errors(dxMm, 0, phaseDeg), true);
        const auto base = unrelatedExperience();
        ApproachRecorder strategy(rig.profile, base);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY2(rec.success, qPrintable(rec.abortReason + QLatin1Char('\n') + traceOf(rec)));
        QVERIFY(strategy.m_afterApproach);
        const auto &o = *strategy.m_afterApproach;
        QVERIFY2(static_cast<int>(o.tipRest) == rest,
                 qPrintable(QStringLiteral("rest %1, tip %2 mm below the face")
                                .arg(static_cast<int>(o.tipRest))
                                .arg((o.depthM - o.heldUpM) * 1e3)));
    }

    void aPhaseNearlyRightTurnsBeforeThePush_data()
    {
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("phaseDeg");
        // Beyond what a push meshes (3.53°), within the tooth chamfers (4.60°): the approach leaves
        // the teeth part way down the chamfers; one turn, one push (the count: approach, turn, push).
        QTest::newRow("centred, +4.2°") << 0.0 << 4.2;
        QTest::newRow("centred, -4.4°") << 0.0 << -4.4;
        QTest::newRow("0.5 mm off, -4.3°") << 0.5 << -4.3;
        QTest::newRow("-0.4 mm off, +4.5°") << -0.4 << 4.5;
    }
    void aPhaseNearlyRightTurnsBeforeThePush()
    {
        QFETCH(double, dxMm);
        QFETCH(double, phaseDeg);
        Rig rig(errors(dxMm, 0, phaseDeg), true);
        const auto rec = runLearned(rig);
        const QString trace = traceOf(rec);
        QVERIFY2(rec.success, qPrintable(rec.abortReason + QLatin1Char('\n') + trace));
        QVERIFY2(rec.moves.size() == 3, qPrintable(trace));
        QVERIFY2(rec.moves[1].move.isRotation() && rec.moves[1].move.steps == 2, qPrintable(trace));
        // The way that meshes: towards the phase error.
        QCOMPARE(rec.moves[1].move.kind, phaseDeg > 0 ? MoveKind::PlusTheta : MoveKind::MinusTheta);
    }

    void teethOnTheToothEndsAreNotSteppedSideways_data()
    {
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("dyMm");
        QTest::addColumn<double>("phaseDeg");
        // Over the hole, off centre in its entry, the teeth on the teeth: the offset gives a moment
        // (which on the face would point to the hole), but stepping sideways cannot help.
        // The first five are where the moment pointed away from the hole (the first is seed 1's
        // part 153): two face steps, taken back by tipHeld, cost 5-7 moves, and 9-11 before that.
        QTest::newRow("-0.53 +0.42, +6.9°") << -0.53 << 0.42 << 6.9;
        QTest::newRow("-0.65 0, +7°") << -0.65 << 0.0 << 7.0;
        QTest::newRow("-0.65 0, -7°") << -0.65 << 0.0 << -7.0;
        QTest::newRow("+0.53 -0.53, +7°") << 0.53 << -0.53 << 7.0;
        QTest::newRow("+0.53 -0.53, -7°") << 0.53 << -0.53 << -7.0;
        QTest::newRow("0.7 mm +X, +7°") << 0.7 << 0.0 << 7.0;
        QTest::newRow("0.7 mm -Y, -8°") << 0.0 << -0.7 << -8.0;
        QTest::newRow("0.6 mm both, +6°") << 0.45 << 0.45 << 6.0;
    }
    void teethOnTheToothEndsAreNotSteppedSideways()
    {
        QFETCH(double, dxMm);
        QFETCH(double, dyMm);
        QFETCH(double, phaseDeg);
        Rig rig(errors(dxMm, dyMm, phaseDeg), true);
        const auto rec = runLearned(rig);
        const QString trace = traceOf(rec);
        QVERIFY2(rec.success, qPrintable(rec.abortReason + QLatin1Char('\n') + trace));
        for (const auto &m : rec.moves) {
            const auto k = m.move.kind;
            QVERIFY2(k != MoveKind::PlusX && k != MoveKind::MinusX && k != MoveKind::PlusY
                         && k != MoveKind::MinusY,
                     qPrintable(trace));
        }
        QVERIFY2(rec.moves.size() <= 4, qPrintable(trace)); // approach, a probe or two, push
    }

    void aTurnThatLetsTheTeethBiteCarriedTheTask_data()
    {
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("phaseDeg");
        QTest::addColumn<bool>("bites"); // the first turn lets the shaft down
        // Off centre inside the lateral capture, teeth on teeth: the first probe meshes, the tip
        // drops off the tooth tops (Fz eases) and the offset loads the hole wall (E rises).
        QTest::newRow("+X, +7°") << 0.9 << 7.0 << true;
        QTest::newRow("-X, +6°") << -0.9 << 6.0 << true;
        // Centred, teeth on teeth, the first probe the wrong way: nothing changes.
        QTest::newRow("centred, -8°, wrong way first") << 0.0 << -8.0 << false;
    }
    void aTurnThatLetsTheTeethBiteCarriedTheTask()
    {
        QFETCH(double, dxMm);
        QFETCH(double, phaseDeg);
        QFETCH(bool, bites);
        Rig rig(errors(dxMm, 0, phaseDeg), true);
        learning::ExperienceBase base;
        assembly::LearnedStrategy strategy(rig.profile, base, 1);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY2(rec.success, qPrintable(rec.abortReason));
        const auto turn = std::find_if(rec.moves.begin(), rec.moves.end(),
                                       [](const learning::MoveRecord &m) { return m.move.isRotation(); });
        QVERIFY(turn != rec.moves.end());
        const QString what = QStringLiteral("%1 %2 E%3 -> %4 E%5 (%6)")
                                 .arg(turn->move.name(), turn->stateBefore.toString())
                                 .arg(turn->eBefore)
                                 .arg(turn->state.toString())
                                 .arg(turn->e)
                                 .arg(learning::moveOutcomeName(turn->outcome));
        if (!bites) {
            QVERIFY2(turn->outcome == MoveOutcome::Failed, qPrintable(what));
            return;
        }
        // By E alone (§6.7) it failed; it let the shaft in all the same: it carried the task, and
        // the example the assembly leaves keeps it.
        QVERIFY2(turn->e > turn->eBefore, qPrintable(what));
        QVERIFY2(turn->state.magnitude(2) < turn->stateBefore.magnitude(2) && turn->state.level(2) < 0,
                 qPrintable(what));
        QVERIFY2(turn->outcome == MoveOutcome::Succeeded, qPrintable(what));
        const auto example = learning::ExampleSequence::extract(rec.moves);
        QVERIFY(std::any_of(example.begin(), example.end(),
                            [](const learning::SequenceStep &s) { return s.move.isRotation(); }));
    }

    void heldUpAtTheEntryIsNotAJam()
    {
        // Teeth on teeth: lifted off the contact the controller takes the shaft for entered
        // (insertion); pushed down it meets the teeth again at the Fz threshold with no depth
        // gained beyond the PCD's compression. That is the entry, not a jam (§5.6): back to fine
        // motion, no retract and restart.
        Rig rig(errors(0, 0, 8), true);
        struct LiftAndPush : assembly::AssemblyStrategy
        {
            int step = 0;
            QVector<TaskPhase> phases;
            QString name() const override { return QStringLiteral("lift-and-push"); }
            void beginAssembly(int) override { }
            std::optional<learning::Move> nextMove(const assembly::Observation &, TaskPhase phase) override
            {
                phases.push_back(phase);
                switch (step++) {
                case 0:
                    return learning::Move(MoveKind::RetractZ, 3);
                case 1:
                    return learning::Move(MoveKind::GuardedInsert);
                default:
                    return std::nullopt;
                }
            }
            void moveDone(const assembly::Observation &, const learning::Move &,
                          const assembly::Observation &, MoveOutcome) override
            { }
        } strategy;
        const auto rec = rig.controller->run(strategy, 0);
        QCOMPARE(rec.abortReason, assembly::AssemblyController::abortSearchExhausted());
        QCOMPARE(strategy.phases.size(), 3);
        QCOMPARE(strategy.phases[0], TaskPhase::FineMotion);
        QCOMPARE(strategy.phases[1], TaskPhase::Insertion); // lifted off: no longer held up
        QCOMPARE(strategy.phases[2], TaskPhase::FineMotion); // held up again at the entry
        int retracts = 0;
        for (const auto &m : rec.moves)
            retracts += m.outcome == MoveOutcome::Retracted ? 1 : 0;
        QCOMPARE(retracts, 1); // only the abort's
        QCOMPARE(int(rec.moves.size()), 4); // approach, lift, push, the abort's retract
    }

    void plainShaftIsNotTurned()
    {
        // Held up on the face with no side load to speak of: a plain shaft has no phase to find.
        Rig rig(errors(-1.2, 0, 0), false);
        learning::ExperienceBase base;
        assembly::LearnedStrategy strategy(rig.profile, base, 1);
        const auto rec = rig.controller->run(strategy, 0);
        for (const auto &m : rec.moves)
            QVERIFY2(!m.move.isRotation(), qPrintable(m.move.name()));
    }

    void noDownwardCommandAtTheFzThreshold()
    {
        // Teeth on teeth, and a strategy that keeps pushing down: once Fz is at the −30 N
        // threshold (§7.3.1) the PCD may be at the end of its axial float, where one more step
        // meets the hard stop and dislocates the springs. The controller refuses those commands.
        Rig rig(errors(0, 0, 8), true);
        struct Pusher : assembly::AssemblyStrategy
        {
            int left = 12;
            QString name() const override { return QStringLiteral("pusher"); }
            void beginAssembly(int) override { }
            void restarted() override { }
            std::optional<learning::Move> nextMove(const assembly::Observation &, TaskPhase) override
            {
                if (left-- <= 0)
                    return std::nullopt;
                return learning::Move(left % 2 ? MoveKind::InsertZ : MoveKind::GuardedInsert);
            }
            void moveDone(const assembly::Observation &, const learning::Move &,
                          const assembly::Observation &, MoveOutcome) override
            { }
        } pusher;
        const auto rec = rig.controller->run(pusher, 0);
        QVERIFY(!rec.success);
        QCOMPARE(rec.abortReason, assembly::AssemblyController::abortSearchExhausted());
        QVERIFY(!rig.cell->dislocated());
        bool atThreshold = false;
        double depthThere = 0.0;
        for (const auto &m : rec.moves) {
            if (m.outcome == MoveOutcome::Retracted)
                break;
            if (atThreshold) // refused: not one micrometre deeper
                QCOMPARE(m.commanded.z, depthThere);
            if (!atThreshold && m.wrench.fz() <= rig.profile.fz.lower) {
                atThreshold = true;
                depthThere = m.commanded.z;
            }
        }
        QVERIFY(atThreshold);
        QCOMPARE(rec.moves.back().outcome, MoveOutcome::Retracted);
    }

    void stopRetractsTheShaft_data()
    {
        QTest::addColumn<bool>("emergency");
        QTest::newRow("stop") << false;
        QTest::newRow("e-stop") << true;
    }
    void stopRetractsTheShaft()
    {
        QFETCH(bool, emergency);
        Rig rig(errors(0, 0, 8), true);
        device::CancelToken stop, eStop;
        rig.controller->setCancelTokens(&stop, &eStop);
        int moves = 0;
        rig.controller->setObserver({[&](const learning::MoveRecord &) {
                                         // Raise the stop while the assembly is in fine motion.
                                         if (++moves == 3)
                                             (emergency ? eStop : stop).cancel();
                                     },
                                     {}});
        assembly::FixedStrategy strategy(rig.profile);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY(!rec.success);
        if (emergency) {
            QCOMPARE(rec.abortReason, assembly::AssemblyController::abortEmergencyStop());
            // Nothing commanded after the e-stop: the last record is the move it interrupted.
            QCOMPARE(int(rec.moves.size()), 3);
            QVERIFY(rec.moves.back().outcome != MoveOutcome::Retracted);
        } else {
            QCOMPARE(rec.abortReason, assembly::AssemblyController::abortStopped());
            QCOMPARE(rec.moves.back().outcome, MoveOutcome::Retracted);
            QVERIFY(rig.cell->reportedPose().z >= 4.9e-3); // out of the hole
            QVERIFY(!rig.cell->wedged());
        }
    }

    void moveLimitAbortsSafely()
    {
        learning::TuningProfile p;
        p.termination.maxMoves = 5;
        Rig rig(errors(0, 0, 8), true, p);
        assembly::FixedStrategy strategy(rig.profile);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY(!rec.success);
        QCOMPARE(rec.abortReason, assembly::AssemblyController::abortMoveLimit());
        QCOMPARE(rec.moves.back().outcome, MoveOutcome::Retracted);
        QCOMPARE(int(rec.moves.size()), 6); // five moves and the retract
        QVERIFY(rig.cell->reportedPose().z >= 4.9e-3);
    }

    void linkFailureIsReported()
    {
        Rig rig(errors(0, 0, 0), true);
        rig.robot->close();
        assembly::FixedStrategy strategy(rig.profile);
        const auto rec = rig.controller->run(strategy, 0);
        QVERIFY(!rec.success);
        QVERIFY2(rec.abortReason.startsWith(assembly::AssemblyController::abortLink()),
                 qPrintable(rec.abortReason));
    }

    void rotationNeverPassesTheLimit()
    {
        // A phase no search within ±10° can fix (§6.6): the controller never turns further.
        Rig rig(errors(0, 0, 25), true);
        learning::ExperienceBase base;
        assembly::LearnedStrategy strategy(rig.profile, base, 1);
        const auto rec = rig.controller->run(strategy, 0);
        for (const auto &m : rec.moves)
            QVERIFY2(std::abs(m.commanded.theta)
                         <= rig.profile.rotation.limit + 2 * rig.profile.increments.theta + 1e-9,
                     qPrintable(QString::number(m.commanded.theta / kDeg)));
    }
};

QTEST_GUILESS_MAIN(TestAssemblyController)
#include "tst_assemblycontroller.moc"
