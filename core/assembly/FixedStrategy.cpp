#include "core/assembly/FixedStrategy.h"

#include <algorithm>
#include <cmath>

namespace sc::core::assembly {

using learning::Move;
using learning::MoveKind;

FixedStrategy::FixedStrategy(const learning::TuningProfile &profile)
    : m_profile(profile)
    , m_spiral(profile)
    , m_maxRotationSteps(
          std::max(1, static_cast<int>(std::lround(profile.rotation.limit / profile.rotation.step))))
{ }

void FixedStrategy::resetSearch()
{
    m_stage = Stage::RotateFirst;
    m_rotationSteps = 0;
    m_spiral.reset();
}

void FixedStrategy::beginAssembly(int)
{
    resetSearch();
    m_setMoves = 0;
}

void FixedStrategy::restarted()
{
    resetSearch();
}

std::optional<Move> FixedStrategy::nextMove(const Observation &, learning::TaskPhase phase)
{
    if (phase == learning::TaskPhase::Insertion)
        return Move(MoveKind::InsertZ);
    // The rotation step is the profile's rotation step in θ increments (ALGO1: 1°).
    const int stepIncrements
        = std::clamp(static_cast<int>(std::lround(m_profile.rotation.step / m_profile.increments.theta)), 1,
                     Move::kMaxSteps);
    const MoveKind first = m_profile.rotation.positiveFirst ? MoveKind::PlusTheta : MoveKind::MinusTheta;
    const MoveKind second = m_profile.rotation.positiveFirst ? MoveKind::MinusTheta : MoveKind::PlusTheta;
    const int returnSteps = std::min(Move::kMaxSteps, m_rotationSteps * stepIncrements);
    switch (m_stage) {
    case Stage::RotateFirst:
        if (m_rotationSteps < m_maxRotationSteps) {
            ++m_rotationSteps;
            return Move(first, stepIncrements);
        }
        m_stage = Stage::ReturnFirst;
        [[fallthrough]];
    case Stage::ReturnFirst:
        // "return to original -10 deg ccw" (ALGO1): one command.
        m_stage = Stage::RotateSecond;
        m_rotationSteps = 0;
        return Move(second, returnSteps);
    case Stage::RotateSecond:
        if (m_rotationSteps < m_maxRotationSteps) {
            ++m_rotationSteps;
            return Move(second, stepIncrements);
        }
        m_stage = Stage::ReturnSecond;
        [[fallthrough]];
    case Stage::ReturnSecond:
        m_stage = Stage::Spiral;
        m_rotationSteps = 0;
        return Move(first, returnSteps);
    case Stage::Spiral:
        if (auto m = m_spiral.next())
            return m;
        m_stage = Stage::SetMove;
        [[fallthrough]];
    case Stage::SetMove:
        if (m_setMoves >= m_profile.spiral.maxSetMoves)
            return std::nullopt;
        ++m_setMoves;
        resetSearch();
        // "move in y" after the search (ALGO1 SEND(0,5,0,…)): one command.
        return Move(
            MoveKind::PlusY,
            std::clamp(static_cast<int>(std::lround(m_profile.spiral.setMoveY / m_profile.increments.xy)), 1,
                       Move::kMaxSteps));
    }
    return std::nullopt;
}

} // namespace sc::core::assembly
