#pragma once

#include "calibration/Expected.h"

#include <cstdint>
#include <vector>

namespace sc::core::sim {

using calibration::Error;
using calibration::Expected;

/**
 * @brief The thesis' meshing-probability simulation (App. G2, Fig. 7.1, Fig. 7.2), reproduced
 * rule for rule.
 *
 * Each attempt (G2 `step2`): a first contact fails to mesh when Turbo C's `random(100)` (0..99)
 * exceeds a threshold T1 (the listing's `statum > 5`); after every failure the shaft turns one
 * more degree (`theta += 1.0`) and fails again when `random(100) > T2` (`statum > 30`). The
 * result of an attempt is theta, the rotation it needed to mesh. The thesis labels T = 5 and
 * T = 30 as 95 % and 70 % "not meshing"; we keep that mapping, T = round(100·(1 − p)), so the
 * probability the rules really apply is (99 − T)/100 (0.94 and 0.69 for the thesis' trial 1).
 * The approach of `step1` and the gear distance L1 do not influence theta; L1 is still drawn so
 * that the random stream is consumed as in the listing. The direction (CW/CCW) does not enter
 * the rules either (Fig. 7.2 reports both): it only names the sense of the rotation.
 */
class MeshingSimulation
{
public:
    enum class Direction { Clockwise, CounterClockwise };

    struct Settings
    {
        double pNotMeshFirst = 0.95; ///< Fig. 7.1 trial
        double pNotMeshSecond = 0.70;
        std::int64_t attempts = 39000; ///< §7.2: 5 days × 20 h × 60 min × 6.5 assemblies/min
        Direction direction = Direction::Clockwise;
        std::uint64_t seed = 1;
    };

    struct Result
    {
        std::vector<std::int64_t> histogram; ///< histogram[k] = attempts that needed k degrees
        std::int64_t beyondThesisCounter = 0; ///< attempts with theta ≥ 23, which G2's count[23] drops
        double meanDeg = 0.0;
    };

    /// @brief Validates the settings (probabilities in [0, 1], 1 ≤ attempts ≤ 10⁸), naming the field.
    static Expected<MeshingSimulation> create(const Settings &settings);

    /// @brief Runs all attempts.
    Result run() const;

    /// @brief As create() accepted them.
    const Settings &settings() const { return m_settings; }

    /// @brief G2's threshold for a probability of not meshing: T = round(100·(1 − p)).
    static int threshold(double pNotMesh);
    /// @brief Probability that random(100) > T, i.e. that the rule fails to mesh.
    static double effectiveNotMesh(double pNotMesh);
    /// @brief The distribution the rules imply: P(theta = k).
    static double probability(int k, double pNotMeshFirst, double pNotMeshSecond);

private:
    explicit MeshingSimulation(const Settings &s)
        : m_settings(s)
    { }
    Settings m_settings;
};

} // namespace sc::core::sim
