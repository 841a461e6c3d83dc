#pragma once

#include "calibration/Expected.h"
#include "core/learning/ExampleSequence.h"
#include "core/learning/ExperienceBase.h"

#include <QString>

#include <vector>

namespace sc::core::learning {

/**
 * @brief Export and import of example sequences as CSV, one step a line:
 *
 *     # splinecell-experience 1
 *     sequence,assembly,step,phase,Fx,Fy,Fz,Mx,My,Mz,move,e
 *     1,17,0,fine-motion,0,0,-2,0,1,0,+X,2.97
 *
 * Levels are the signed levels of State; moves are Move::name(). Reading refuses a bad line
 * with its file, line and field, and steps of one sequence out of order.
 */
class ExperienceCsv
{
public:
    /// Replaces @p path atomically (QSaveFile); refuses a step whose state key decodes to no State.
    static calibration::Expected<void> write(const QString &path,
                                             const std::vector<ExampleSequence> &sequences);
    /// The sequences as the file lists them; the error gives file, line and field of the first bad line.
    static calibration::Expected<std::vector<ExampleSequence>> read(const QString &path);
};

} // namespace sc::core::learning
