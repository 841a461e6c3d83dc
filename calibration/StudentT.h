#pragma once

namespace sc::calibration {

/**
 * @brief Student's t distribution, as far as the outlier rule needs it (upper tail and its
 * inverse), from the regularised incomplete beta function (continued fraction).
 */
class StudentT
{
public:
    /// P(T > t) for @p dof degrees of freedom.
    static double upperTail(double t, double dof);
    /// The t with P(T > t) = @p p (0 < p < 0.5).
    static double upperQuantile(double p, double dof);
};

} // namespace sc::calibration
