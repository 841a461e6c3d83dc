#pragma once

#include "calibration/Units.h"
#include "core/learning/Move.h"
#include "core/learning/State.h"

#include <QString>

#include <array>
#include <cstdint>
#include <vector>

namespace sc::core::learning {

/// Robot resolution in X and Y: 0.00036 in (Table XII, Adept). No increment may be finer.
inline constexpr double kRobotResolution = calibration::units::inch(0.00036);

/**
 * @brief Region edges of one axis (§7.3.4, Fig. 6.5): the reading's magnitude is compared with
 * the edges of its sign. `negative[k-1]` and `positive[k-1]` are the lowest magnitudes of level
 * k (k = 1…5), in N (forces) or N·m (moments); a reading equal to an edge belongs to the upper
 * level. A reading past the last edge is level 5, however large (§7.3.5: a reading beyond the
 * range is rounded to the end of the range).
 */
struct AxisEdges
{
    std::array<double, kMaxLevel> negative {};
    std::array<double, kMaxLevel> positive {};
};

/// Lower and upper force threshold of one axis; beyond either, a corrective move (§6.5, §7.3.5).
struct ForceThreshold
{
    double lower = 0.0; ///< N, negative
    double upper = 0.0; ///< N, positive
};

/// Move increments (§7.3.1, §6.6), SI.
struct Increments
{
    double xy = calibration::units::mm(0.5); ///< X/Y: 0.5 mm, "keeping in view the PCD's resolution" (§7.3.1)
    double z = calibration::units::mm(0.4); ///< Z: 0.4 mm, "the smallest incremental move in Z" (§7.3.1)
    double theta = calibration::units::deg(1); ///< θ: ±1° (§6.6; ALGO1 `SEND(0,0,0,0,0,1)`, App. G)
};

/// The fixed rotation search (§5.6, §6.6, ALGO1 in App. G): steps one way up to the limit, back, then the
/// other way.
struct RotationSearch
{
    double step = calibration::units::deg(1); ///< ALGO1 rotates in 1° steps (App. G)
    double limit
        = calibration::units::deg(10); ///< "allowed to rotate 10 degrees in clockwise direction and then in
                                       ///< counter clockwise direction" (§6.6; ALGO1 LOOP < 10)
    bool positiveFirst = true; ///< clockwise first (§5.6, ALGO1), +θ here
};

/// Spiral search when the hole is missed, then a set move in Y (§5.6). The thesis gives no
/// spiral numbers; ours: one lateral increment between turns and along the path.
struct SpiralSearch
{
    double pitch = calibration::units::mm(0.5); ///< radial growth per turn = the X/Y increment (§7.3.1)
    /// Path length between probes. Our choice: two X/Y increments, 1 mm, under √2 × the 1.025 mm capture
    /// radius of the default spline (chamfers + half the clearance), so the square spiral's probe points
    /// cannot step over the hole.
    double arcStep = calibration::units::mm(1.0);
    double maxRadius = calibration::units::mm(2.0); ///< our choice: 4 turns of 0.5 mm
    double setMoveY
        = calibration::units::mm(5.0); ///< ALGO1 `SEND(0,5,0,…)` "move in y" after the search (App. G)
    int maxSetMoves = 2; ///< our choice: give up after two set moves
};

/// Termination and abort constants (§6.5, §5.6).
struct Termination
{
    /// "a limit was defined within the maximum Z error value in the vicinity of the bottom of the hole"
    /// (§6.5): the Z error after stepping is one Z increment, so the depth limit is one increment.
    double bottomTolerance = calibration::units::mm(0.4);
    /// Largest force of a one- or two-point contact. Our reading: 10 N, so that 3× it is the −30 N Fz
    /// threshold (§7.3.1).
    double pointContactForce = 10.0;
    /// "the force in Z reached a value of 3 times that of the maximum force … in one or two-point contact"
    /// (§6.5).
    double contactForceFactor = 3.0;
    /// dFz/dz at the bottom (§6.5, §5.6): the shaft then compresses the PCD's axial spring, 84 lb/in = 14.7
    /// N/mm (Table IV); we take 10 N/mm so that friction while sliding (far lower) is not mistaken for the
    /// bottom.
    double bottomSlope = 10.0 / calibration::units::mm(1.0); ///< N/m
    /// "retract the shaft and start the insertion from the beginning. If this condition occurs for the second
    /// time … the assembly task is aborted" (§5.6): one restart.
    int maxJamRestarts = 1;
    double retractDistance = calibration::units::mm(5.0); ///< ALGO1 `SEND(0,0,-5,…)` "retract z" (App. G)
    int maxMoves = 400; ///< our choice: ~4× the thesis' first assemblies (107 s at ~1 s a move, §7.3.10)
};

/// Random start moves while the experience base is empty (§6.5 "INITIALISE", §7.3.6).
struct StartMoveDistribution
{
    enum class Kind : std::uint8_t { Gaussian, Uniform };
    Kind kind = Kind::Gaussian; ///< "The random move was selected from a normal distribution" (§6.5; §7.1 f)
    /// Gaussian: standard deviation; uniform: half-width. Our choice: one X/Y increment and one θ increment.
    double lateralSpread = calibration::units::mm(0.5);
    double angularSpread = calibration::units::deg(1.0);
    std::uint64_t seed = 1;
};

/// The move that corrects a reading of each sign on each axis: "a corrective action in the opposite direction
/// to the position error" (§6.6). Fz compression is the exception: "If the force in Z is not zero, the
/// algorithm calls for rotation of the shaft … say in the clockwise direction" (§5.6). Depends on how the
/// sensor is mounted, hence editable. Geometry of the defaults: see TuningProfile's sign convention.
struct CorrectiveMoves
{
    std::array<Move, kAxes> forPositive {
        Move(MoveKind::MinusX), // Fx > 0: the tool pushes the part towards +X (chamfer at +X) → −X
        Move(MoveKind::MinusY), // Fy > 0 → −Y
        Move(MoveKind::InsertZ), // Fz > 0: tension, held while pulling up → back down
        Move(MoveKind::PlusY), // Mx > 0: resting on the hole face at −Y → +Y
        Move(MoveKind::MinusX), // My > 0: resting on the hole face at +X → −X
        Move(MoveKind::MinusTheta), // Mz > 0 → −θ
    };
    std::array<Move, kAxes> forNegative {
        Move(MoveKind::PlusX), // Fx < 0 → +X
        Move(MoveKind::PlusY), // Fy < 0 → +Y
        Move(MoveKind::PlusTheta), // Fz < 0: pressing on the face or on the teeth → rotate, clockwise first
                                   // (§5.6)
        Move(MoveKind::MinusY), // Mx < 0: resting on the face at +Y → −Y
        Move(MoveKind::PlusX), // My < 0: resting on the face at −X → +X
        Move(MoveKind::PlusTheta), // Mz < 0 → +θ
    };

    /// The move that corrects a reading on @p axis (0…5, Fx…Mz) of sign @p sign (0 counts as positive).
    const Move &forReading(int axis, int sign) const
    {
        return sign >= 0 ? forPositive[static_cast<std::size_t>(axis)]
                         : forNegative[static_cast<std::size_t>(axis)];
    }
};

/**
 * @brief Every setting of the assembly and learning algorithm (DESIGN.md: "a named, saved,
 * versioned profile"). SI units. The default-constructed profile is the thesis' (each value
 * cites its source; "our choice" where the thesis is silent).
 *
 * Sign convention: a reading is the load the tool exerts on the part, so pressing down on the
 * hole face reads Fz < 0 — which is why the compressive threshold is −30 N and the tensile one
 * +10 N (§7.3.1).
 */
struct TuningProfile
{
    QString name = QStringLiteral("thesis-default");
    int version = 1;
    QString description = QStringLiteral("The thesis' settings (Jaura, Ch. 6 and §7.3)");

    /// Fig. 6.5 is not legible in our copy; §6.7 gives three readings: Fz = −10 N → level 2, Fz = +8 N → 0,
    /// Mz = −0.15 N·m → 4. Fz compression in 5 N regions (§7.3.1 range 0…−30 N in 6 regions) gives the first,
    /// tension regions starting at the +10 N threshold give the second, Mz regions of 0.035 N·m the third.
    /// Fx/Fy: 6 regions with level 5 at the ±10 N threshold (§7.3.1), 2 N apart above 4 N. Mx/My: our choice,
    /// 0.1 N·m apart (the Fx/Fy edges at a 50 mm lever) above 0.2 N·m. The first edge of each (1 N, 0.05 N·m)
    /// is lower, our reading: a shaft resting on the hole's face at the approach's 10 N stop reads about
    /// 0.1 N·m about the axis across its offset (10 N at the 10 mm rim) and a tooth chamfer 1–2 N sideways,
    /// so level 1 says which way the hole is; the simulated noise (Table IIA; about 0.1 N and 0.007 N·m RMS)
    /// stays well below both.
    std::array<AxisEdges, kAxes> edges {
        AxisEdges {{1.0, 4.0, 6.0, 8.0, 10.0}, {1.0, 4.0, 6.0, 8.0, 10.0}}, // Fx, N
        AxisEdges {{1.0, 4.0, 6.0, 8.0, 10.0}, {1.0, 4.0, 6.0, 8.0, 10.0}}, // Fy, N
        AxisEdges {{5.0, 10.0, 15.0, 20.0, 25.0}, {10.0, 20.0, 30.0, 40.0, 50.0}}, // Fz, N
        AxisEdges {{0.05, 0.2, 0.3, 0.4, 0.5}, {0.05, 0.2, 0.3, 0.4, 0.5}}, // Mx, N·m
        AxisEdges {{0.05, 0.2, 0.3, 0.4, 0.5}, {0.05, 0.2, 0.3, 0.4, 0.5}}, // My, N·m
        AxisEdges {{0.035, 0.07, 0.105, 0.14, 0.175}, {0.035, 0.07, 0.105, 0.14, 0.175}}, // Mz, N·m
    };

    /// w(level), level 0…5: "An arbitrary range of 0.5 to 1.0 … The highest value of the weight is assigned
    /// to the lowest discretised value" (§6.7); our choice: linear.
    std::array<double, kMaxLevel + 1> weights {1.0, 0.9, 0.8, 0.7, 0.6, 0.5};

    ForceThreshold fx {-10.0, 10.0}; ///< "Force thresholds in X and Y were set at ±10 N" (§7.3.1)
    ForceThreshold fy {-10.0, 10.0};
    ForceThreshold fz {-30.0, 10.0}; ///< "set to −30 Newtons and +10 N in Z" (§7.3.1)

    Increments increments;
    RotationSearch rotation;
    SpiralSearch spiral;
    Termination termination;
    StartMoveDistribution startMoves;
    CorrectiveMoves corrective;

    /// Sizes of the corrective-move search tree (Fig. 6.4 "which size"), in increments, tried in this order.
    std::vector<int> searchSizes {1, 2};

    /// "The initial 15 assembly runs were not used to evaluate the GI_S" (§7.3.2).
    int gradingExcludeFirst = 15;

    /// The threshold of @p forceAxis: 0 Fx, 1 Fy, anything else Fz.
    const ForceThreshold &threshold(int forceAxis) const
    {
        return forceAxis == 0 ? fx : forceAxis == 1 ? fy : fz;
    }
};

} // namespace sc::core::learning
