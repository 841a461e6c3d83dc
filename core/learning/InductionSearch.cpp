#include "core/learning/InductionSearch.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sc::core::learning {

namespace {

constexpr int kFx = 0, kFy = 1, kFz = 2, kMx = 3, kMy = 4, kMz = 5;
/// Tie order of the dominant component: lateral evidence first, Fz last.
constexpr std::array<int, kAxes> kDominanceOrder {kFx, kFy, kMx, kMy, kMz, kFz};

int signOf(int level)
{
    return level > 0 ? 1 : level < 0 ? -1 : 0;
}

bool isAlongX(const Move &m)
{
    return m.kind == MoveKind::PlusX || m.kind == MoveKind::MinusX;
}
bool isAlongY(const Move &m)
{
    return m.kind == MoveKind::PlusY || m.kind == MoveKind::MinusY;
}

void pushUnique(std::vector<Move> &out, const Move &m)
{
    if (std::find(out.begin(), out.end(), m) == out.end())
        out.push_back(m);
}

} // namespace

InductionSearch::InductionSearch(const TuningProfile &profile)
    : InductionSearch(profile, profile.startMoves.seed)
{ }

InductionSearch::InductionSearch(const TuningProfile &profile, std::uint64_t seed)
    : m_profile(profile)
    , m_weights(profile)
    , m_random(seed)
{ }

InductionSearch::Dominant InductionSearch::dominantComponent(const State &state, const LevelWeights &weights)
{
    Dominant d;
    for (const int axis : kDominanceOrder) {
        const double w = weights.weightedComponent(state.level(axis));
        if (w > d.weighted) {
            d.axis = axis;
            d.sign = signOf(state.level(axis));
            d.weighted = w;
        }
    }
    return d;
}

Move InductionSearch::inducedMove(const State &state) const
{
    return searchTree(state).front();
}

std::vector<Move> InductionSearch::searchTree(const State &state) const
{
    std::vector<Move> out;
    const auto &sizes = m_profile.searchSizes;
    const auto sized = [](Move m, int steps) {
        m.steps = static_cast<std::uint8_t>(steps);
        return m;
    };
    if (state.isQuiet()) {
        out.push_back(Move(MoveKind::InsertZ));
        return out;
    }
    const Dominant d = dominantComponent(state, m_weights);
    Move primary = m_profile.corrective.forReading(d.axis, d.sign);
    // A moment about X or Y means opposite things on the hole's face (the rim pushes the shaft
    // up on the side of the offset) and inside the hole (the PCD's lateral spring, acting below
    // the sensor, turns Fy into +Mx and Fx into −My), whereas a lateral force always points the
    // way not to go. So when the moment's own force is present too, the force decides.
    if (d.axis == kMx && state.level(kFy) != 0)
        primary = m_profile.corrective.forReading(kFy, signOf(state.level(kFy)));
    else if (d.axis == kMy && state.level(kFx) != 0)
        primary = m_profile.corrective.forReading(kFx, signOf(state.level(kFx)));
    const auto wc = [&](int axis) { return m_weights.weightedComponent(state.level(axis)); };

    // The corrective translation along one lateral axis, from the stronger of its two witnesses.
    const auto lateral = [&](bool alongX) {
        const int force = alongX ? kFx : kFy;
        const int moment = alongX ? kMy : kMx;
        const int witness = state.level(force) != 0 || wc(force) >= wc(moment) ? force : moment;
        const int sign = signOf(state.level(witness));
        if (sign != 0) {
            const Move m = m_profile.corrective.forReading(witness, sign);
            if (alongX ? isAlongX(m) : isAlongY(m))
                return m;
        }
        return Move(alongX ? MoveKind::PlusX : MoveKind::PlusY);
    };

    bool primaryAlongX = wc(kFx) + wc(kMy) >= wc(kFy) + wc(kMx);
    Move translate = lateral(primaryAlongX);
    if (primary.isTranslation()) {
        translate = primary;
        primaryAlongX = isAlongX(primary);
    }

    Move rotate(m_profile.rotation.positiveFirst ? MoveKind::PlusTheta : MoveKind::MinusTheta);
    if (primary.isRotation() && (d.axis == kMz || state.level(kMz) == 0)) {
        rotate = primary;
    } else if (state.level(kMz) != 0
               && m_profile.corrective.forReading(kMz, signOf(state.level(kMz))).isRotation()) {
        rotate = m_profile.corrective.forReading(kMz, signOf(state.level(kMz)));
    }

    // A strong torsion (Mz level 4 or 5) is a tooth flank well into its chamfer: the larger
    // rotation first (a level-5 torsion took three single steps; over seeds 1-16, 1.97 -> 1.91
    // moves per oracle move for the spline, with the strategy of that day).
    const bool largeFirst = std::abs(state.level(kMz)) >= 4;
    const auto branch = [&](const Move &corrective) {
        for (const Move &signed_ : {corrective, corrective.opposite()}) {
            if (largeFirst && signed_.isRotation()) {
                for (auto it = sizes.rbegin(); it != sizes.rend(); ++it)
                    pushUnique(out, sized(signed_, *it));
            } else {
                for (const int size : sizes)
                    pushUnique(out, sized(signed_, size));
            }
        }
    };

    if (primary.isAxial()) {
        for (const int size : sizes)
            pushUnique(out, sized(primary, size));
    }
    if (primary.isRotation()) {
        // Fz's rotation has a default sign only (§5.6 "say in the clockwise direction"); Mz,
        // when present, says which way the teeth are off.
        branch(rotate);
        branch(translate);
    } else {
        branch(translate);
        branch(rotate);
    }
    branch(lateral(!primaryAlongX));
    return out;
}

Move InductionSearch::randomStartMove()
{
    const auto &dist = m_profile.startMoves;
    const auto draw = [&](double spread) {
        return dist.kind == StartMoveDistribution::Kind::Gaussian ? m_random.gaussian(spread)
                                                                  : m_random.uniform(spread);
    };
    const double dx = draw(dist.lateralSpread);
    const double dy = draw(dist.lateralSpread);
    const double dt = draw(dist.angularSpread);
    const double ax = std::fabs(dx) / m_profile.increments.xy;
    const double ay = std::fabs(dy) / m_profile.increments.xy;
    const double at = std::fabs(dt) / m_profile.increments.theta;
    Move m;
    double a = ax;
    m.kind = dx >= 0 ? MoveKind::PlusX : MoveKind::MinusX;
    if (ay > a) {
        a = ay;
        m.kind = dy >= 0 ? MoveKind::PlusY : MoveKind::MinusY;
    }
    if (at > a) {
        a = at;
        m.kind = dt >= 0 ? MoveKind::PlusTheta : MoveKind::MinusTheta;
    }
    const int maxSize = m_profile.searchSizes.empty()
        ? 1
        : *std::max_element(m_profile.searchSizes.begin(), m_profile.searchSizes.end());
    m.steps = static_cast<std::uint8_t>(std::clamp(static_cast<int>(std::lround(a)), 1, maxSize));
    return m;
}

void InductionSearch::begin(const State &state, bool randomStart)
{
    m_candidates.clear();
    m_next = 0;
    m_succeeded = false;
    if (randomStart && !state.isQuiet())
        m_candidates.push_back(randomStartMove());
    for (const Move &m : searchTree(state))
        pushUnique(m_candidates, m);
}

std::optional<Move> InductionSearch::current() const
{
    if (m_succeeded || m_next >= m_candidates.size())
        return std::nullopt;
    return m_candidates[m_next];
}

void InductionSearch::report(bool succeeded)
{
    if (m_succeeded || m_next >= m_candidates.size())
        return;
    if (succeeded)
        m_succeeded = true;
    else
        ++m_next;
}

} // namespace sc::core::learning
