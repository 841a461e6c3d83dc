#pragma once

#include "calibration/Expected.h"
#include "calibration/SensorChain.h"
#include "calibration/Wrench.h"
#include "core/cell/Pose.h"
#include "core/cell/RawSample.h"
#include "core/cell/RobotLink.h"
#include "core/sim/ContactSolver.h"
#include "core/sim/PartErrorGenerator.h"
#include "core/sim/RobotProfile.h"
#include "core/sim/SimRandom.h"

#include <memory>
#include <optional>

namespace sc::core::sim {

/**
 * @brief Everything that defines a simulated cell; every field is editable (profiles).
 */
struct SimulatedCellConfig
{
    PartProfile part = PartProfile::spline();
    PcdProfile pcd;
    RobotProfile robot;
    PartErrorGenerator::Profile errors;
    calibration::SensorChain::Adc adc;
    /// Mass hanging below the sensor: PCD (0.45 lb, Table IV), gripper and shaft (assumption).
    double toolMassKg = 1.2;
    bool sensorNoise = true;
    double elementNoiseN = 0.12; ///< σ per element, Table IIA's absolute uncertainty
    double sampleIntervalS = 0.001;
    /// Chain used to make counts; empty: the thesis' version-2 sensor (ThesisSensor).
    std::optional<calibration::SensorChain> chain;
};

/**
 * @brief The shared physical state of the simulated cell: robot, PCD, parts and sensor.
 *
 * The robot and sensor links (SimulatedRobotLink, SimulatedSensorLink) are thin adapters on
 * one SimulatedCell, so both see the same physics. After every robot motion the quasi-static
 * pose is solved (ContactSolver); dislocation of the PCD and wedging are latched here (they
 * depend on history). Frames and signs: core/sim/FRAMES.md.
 */
class SimulatedCell
{
public:
    /// @brief Validates the whole configuration, naming the field at fault.
    static Expected<std::unique_ptr<SimulatedCell>> create(const SimulatedCellConfig &config);

    /// The configuration create() validated (a copy).
    const SimulatedCellConfig &config() const { return m_config; }
    /// The chain that turns wrenches into counts: config().chain, or the thesis' sensor when none.
    const calibration::SensorChain &chain() const { return m_chain; }
    /// The contact model of config().part and config().pcd.
    const ContactSolver &solver() const { return m_solver; }
    /// The generator loadPart() draws from (config().errors).
    const PartErrorGenerator &partErrorGenerator() const { return m_errors; }

    // Parts.
    /// @brief Puts the parts of assembly @p index in the cell (errors drawn from the seed). Clears
    /// a wedge; the PCD stays dislocated until resetPcd().
    void loadPart(std::uint64_t index);
    /// @brief Puts parts with explicit errors in the cell (probe, tests).
    void setPartErrors(const PartErrors &errors);
    /// True errors of the parts in the cell (the oracle's knowledge).
    const PartErrors &partErrors() const { return m_partErrors; }
    /// This robot's constant accuracy offset (Table XII), m: the tool is really there relative to
    /// where it is commanded (zero when the robot errors are off; the oracle's knowledge).
    double robotBiasX() const { return m_biasX; }
    /// The same offset along Y, m.
    double robotBiasY() const { return m_biasY; }
    /// Where the hole really is (base frame; theta = its spline phase).
    cell::Pose holeActual() const;

    // Robot.
    /// @brief Move to @p target (joint limits checked); returns the pose the controller reports.
    Expected<cell::Pose> moveTo(const cell::Pose &target);
    /// @brief A guarded move charged as one command (see RobotLink::guardedMoveTo).
    Expected<cell::GuardedMoveResult> guardedMoveTo(const cell::Pose &target, double stepM, double stepRad,
                                                    const cell::GuardPredicate &stop);
    /// @brief moveTo() the robot profile's home pose; one command.
    Expected<cell::Pose> home();
    /// @brief One command. Open, the shaft is released: no contact load reaches the sensor.
    void setGripperClosed(bool closed);
    /// @brief Whether the gripper holds the shaft (the last setGripperClosed()).
    bool gripperClosed() const { return m_gripperClosed; }
    /// The pose the controller reports (commanded, quantised to the resolution).
    cell::Pose reportedPose() const { return m_reported; }
    /// The pose the tool is really at (with repeatability and accuracy errors).
    cell::Pose actualPose() const { return m_actual; }
    /// Simulated time spent in commands, s (RobotProfile's move-time model), since construction.
    double elapsedSeconds() const { return m_clockS; }
    /// Robot commands so far (moves, guarded moves, gripper), since construction.
    int commandCount() const { return m_commands; }

    // PCD.
    /// @brief Latched when a load beyond the PCD's capacity unseats its springs (§4.3 item 7); cleared
    /// only by resetPcd().
    bool dislocated() const { return m_dislocated; }
    /// @brief Re-seats the PCD springs (the operator's reset after a dislocation).
    void resetPcd();
    /// @brief True while a wedge is latched at the depth it formed; released by lifting the shaft
    /// 0.2 mm above that depth, or by new parts.
    bool wedged() const { return m_latchDepth.has_value(); }

    // Sensor.
    /// The quasi-static solution at the current pose.
    const PoseSolution &solution() const { return m_solution; }
    /// Noise-free wrench the sensor feels (contact plus tool weight), sensor frame.
    calibration::Wrench trueWrench() const;
    /// @brief One DAQ sample: the true wrench through the inverse chain, with element noise and
    /// 16-bit quantisation; advances the sample counter and the sample clock.
    cell::RawSample sample();

private:
    SimulatedCell(const SimulatedCellConfig &config, ContactSolver solver, calibration::SensorChain chain,
                  PartErrorGenerator errors);
    /// The repeatability error of the next command (Table XII, 3σ), zero without robot errors.
    cell::Pose drawRepeatability();
    /// Moves the robot to @p commanded; the tool lands off it by the accuracy offset and m_error.
    void applyPose(const cell::Pose &commanded);
    void update();

    SimulatedCellConfig m_config;
    ContactSolver m_solver;
    calibration::SensorChain m_chain;
    PartErrorGenerator m_errors;
    SimRandom m_robotRng;
    SimRandom m_noiseRng;
    double m_biasX = 0.0, m_biasY = 0.0, m_biasZ = 0.0; ///< accuracy offset of this robot

    PartErrors m_partErrors;
    cell::Pose m_reported;
    cell::Pose m_actual;
    cell::Pose m_error {0.0, 0.0, 0.0, 0.0}; ///< repeatability error where the robot stands
    double m_motion[3] = {0.0, 0.0, -1.0};
    bool m_gripperClosed = true;
    bool m_dislocated = false;
    std::optional<double> m_latchDepth;
    PoseSolution m_solution;
    double m_clockS = 0.0;
    double m_sampleClockS = 0.0;
    std::uint32_t m_sequence = 0;
    int m_commands = 0;
};

} // namespace sc::core::sim
