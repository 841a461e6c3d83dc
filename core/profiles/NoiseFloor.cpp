#include "core/profiles/NoiseFloor.h"

#include "core/sim/ThesisSensor.h"

#include <cmath>

namespace sc::core::profiles {

NoiseFloor::Sigma NoiseFloor::fromCoupling(const calibration::Matrix6 &coupling, double elementSigmaN)
{
    Sigma s {};
    for (Eigen::Index i = 0; i < 6; ++i)
        s[static_cast<std::size_t>(i)] = elementSigmaN * coupling.row(i).norm();
    return s;
}

calibration::Expected<NoiseFloor::Sigma> NoiseFloor::thesisSensor()
{
    auto chain = sim::ThesisSensor::chain();
    if (!chain)
        return chain.error();
    return fromCoupling(chain->coupling(), sim::ThesisSensor::kElementUncertaintyN);
}

} // namespace sc::core::profiles
