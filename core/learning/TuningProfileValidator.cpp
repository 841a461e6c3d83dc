#include "core/learning/TuningProfileValidator.h"

#include "calibration/Expected.h"
#include "core/learning/PcdCapacity.h"

#include <algorithm>
#include <cmath>

namespace sc::core::learning {

using calibration::Error;
using calibration::makeError;
namespace units = calibration::units;

namespace {

QString axisName(std::size_t axis)
{
    return QString::fromLatin1(calibration::Wrench::kAxisNames[axis]);
}

QString num(double v)
{
    return QString::number(v, 'g', 6);
}

// Upper bounds: each says where it comes from at its use.
constexpr double kMaxEdgeN = 1000.0;
constexpr double kMaxEdgeNm = 100.0;
constexpr double kMaxLateralStepM = 0.1 * PcdCapacity::kInM;
constexpr double kMaxAxialStepM = 5.0e-3;
constexpr double kMaxTurnRad = 10.0 * units::kRadPerDeg;
constexpr double kMaxRetractM = 100.0e-3;
constexpr double kMaxSpiralRadiusM = 5.0e-3;
constexpr int kMaxJamRestarts = 10;
constexpr int kMaxMoves = 10000;
constexpr int kMaxSetMoves = 20;

class Checker
{
public:
    std::vector<Error> errors;

    void fail(const QString &field, const QString &message)
    {
        errors.push_back(makeError(message, {}, 0, field));
    }

    /// @p value (SI) must be finite and ≥ @p minimum (SI); shown in the file's unit via @p toFile.
    void atLeast(const QString &field, double value, double minimum, double toFile, const QString &unit,
                 const QString &why)
    {
        if (!std::isfinite(value))
            fail(field, QStringLiteral("must be a finite number"));
        else if (value < minimum)
            fail(field,
                 QStringLiteral("%1 %2 is below %3 %2 (%4)")
                     .arg(num(value * toFile), unit, num(minimum * toFile), why));
    }
    /// @p value (SI, finite) must not exceed @p maximum (SI).
    void atMost(const QString &field, double value, double maximum, double toFile, const QString &unit,
                const QString &why)
    {
        if (std::isfinite(value) && value > maximum)
            fail(field,
                 QStringLiteral("%1 %2 is above %3 %2 (%4)")
                     .arg(num(value * toFile), unit, num(maximum * toFile), why));
    }
    void atMostCount(const QString &field, int value, int maximum, const QString &why)
    {
        if (value > maximum)
            fail(field, QStringLiteral("%1 is above %2 (%3)").arg(value).arg(maximum).arg(why));
    }
    void positive(const QString &field, double value, double toFile, const QString &unit)
    {
        if (!std::isfinite(value))
            fail(field, QStringLiteral("must be a finite number"));
        else if (value <= 0.0)
            fail(field, QStringLiteral("%1 %2 must be greater than 0").arg(num(value * toFile), unit));
    }
};

} // namespace

std::vector<Error> TuningProfileValidator::validate(const TuningProfile &p,
                                                    const std::optional<calibration::Wrench> &sensorRange)
{
    Checker c;
    const double toMm = 1.0 / units::kMetrePerMm;
    const double toDeg = 1.0 / units::kRadPerDeg;
    const QString mm = QStringLiteral("mm");
    const QString deg = QStringLiteral("deg");
    const QString resolution = QStringLiteral("the robot's resolution, 0.00036 in = 0.009144 mm, Table XII");

    if (p.name.trimmed().isEmpty())
        c.fail(QStringLiteral("name"), QStringLiteral("must not be empty"));
    else if (p.name.contains(QLatin1Char('@')))
        c.fail(QStringLiteral("name"),
               QStringLiteral("'%1' contains '@', which separates a name from its version (NAME@VERSION): "
                              "the profile could not be named again")
                   .arg(p.name));
    else if (std::any_of(p.name.begin(), p.name.end(),
                         [](QChar ch) { return ch.category() == QChar::Other_Control; }))
        c.fail(QStringLiteral("name"), QStringLiteral("must not contain control characters"));
    if (p.version < 1)
        c.fail(QStringLiteral("version"), QStringLiteral("must be 1 or more (got %1)").arg(p.version));

    // Region edges (§7.3.4): positive, strictly increasing, inside the sensor's range.
    for (std::size_t a = 0; a < kAxes; ++a) {
        const QString unit = a < 3 ? QStringLiteral("N") : QStringLiteral("N·m");
        for (const bool negative : {true, false}) {
            const auto &e = negative ? p.edges[a].negative : p.edges[a].positive;
            const QString base
                = QStringLiteral("edges.%1.%2")
                      .arg(axisName(a), negative ? QStringLiteral("negative") : QStringLiteral("positive"));
            for (std::size_t k = 0; k < e.size(); ++k) {
                const QString field = QStringLiteral("%1[%2]").arg(base).arg(k);
                if (!std::isfinite(e[k])) {
                    c.fail(field, QStringLiteral("must be a finite number"));
                } else if (k == 0 && e[k] <= 0.0) {
                    c.fail(field,
                           QStringLiteral("%1 %2: the first edge must be greater than 0 (level 0 holds "
                                          "the zero reading)")
                               .arg(num(e[k]), unit));
                } else if (k > 0 && std::isfinite(e[k - 1]) && e[k] <= e[k - 1]) {
                    c.fail(field,
                           QStringLiteral("edges must be strictly increasing: %1 %2 does not exceed the "
                                          "previous edge %3 %2")
                               .arg(num(e[k]), unit, num(e[k - 1])));
                }
            }
            // Without the sensor's range, still nothing the cell can take: the PCD dislocates long
            // before (Table IV: 374 N, 2.0 N·m).
            const double ceiling = a < 3 ? kMaxEdgeN : kMaxEdgeNm;
            if (std::isfinite(e.back()) && e.back() > ceiling)
                c.fail(QStringLiteral("%1[4]").arg(base),
                       QStringLiteral("%1 %2 is beyond any reading the cell can take (%3 %2 at most)")
                           .arg(num(e.back()), unit, num(ceiling)));
            else if (sensorRange && std::isfinite(e.back()) && e.back() > std::fabs((*sensorRange)[a]))
                c.fail(QStringLiteral("%1[4]").arg(base),
                       QStringLiteral("%1 %2 lies outside the sensor's range (±%3 %2)")
                           .arg(num(e.back()), unit, num(std::fabs((*sensorRange)[a]))));
        }
    }

    // Weights (§6.7): 0.5…1.0, highest for level 0, and E must still grow with the level.
    for (std::size_t l = 0; l < p.weights.size(); ++l) {
        const QString field = QStringLiteral("weights[%1]").arg(l);
        const double w = p.weights[l];
        if (!std::isfinite(w) || w < 0.5 || w > 1.0) {
            c.fail(field, QStringLiteral("%1 is outside 0.5…1.0 (§6.7)").arg(num(w)));
        } else if (l > 0 && std::isfinite(p.weights[l - 1]) && w > p.weights[l - 1]) {
            c.fail(field,
                   QStringLiteral("%1 exceeds the weight of level %2 (%3): the highest weight belongs to "
                                  "the lowest level (§6.7)")
                       .arg(num(w))
                       .arg(l - 1)
                       .arg(num(p.weights[l - 1])));
        } else if (l > 0 && w * double(l * l) <= p.weights[l - 1] * double((l - 1) * (l - 1))) {
            c.fail(field,
                   QStringLiteral("%1 makes level %2 weigh no more than level %3 in E (w·l² = %4 ≤ %5); "
                                  "E would reward a higher force")
                       .arg(num(w))
                       .arg(l)
                       .arg(l - 1)
                       .arg(num(w * double(l * l)))
                       .arg(num(p.weights[l - 1] * double((l - 1) * (l - 1)))));
        }
    }

    // Thresholds (§7.3.1): lower < 0 < upper.
    for (int a = 0; a < 3; ++a) {
        const ForceThreshold &t = p.threshold(a);
        const QString base = QStringLiteral("thresholds_N.%1").arg(axisName(static_cast<std::size_t>(a)));
        if (!std::isfinite(t.lower) || !std::isfinite(t.upper)) {
            c.fail(base, QStringLiteral("thresholds must be finite numbers"));
        } else if (t.lower >= t.upper) {
            c.fail(base + QStringLiteral(".lower"),
                   QStringLiteral("the lower threshold %1 N must be below the upper "
                                  "threshold %2 N")
                       .arg(num(t.lower), num(t.upper)));
        } else {
            // A guarded move stops at the threshold: beyond the PCD's capacity it would press
            // until the springs dislocate (the controller's own limit aborts the assembly then).
            const double lowest = a < 2 ? -PcdCapacity::kLateralN : -PcdCapacity::kCompressionN;
            const double highest = a < 2 ? PcdCapacity::kLateralN : PcdCapacity::kTensionN;
            const QString table = a < 2 ? QStringLiteral("the PCD's lateral capacity, 4 lb, Table IV")
                                        : QStringLiteral("the PCD's compression capacity, 84 lb, Table IV");
            if (t.lower < lowest)
                c.fail(base + QStringLiteral(".lower"),
                       QStringLiteral("%1 N is beyond %2 N (%3)").arg(num(t.lower), num(lowest), table));
            if (t.upper > highest)
                c.fail(
                    base + QStringLiteral(".upper"),
                    QStringLiteral("%1 N is beyond %2 N (%3)")
                        .arg(num(t.upper), num(highest),
                             a < 2 ? table : QStringLiteral("the PCD's tension capacity, 56 lb, Table IV")));
            if (t.lower >= 0.0)
                c.fail(
                    base + QStringLiteral(".lower"),
                    QStringLiteral("%1 N must be below 0 (a free shaft would exceed it)").arg(num(t.lower)));
            if (t.upper <= 0.0)
                c.fail(
                    base + QStringLiteral(".upper"),
                    QStringLiteral("%1 N must be above 0 (a free shaft would exceed it)").arg(num(t.upper)));
        }
    }

    // Increments (§7.3.1) no finer than the robot (Table XII).
    c.atLeast(QStringLiteral("increments.xy_mm"), p.increments.xy, kRobotResolution, toMm, mm, resolution);
    c.atLeast(QStringLiteral("increments.z_mm"), p.increments.z, kRobotResolution, toMm, mm, resolution);
    c.positive(QStringLiteral("increments.theta_deg"), p.increments.theta, toDeg, deg);
    // And no coarser than the compliance takes: a lateral step beyond the PCD's lateral range
    // (0.1 in, Table IV) drags the shaft against its stops; a Z step beyond the approach height
    // (5 mm, App. G) jumps the contact; a turn beyond the phase search's reach makes no sense.
    const QString lateralRange = QStringLiteral("the PCD's lateral range, 0.1 in, Table IV");
    c.atMost(QStringLiteral("increments.xy_mm"), p.increments.xy, kMaxLateralStepM, toMm, mm, lateralRange);
    c.atMost(QStringLiteral("increments.z_mm"), p.increments.z, kMaxAxialStepM, toMm, mm,
             QStringLiteral("the approach height, App. G"));
    c.atMost(QStringLiteral("increments.theta_deg"), p.increments.theta, kMaxTurnRad, toDeg, deg,
             QStringLiteral("the ±10° phase search, §6.6"));

    // Rotation search (§5.6, §6.6).
    c.positive(QStringLiteral("rotation_search.step_deg"), p.rotation.step, toDeg, deg);
    if (std::isfinite(p.rotation.limit) && std::isfinite(p.rotation.step) && p.rotation.step > 0.0) {
        if (p.rotation.limit < p.rotation.step)
            c.fail(QStringLiteral("rotation_search.limit_deg"),
                   QStringLiteral("%1 deg is below one step (%2 deg)")
                       .arg(num(p.rotation.limit * toDeg), num(p.rotation.step * toDeg)));
        else if (p.rotation.limit > units::kPi)
            c.fail(QStringLiteral("rotation_search.limit_deg"),
                   QStringLiteral("%1 deg exceeds 180 deg").arg(num(p.rotation.limit * toDeg)));
    } else if (!std::isfinite(p.rotation.limit)) {
        c.fail(QStringLiteral("rotation_search.limit_deg"), QStringLiteral("must be a finite number"));
    }

    // Spiral (§5.6).
    c.atLeast(QStringLiteral("spiral.pitch_mm"), p.spiral.pitch, kRobotResolution, toMm, mm, resolution);
    c.atLeast(QStringLiteral("spiral.arc_step_mm"), p.spiral.arcStep, kRobotResolution, toMm, mm, resolution);
    if (std::isfinite(p.spiral.maxRadius) && std::isfinite(p.spiral.pitch)
        && p.spiral.maxRadius < p.spiral.pitch)
        c.fail(QStringLiteral("spiral.max_radius_mm"),
               QStringLiteral("%1 mm is below one pitch (%2 mm)")
                   .arg(num(p.spiral.maxRadius * toMm), num(p.spiral.pitch * toMm)));
    else if (!std::isfinite(p.spiral.maxRadius))
        c.fail(QStringLiteral("spiral.max_radius_mm"), QStringLiteral("must be a finite number"));
    c.atLeast(QStringLiteral("spiral.set_move_y_mm"), p.spiral.setMoveY, kRobotResolution, toMm, mm,
              resolution);
    if (p.spiral.maxSetMoves < 0)
        c.fail(QStringLiteral("spiral.max_set_moves"), QStringLiteral("must be 0 or more"));
    c.atMost(QStringLiteral("spiral.max_radius_mm"), p.spiral.maxRadius, kMaxSpiralRadiusM, toMm, mm,
             QStringLiteral("our choice: ten times the part errors' σ of 0.5 mm, §6.5"));
    c.atMostCount(QStringLiteral("spiral.max_set_moves"), p.spiral.maxSetMoves, kMaxSetMoves,
                  QStringLiteral("our choice"));

    // Termination (§6.5, §5.6).
    c.atLeast(QStringLiteral("termination.bottom_tolerance_mm"), p.termination.bottomTolerance,
              kRobotResolution, toMm, mm, resolution);
    c.positive(QStringLiteral("termination.point_contact_force_N"), p.termination.pointContactForce, 1.0,
               QStringLiteral("N"));
    if (!std::isfinite(p.termination.contactForceFactor) || p.termination.contactForceFactor < 1.0)
        c.fail(
            QStringLiteral("termination.contact_force_factor"),
            QStringLiteral("%1 must be 1 or more (§6.5 uses 3)").arg(num(p.termination.contactForceFactor)));
    c.positive(QStringLiteral("termination.bottom_slope_N_per_mm"), p.termination.bottomSlope,
               units::kMetrePerMm, QStringLiteral("N/mm"));
    if (p.termination.maxJamRestarts < 0)
        c.fail(QStringLiteral("termination.max_jam_restarts"), QStringLiteral("must be 0 or more"));
    c.atLeast(QStringLiteral("termination.retract_mm"), p.termination.retractDistance, kRobotResolution, toMm,
              mm, resolution);
    c.atMost(QStringLiteral("termination.retract_mm"), p.termination.retractDistance, kMaxRetractM, toMm, mm,
             QStringLiteral("our choice: the cell's working height above the hole"));
    c.atMostCount(QStringLiteral("termination.max_jam_restarts"), p.termination.maxJamRestarts,
                  kMaxJamRestarts, QStringLiteral("§5.6 restarts once"));
    c.atMostCount(QStringLiteral("termination.max_moves"), p.termination.maxMoves, kMaxMoves,
                  QStringLiteral("our choice: 25 times the default 400"));
    if (p.termination.maxMoves < 1)
        c.fail(QStringLiteral("termination.max_moves"), QStringLiteral("must be 1 or more"));

    // Start moves (§6.5, §7.3.6).
    c.positive(QStringLiteral("start_moves.lateral_spread_mm"), p.startMoves.lateralSpread, toMm, mm);
    c.positive(QStringLiteral("start_moves.angular_spread_deg"), p.startMoves.angularSpread, toDeg, deg);

    // Corrective moves: one lateral, rotation or axial step per axis and sign.
    for (std::size_t a = 0; a < kAxes; ++a) {
        for (const bool negative : {true, false}) {
            const Move &m = negative ? p.corrective.forNegative[a] : p.corrective.forPositive[a];
            if (!m.isValid() || m.isGuarded() || m.steps != 1)
                c.fail(
                    QStringLiteral("corrective_moves.%1.%2")
                        .arg(axisName(a), negative ? QStringLiteral("negative") : QStringLiteral("positive")),
                    QStringLiteral("'%1' is not a single step of ±X, ±Y, ±T, +Z or -Z").arg(m.name()));
        }
    }

    // Search sizes (Fig. 6.4 "which size").
    if (p.searchSizes.empty())
        c.fail(QStringLiteral("search_sizes"), QStringLiteral("must list at least one size"));
    for (std::size_t i = 0; i < p.searchSizes.size(); ++i) {
        const int s = p.searchSizes[i];
        const QString field = QStringLiteral("search_sizes[%1]").arg(i);
        if (s < 1 || s > Move::kMaxSteps)
            c.fail(field, QStringLiteral("%1 is outside 1…%2 increments").arg(s).arg(Move::kMaxSteps));
        else if (i > 0 && s <= p.searchSizes[i - 1])
            c.fail(field,
                   QStringLiteral("sizes must be strictly increasing: %1 after %2")
                       .arg(s)
                       .arg(p.searchSizes[i - 1]));
    }

    if (p.gradingExcludeFirst < 0)
        c.fail(QStringLiteral("grading.exclude_first"), QStringLiteral("must be 0 or more (§7.3.2 uses 15)"));

    return std::move(c.errors);
}

} // namespace sc::core::learning
