#pragma once

#include "calibration/Expected.h"
#include "calibration/SensorGeometry.h"
#include "calibration/ThesisGeometryParameters.h"
#include "calibration/Wrench.h"

#include <Eigen/Core>

#include <array>

namespace sc::calibration {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
/// One value per axis Fx, Fy, Fz (N), Mx, My, Mz (N·m).
using AxisValues = std::array<double, 6>;

/**
 * @brief The force/moment coupling matrix M of Eq. 4.1 / App. A: wrench = M · element forces.
 *
 * Rows Fx, Fy, Fz, Mx, My, Mz; column i = [u_i; p_i × u_i]. Force rows are dimensionless, moment
 * rows are in N·m per N (i.e. metres): every length inside is in metres, so the condition
 * number reported is the one of M with lengths in metres.
 */
class CouplingMatrix
{
public:
    CouplingMatrix() = default;
    explicit CouplingMatrix(const Matrix6 &m)
        : m_matrix(m)
    { }

    /// @brief M from any rod arrangement (the generic construction).
    static CouplingMatrix fromGeometry(const SensorGeometry &geometry);
    /**
     * @brief The thesis' closed form A50 (App. A), with a = (R-2d)/(2L), b = H/L, transcribed
     * with the signs the geometry and the row sums settle (see the .cpp). @p rodLengthM is the L
     * used in a and b; pass SensorGeometry::impliedRodLengthM() for the exact geometry.
     */
    static Matrix6 closedFormA50(const ThesisGeometryParameters &p, double rodLengthM);

    const Matrix6 &matrix() const { return m_matrix; }
    /// M⁻¹ (element forces = M⁻¹ · wrench); an error when M is singular.
    Expected<Matrix6> inverse() const;
    /// 2-norm condition number σ_max/σ_min (lengths in metres); infinity when singular.
    double conditionNumber() const;
    /// Same, with the moment rows expressed per millimetre (N·mm per N), for comparison.
    double conditionNumberMillimetres() const;
    int rank() const;

    Wrench wrenchFromElementForces(const Vector6 &forcesN) const;
    /// Element forces for @p w (N); an error when M is singular.
    Expected<Vector6> elementForcesFromWrench(const Wrench &w) const;

    /**
     * @brief Each axis' measuring range (N, N·m): the load on that axis alone at which the most
     * loaded element reaches @p elementLimitN, i.e. limit / max_i |M⁻¹(i, axis)|.
     */
    Expected<AxisValues> axisRange(double elementLimitN) const;
    /**
     * @brief Each axis' resolution (N, N·m): the worst-case sum Σ_i |M(axis, i)| · ΔF of the
     * element resolutions — the derivation that reproduces Tables II, IIA and III.
     */
    AxisValues axisResolution(double elementResolutionN) const;

private:
    Matrix6 m_matrix = Matrix6::Zero();
};

} // namespace sc::calibration
