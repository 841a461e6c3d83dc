// SafeRetract after a link failure: a robot silent for a few calls and then back gets the shaft
// retracted to the approach height and the move recorded, a move that fails as it comes back
// is tried again; a robot that never answers is given
// up on within the bound; an e-stop ends the wait at once, also during the pause between two
// tries; an assembly that ended otherwise, or retracted already, is left alone.
#include "core/assembly/AssemblyController.h"
#include "core/assembly/ForceReader.h"
#include "core/cell/RobotLink.h"
#include "core/device/CancelToken.h"
#include "core/session/SafeRetract.h"
#include "core/sim/ThesisSensor.h"

#include <QTest>

#include <functional>

using namespace sc;
using core::learning::MoveOutcome;

namespace {

/// A controller that fails its first @p silentCalls calls (a stall), then answers.
class FlakyRobot : public core::cell::RobotLink
{
public:
    explicit FlakyRobot(int silentCalls)
        : m_silent(silentCalls)
    { }
    QString description() const override { return QStringLiteral("flaky"); }
    calibration::Expected<void> open() override { return {}; }
    void close() override { }
    bool isOpen() const override { return true; }
    calibration::Expected<core::cell::Pose> where() override
    {
        ++m_wheres;
        if (m_onWhere)
            m_onWhere();
        if (m_silent < 0 || m_calls++ < m_silent)
            return calibration::makeError(QStringLiteral("no answer to 'where' within 1000 ms"));
        return m_pose;
    }
    calibration::Expected<core::cell::Pose> moveTo(const core::cell::Pose &target) override
    {
        ++m_moves;
        if (m_failMoves-- > 0) // the rest of a burst of owed answers read as the move's answer
            return calibration::makeError(QStringLiteral("garbage in the answer to 'where'"));
        m_pose = target;
        return m_pose;
    }
    calibration::Expected<void> setGripperClosed(bool) override { return {}; }
    calibration::Expected<core::cell::Pose> home() override { return m_pose; }
    double elapsedSeconds() const override { return 0.0; }

    core::cell::Pose m_pose {0.4, 0.0, -0.010, 0.0}; ///< 10 mm into the hole
    int m_moves = 0;
    int m_failMoves = 0; ///< moves that fail before one goes through
    int m_wheres = 0; ///< every 'where' asked, answered or not
    std::function<void()> m_onWhere; ///< called at every 'where' (an e-stop raised mid-try)

private:
    int m_silent; ///< < 0: never answers
    int m_calls = 0;
};

class QuietSensor : public core::cell::SensorLink
{
public:
    QString description() const override { return QStringLiteral("quiet"); }
    calibration::Expected<void> open() override { return {}; }
    void close() override { }
    bool isOpen() const override { return true; }
    calibration::Expected<core::cell::RawSample> read() override { return core::cell::RawSample {}; }
    core::cell::SensorLinkStats stats() const override { return {}; }
};

core::learning::AssemblyRecord failedOnTheLink()
{
    core::learning::AssemblyRecord rec;
    rec.abortReason = core::assembly::AssemblyController::abortLink() + QStringLiteral(": no answer");
    core::learning::MoveRecord m;
    m.move = core::learning::Move(core::learning::MoveKind::InsertZ);
    m.outcome = MoveOutcome::Succeeded;
    rec.moves.push_back(m);
    return rec;
}

} // namespace

class TstSafeRetract : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void retractsOnceTheRobotAnswers()
    {
        FlakyRobot robot(3);
        QuietSensor sensor;
        core::assembly::ForceReader forces(sensor, *core::sim::ThesisSensor::chain());
        core::learning::AssemblyRecord rec = failedOnTheLink();
        const core::assembly::AssemblyGeometry geometry;
        QVERIFY(core::session::SafeRetract::needed(rec));
        QVERIFY(core::session::SafeRetract::afterLinkFailure(rec, robot, forces, {}, geometry));
        QVERIFY(!core::session::SafeRetract::needed(rec));
        QCOMPARE(rec.moves.size(), std::size_t(2));
        QCOMPARE(rec.moves.back().outcome, MoveOutcome::Retracted);
        QCOMPARE(rec.moves.back().index, 1);
        QCOMPARE(rec.moves.back().commanded.z, geometry.hole.z + geometry.approachHeightM);
        QCOMPARE(robot.m_pose.z, geometry.hole.z + geometry.approachHeightM);
        QVERIFY(rec.abortReason.startsWith(core::assembly::AssemblyController::abortLink()));
    }

    void retriesAMoveThatFailsAsTheRobotComesBack()
    {
        FlakyRobot robot(2);
        robot.m_failMoves = 2;
        QuietSensor sensor;
        core::assembly::ForceReader forces(sensor, *core::sim::ThesisSensor::chain());
        core::learning::AssemblyRecord rec = failedOnTheLink();
        const core::assembly::AssemblyGeometry geometry;
        QVERIFY(core::session::SafeRetract::afterLinkFailure(rec, robot, forces, {}, geometry));
        QCOMPARE(robot.m_moves, 3);
        QCOMPARE(rec.moves.size(), std::size_t(2)); // one retract recorded, not one per try
        QCOMPARE(rec.moves.back().outcome, MoveOutcome::Retracted);
        QCOMPARE(robot.m_pose.z, geometry.hole.z + geometry.approachHeightM);
    }

    void givesUpOnADeadRobotWithinTheBound()
    {
        FlakyRobot robot(-1);
        QuietSensor sensor;
        core::assembly::ForceReader forces(sensor, *core::sim::ThesisSensor::chain());
        core::learning::AssemblyRecord rec = failedOnTheLink();
        const int waitMs = 200;
        QVERIFY(!core::session::SafeRetract::afterLinkFailure(rec, robot, forces, {}, {}, waitMs));
        // It asked, and it paused between tries that failed at once (a closed port): each try
        // asks twice at most and takes kRetryMs at least, so the bound caps the tries.
        QVERIFY(robot.m_wheres >= 1);
        QVERIFY(robot.m_wheres <= 2 * (waitMs / core::session::SafeRetract::kRetryMs + 1));
        QCOMPARE(rec.moves.size(), std::size_t(1));
        QCOMPARE(robot.m_moves, 0);
        // The record says so (JSON, database), not only the caller's message.
        QVERIFY2(rec.abortReason.endsWith(core::session::SafeRetract::notRetractedNote()),
                 qPrintable(rec.abortReason));
        QVERIFY(rec.abortReason.contains(QStringLiteral("make the cell safe by hand")));
    }

    void eStopBeforeTheWaitTriesNothing()
    {
        FlakyRobot robot(-1);
        QuietSensor sensor;
        core::assembly::ForceReader forces(sensor, *core::sim::ThesisSensor::chain());
        core::learning::AssemblyRecord rec = failedOnTheLink();
        core::device::CancelToken eStop;
        eStop.cancel();
        QVERIFY(!core::session::SafeRetract::afterLinkFailure(rec, robot, forces, {}, {},
                                                              core::session::SafeRetract::kWaitMs, &eStop));
        QCOMPARE(robot.m_wheres, 0);
        QCOMPARE(robot.m_moves, 0);
        QVERIFY(rec.abortReason.endsWith(core::session::SafeRetract::notRetractedNote()));
    }

    void eStopDuringTheRetryPauseEndsTheWait()
    {
        // A dead robot, and the e-stop raised during the first try: the pause after that try
        // waits on the token, which is set, so it returns cancelled and no second try is made,
        // although the wait has an hour left. (That a wait on a cancelled token returns without
        // waiting is tst_canceltoken's, on waitFor()'s return value.)
        constexpr int kHourMs = 3600 * 1000;
        FlakyRobot robot(-1);
        QuietSensor sensor;
        core::assembly::ForceReader forces(sensor, *core::sim::ThesisSensor::chain());
        core::learning::AssemblyRecord rec = failedOnTheLink();
        core::device::CancelToken eStop;
        robot.m_onWhere = [&eStop] { eStop.cancel(); };
        QVERIFY(!core::session::SafeRetract::afterLinkFailure(rec, robot, forces, {}, {}, kHourMs, &eStop));
        QCOMPARE(robot.m_wheres, 1); // one try: 'where' failed, so it was not asked twice
        QCOMPARE(robot.m_moves, 0);
        QCOMPARE(rec.moves.size(), std::size_t(1));
        QVERIFY2(rec.abortReason.endsWith(core::session::SafeRetract::notRetractedNote()),
                 qPrintable(rec.abortReason));
    }

    void leavesOtherEndingsAlone_data()
    {
        QTest::addColumn<QString>("reason");
        QTest::addColumn<bool>("retracted");
        QTest::newRow("force limit") << QStringLiteral("force limit") << false;
        QTest::newRow("link failure, retracted already")
            << core::assembly::AssemblyController::abortLink() << true;
    }

    void leavesOtherEndingsAlone()
    {
        QFETCH(QString, reason);
        QFETCH(bool, retracted);
        FlakyRobot robot(0);
        QuietSensor sensor;
        core::assembly::ForceReader forces(sensor, *core::sim::ThesisSensor::chain());
        core::learning::AssemblyRecord rec = failedOnTheLink();
        rec.abortReason = reason;
        if (retracted)
            rec.moves.back().outcome = MoveOutcome::Retracted;
        QVERIFY(core::session::SafeRetract::afterLinkFailure(rec, robot, forces, {}, {}));
        QCOMPARE(rec.moves.size(), std::size_t(1));
        QCOMPARE(robot.m_moves, 0);
        QCOMPARE(rec.abortReason, reason); // nothing appended to an ending it leaves alone
    }
};

QTEST_GUILESS_MAIN(TstSafeRetract)
#include "tst_saferetract.moc"
