#include "core/learning/SeededRandom.h"

#include "calibration/Units.h"

#include <cmath>

namespace sc::core::learning {

double SeededRandom::gaussian(double sigma)
{
    // 1 − u keeps the logarithm finite (u < 1).
    const double u1 = 1.0 - uniform01();
    const double u2 = uniform01();
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * calibration::units::kPi * u2);
}

} // namespace sc::core::learning
