#include "core/sim/SimulatedCell.h"

#include "calibration/Units.h"
#include "core/sim/ThesisSensor.h"

#include <cmath>

namespace sc::core::sim {

namespace {

double quantise(double v, double step)
{
    return step > 0.0 ? std::nearbyint(v / step) * step : v;
}

/// Steel shaft below the gripper (density 7850 kg/m³): the part of the tool weight that leaves
/// with the shaft when the gripper opens.
double shaftMassKg(const PartProfile &p)
{
    return 7850.0 * calibration::units::kPi * p.shaftRadiusM() * p.shaftRadiusM() * p.shaftLengthM;
}

/// How far the tip may be withdrawn above a wedge before the wedge lets go, m.
constexpr double kWedgeRelease = 0.2e-3;

} // namespace

Expected<std::unique_ptr<SimulatedCell>> SimulatedCell::create(const SimulatedCellConfig &config)
{
    auto solver = ContactSolver::create(config.part, config.pcd);
    if (!solver)
        return solver.error();
    if (auto ok = config.robot.validate(); !ok)
        return ok.error();
    auto errors = PartErrorGenerator::create(config.errors);
    if (!errors)
        return errors.error();
    if (!(std::isfinite(config.toolMassKg) && config.toolMassKg > shaftMassKg(config.part)
          && config.toolMassKg < 20.0))
        return calibration::makeError(QStringLiteral("must exceed the shaft's own mass and be below 20 kg"),
                                      {}, 0, QStringLiteral("tool_mass"));
    if (!(std::isfinite(config.elementNoiseN) && config.elementNoiseN >= 0.0 && config.elementNoiseN < 100.0))
        return calibration::makeError(QStringLiteral("must be a finite number of newtons in [0, 100)"), {}, 0,
                                      QStringLiteral("element_noise"));
    if (!(std::isfinite(config.sampleIntervalS) && config.sampleIntervalS > 0.0))
        return calibration::makeError(QStringLiteral("must be a positive number of seconds"), {}, 0,
                                      QStringLiteral("sample_interval"));
    calibration::Expected<calibration::SensorChain> chain = config.chain
        ? calibration::Expected<calibration::SensorChain>(*config.chain)
        : ThesisSensor::chain(config.adc);
    if (!chain)
        return chain.error();
    return std::unique_ptr<SimulatedCell>(new SimulatedCell(config, *solver, *chain, *errors));
}

SimulatedCell::SimulatedCell(const SimulatedCellConfig &config, ContactSolver solver,
                             calibration::SensorChain chain, PartErrorGenerator errors)
    : m_config(config)
    , m_solver(std::move(solver))
    , m_chain(std::move(chain))
    , m_errors(std::move(errors))
    , m_robotRng(SimRandom::derived(config.errors.seed, 0xA11CE))
    , m_noiseRng(SimRandom::derived(config.errors.seed, 0x5E450))
{
    if (config.robot.errorsEnabled) {
        // Table XII accuracy: a constant offset of this robot, within ±accuracy per axis.
        m_biasX = m_robotRng.uniform(-config.robot.accuracyM, config.robot.accuracyM);
        m_biasY = m_robotRng.uniform(-config.robot.accuracyM, config.robot.accuracyM);
        m_biasZ = m_robotRng.uniform(-config.robot.accuracyM, config.robot.accuracyM);
    }
    m_partErrors = m_errors.errorsFor(0);
    m_error = drawRepeatability();
    applyPose(config.robot.homePose);
}

void SimulatedCell::loadPart(std::uint64_t index)
{
    setPartErrors(m_errors.errorsFor(index));
}

void SimulatedCell::setPartErrors(const PartErrors &errors)
{
    m_partErrors = errors;
    m_latchDepth.reset();
    update();
}

cell::Pose SimulatedCell::holeActual() const
{
    return {m_config.robot.holeX + m_partErrors.dx, m_config.robot.holeY + m_partErrors.dy, 0.0,
            m_partErrors.phase};
}

Expected<cell::Pose> SimulatedCell::moveTo(const cell::Pose &target)
{
    if (auto ok = m_config.robot.checkLimits(target); !ok)
        return ok.error();
    ++m_commands;
    m_clockS += m_config.robot.secondsPerMove;
    m_error = drawRepeatability();
    applyPose(target);
    return m_reported;
}

Expected<cell::GuardedMoveResult> SimulatedCell::guardedMoveTo(const cell::Pose &target, double stepM,
                                                               double stepRad,
                                                               const cell::GuardPredicate &stop)
{
    if (!(stepM > 0.0) || !(stepRad > 0.0))
        return calibration::makeError(QStringLiteral("guarded move: step sizes must be positive"));
    if (auto ok = m_config.robot.checkLimits(target); !ok)
        return ok.error();
    ++m_commands;
    m_clockS += m_config.robot.secondsPerMove;
    const cell::Pose a = m_reported;
    const double n = std::max({std::hypot(target.x - a.x, target.y - a.y, target.z - a.z) / stepM,
                               std::abs(target.theta - a.theta) / stepRad, 1.0});
    const int steps = static_cast<int>(std::ceil(n - 1e-9));
    cell::GuardedMoveResult result;
    result.reached = a;
    // One command, one repeatability error: the path runs from where the last command left the
    // robot's error to this command's, not through a fresh error at every sensor step.
    const cell::Pose from = m_error;
    const cell::Pose to = drawRepeatability();
    for (int k = 1; k <= steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        m_error = {from.x + t * (to.x - from.x), from.y + t * (to.y - from.y), from.z + t * (to.z - from.z),
                   from.theta + t * (to.theta - from.theta)};
        applyPose({a.x + t * (target.x - a.x), a.y + t * (target.y - a.y), a.z + t * (target.z - a.z),
                   a.theta + t * (target.theta - a.theta)});
        m_clockS += m_config.robot.secondsPerGuardedStep;
        result.reached = m_reported;
        result.steps = k;
        if (stop && stop(m_reported)) {
            result.stopped = true;
            break;
        }
    }
    return result;
}

Expected<cell::Pose> SimulatedCell::home()
{
    return moveTo(m_config.robot.homePose);
}

void SimulatedCell::setGripperClosed(bool closed)
{
    ++m_commands;
    m_clockS += m_config.robot.secondsPerMove;
    m_gripperClosed = closed;
    update();
}

void SimulatedCell::resetPcd()
{
    m_dislocated = false;
    update();
}

cell::Pose SimulatedCell::drawRepeatability()
{
    const RobotProfile &r = m_config.robot;
    if (!r.errorsEnabled)
        return {0.0, 0.0, 0.0, 0.0};
    // Table XII repeatability taken as 3σ of a per-move error.
    cell::Pose e;
    e.x = r.repeatabilityM / 3.0 * m_robotRng.gaussian();
    e.y = r.repeatabilityM / 3.0 * m_robotRng.gaussian();
    e.z = r.repeatabilityM / 3.0 * m_robotRng.gaussian();
    e.theta = r.thetaRepeatabilityRad / 3.0 * m_robotRng.gaussian();
    return e;
}

void SimulatedCell::applyPose(const cell::Pose &commanded)
{
    const RobotProfile &r = m_config.robot;
    const cell::Pose previous = m_reported;
    m_reported = {quantise(commanded.x, r.resolutionM), quantise(commanded.y, r.resolutionM),
                  quantise(commanded.z, r.resolutionM), quantise(commanded.theta, r.thetaResolutionRad)};
    cell::Pose actual = m_reported;
    if (r.errorsEnabled) {
        actual.x += m_biasX + m_error.x;
        actual.y += m_biasY + m_error.y;
        actual.z += m_biasZ + m_error.z;
        actual.theta += m_error.theta;
    }
    // Friction follows the direction of the commanded motion (not of the repeatability jitter);
    // a pure rotation keeps the last direction.
    const double d[3] = {m_reported.x - previous.x, m_reported.y - previous.y, m_reported.z - previous.z};
    const double len = std::hypot(d[0], d[1], d[2]);
    if (len > 1e-9)
        for (int i = 0; i < 3; ++i)
            m_motion[i] = d[i] / len;
    m_actual = actual;
    update();
}

void SimulatedCell::update()
{
    if (!m_gripperClosed) {
        m_solution = PoseSolution {};
        return;
    }
    const cell::Pose hole = holeActual();
    PoseQuery q;
    q.offsetX = m_actual.x - hole.x;
    q.offsetY = m_actual.y - hole.y;
    q.depth = -m_actual.z;
    q.tiltX = m_partErrors.tiltX;
    q.tiltY = m_partErrors.tiltY;
    q.phase = m_actual.theta - hole.theta;
    q.motionX = m_motion[0];
    q.motionY = m_motion[1];
    q.motionZ = m_motion[2];
    q.sensorYaw = m_actual.theta;
    if (m_latchDepth && q.depth < *m_latchDepth - kWedgeRelease)
        m_latchDepth.reset();
    if (m_latchDepth)
        q.latchDepth = *m_latchDepth;
    q.dislocated = m_dislocated;
    q.warm = &m_solution; // consecutive poses are close: start from the last equilibrium
    m_solver.solve(q, m_solution);
    if (!m_dislocated && m_solution.overCapacity) {
        // §4.3 item 7: the springs leave their seats; the load on the sensor drops at once.
        m_dislocated = true;
        q.dislocated = true;
        m_solver.solve(q, m_solution);
    }
    if (!m_latchDepth && m_solution.wedgeCondition) {
        m_latchDepth = m_solution.tipDepthM;
        q.latchDepth = *m_latchDepth;
        m_solver.solve(q, m_solution);
    }
}

calibration::Wrench SimulatedCell::trueWrench() const
{
    calibration::Wrench w = m_solution.wrench;
    const double mass
        = m_gripperClosed ? m_config.toolMassKg : m_config.toolMassKg - shaftMassKg(m_config.part);
    w.v[2] += mass * calibration::units::kStandardGravity; // the sensor holds the tool up
    return w;
}

cell::RawSample SimulatedCell::sample()
{
    calibration::SensorChain::ElementValues noise {};
    if (m_config.sensorNoise && m_config.elementNoiseN > 0.0)
        for (double &n : noise)
            n = m_config.elementNoiseN * m_noiseRng.polarGaussian();
    cell::RawSample s;
    s.counts = m_chain.countsFromWrench(trueWrench(), &noise);
    s.sequence = m_sequence++;
    m_sampleClockS = std::max(m_sampleClockS + m_config.sampleIntervalS, m_clockS);
    s.hostTimeNs = static_cast<std::int64_t>(std::llround(m_sampleClockS * 1e9));
    return s;
}

} // namespace sc::core::sim
