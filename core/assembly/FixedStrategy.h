#pragma once

#include "core/assembly/AssemblyStrategy.h"
#include "core/assembly/SpiralPath.h"
#include "core/learning/TuningProfile.h"

namespace sc::core::assembly {

/**
 * @brief The fixed rule of Fig. 5.9 and `ALGO1` (App. G), the baseline learning is measured
 * against: while the shaft is held up, rotate in steps of the profile's rotation step up to
 * its limit one way, return in one command, the same the other way, return; then the spiral
 * search; then a set move in Y, and all of it again, up to the profile's number of set moves.
 * Insertion in single Z increments ("send 1 mm in +z and record until assembly complete",
 * ALGO1; 0.4 mm here, §7.3.1). It never learns.
 */
class FixedStrategy : public AssemblyStrategy
{
public:
    explicit FixedStrategy(const learning::TuningProfile &profile);

    QString name() const override { return QStringLiteral("fixed"); }
    void beginAssembly(int ordinal) override;
    void restarted() override;
    std::optional<learning::Move> nextMove(const Observation &now, learning::TaskPhase phase) override;
    void moveDone(const Observation &, const learning::Move &, const Observation &,
                  learning::MoveOutcome) override
    { }

private:
    enum class Stage { RotateFirst, ReturnFirst, RotateSecond, ReturnSecond, Spiral, SetMove };
    void resetSearch();

    learning::TuningProfile m_profile;
    SpiralPath m_spiral;
    Stage m_stage = Stage::RotateFirst;
    int m_rotationSteps = 0; ///< steps made in the current direction
    int m_maxRotationSteps = 10;
    int m_setMoves = 0;
};

} // namespace sc::core::assembly
