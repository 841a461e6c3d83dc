#pragma once

#include "calibration/Wrench.h"
#include "core/learning/State.h"
#include "core/learning/TuningProfile.h"

#include <array>

namespace sc::core::learning {

/**
 * @brief Wrench → State: per axis a signed level −5…+5 from the profile's region edges
 * (§7.3.4, Fig. 6.5).
 *
 * Mapping of a signed reading r on one axis with edges (negative[], positive[]):
 * - r ≥ 0: level = +(number of positive[k] with r ≥ positive[k]);
 * - r < 0: level = −(number of negative[k] with |r| ≥ negative[k]);
 * - NaN: +5 (a broken reading must never look like a quiet one).
 * So 0 is always level 0, a reading on an edge takes the upper level, and anything past the
 * last edge is level ±5 (§7.3.5: rounded to the end of the range).
 */
class Discretiser
{
public:
    explicit Discretiser(const std::array<AxisEdges, kAxes> &edges)
        : m_edges(edges)
    { }
    explicit Discretiser(const TuningProfile &profile)
        : Discretiser(profile.edges)
    { }

    /// The signed level of @p reading against @p edges.
    static int level(double reading, const AxisEdges &edges);

    /// The state of @p wrench in @p phase.
    State discretise(const calibration::Wrench &wrench, TaskPhase phase) const;

    /// The region edges per axis (N, N·m), as given at construction.
    const std::array<AxisEdges, kAxes> &edges() const { return m_edges; }

private:
    std::array<AxisEdges, kAxes> m_edges;
};

} // namespace sc::core::learning
