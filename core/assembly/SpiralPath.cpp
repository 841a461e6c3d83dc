#include "core/assembly/SpiralPath.h"

#include <algorithm>
#include <cmath>

namespace sc::core::assembly {

using learning::Move;
using learning::MoveKind;

SpiralPath::SpiralPath(const learning::TuningProfile &profile)
    : m_stepIncrements(std::clamp(
        static_cast<int>(std::lround(profile.spiral.arcStep / profile.increments.xy)), 1, Move::kMaxSteps))
    // One leg more than the diameter: the last leg closes the square around the disc.
    , m_maxLeg(1
               + std::max(1,
                          static_cast<int>(std::lround(2.0 * profile.spiral.maxRadius
                                                       / (m_stepIncrements * profile.increments.xy)))))
{ }

void SpiralPath::reset()
{
    m_leg = 1;
    m_inLeg = 0;
    m_direction = 0;
    m_legsAtLength = 0;
    m_probes = 0;
}

std::optional<Move> SpiralPath::next()
{
    if (m_leg > m_maxLeg)
        return std::nullopt;
    static constexpr MoveKind kDirections[4]
        = {MoveKind::PlusX, MoveKind::PlusY, MoveKind::MinusX, MoveKind::MinusY};
    const Move m(kDirections[m_direction], m_stepIncrements);
    ++m_probes;
    if (++m_inLeg >= m_leg) {
        m_inLeg = 0;
        m_direction = (m_direction + 1) % 4;
        if (++m_legsAtLength == 2) {
            m_legsAtLength = 0;
            ++m_leg;
        }
    }
    return m;
}

} // namespace sc::core::assembly
