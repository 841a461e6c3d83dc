#include "calibration/CouplingMatrix.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace sc::calibration {

CouplingMatrix CouplingMatrix::fromGeometry(const SensorGeometry &geometry)
{
    Matrix6 m;
    for (int i = 0; i < SensorGeometry::kElements; ++i) {
        const Eigen::Vector3d u = geometry.direction(i);
        const Eigen::Vector3d p = geometry.topPoints()[static_cast<std::size_t>(i)];
        m.block<3, 1>(0, i) = u;
        m.block<3, 1>(3, i) = p.cross(u);
    }
    // Rounding leaves 1e-17-sized terms where the geometry gives exact zeros (e.g. Fy of rods
    // 3 and 6); clear them so that reports show the structure.
    m = m.unaryExpr([](double x) { return std::abs(x) < 1e-15 ? 0.0 : x; });
    return CouplingMatrix(m);
}

Matrix6 CouplingMatrix::closedFormA50(const ThesisGeometryParameters &p, double rodLengthM)
{
    // A50 with a = (R-2d)/(2L), b = h/L. The OCR of A50 drops signs and splits the /2 of the
    // Mx row onto a line of its own; this transcription is the one the element states of A3–A8
    // (e.g. +Mx: 1 compression, 2–4 tension, 5–6 compression; +Mz: odd tension, even
    // compression), A28 (whose last term is -hR√3/2L) and zero row sums of the moment rows
    // (a pure Fz loads all six rods alike) settle:
    //   Fx:  a        a        -2a       a           a           -2a
    //   Fy:  a√3     -a√3       0        a√3        -a√3          0
    //   Fz:  b        b         b        b           b            b
    //   Mx: -bd√3/2   bd√3/2    bR√3/2   b(R-d)√3/2 -b(R-d)√3/2  -bR√3/2
    //   My: -b(R-d/2) -b(R-d/2) b(R/2-d) b(R+d)/2    b(R+d)/2     b(R/2-d)
    //   Mz:  aR√3    -aR√3      aR√3    -aR√3        aR√3        -aR√3
    const double s3 = std::sqrt(3.0);
    const double r = p.radiusM;
    const double d = p.offsetM;
    const double a = (r - 2.0 * d) / (2.0 * rodLengthM);
    const double b = p.heightM / rodLengthM;
    Matrix6 m;
    m << a, a, -2 * a, a, a, -2 * a, //
        a * s3, -a * s3, 0, a * s3, -a * s3, 0, //
        b, b, b, b, b, b, //
        -b * d * s3 / 2, b * d * s3 / 2, b * r * s3 / 2, b * (r - d) * s3 / 2, //
        -b * (r - d) * s3 / 2, -b * r * s3 / 2, //
        -b * (r - d / 2), -b * (r - d / 2), b * (r / 2 - d), b * (r + d) / 2, //
        b * (r + d) / 2, b * (r / 2 - d), //
        a * r * s3, -a * r * s3, a * r * s3, -a * r * s3, a * r * s3, -a * r * s3;
    return m;
}

Expected<Matrix6> CouplingMatrix::inverse() const
{
    Eigen::FullPivLU<Matrix6> lu(m_matrix);
    if (!lu.isInvertible())
        return makeError(QStringLiteral("the coupling matrix is singular (rank %1 of 6): the rods do not "
                                        "determine a wrench")
                             .arg(lu.rank()));
    return Matrix6(lu.inverse());
}

double CouplingMatrix::conditionNumber() const
{
    Eigen::JacobiSVD<Matrix6> svd(m_matrix);
    const auto &s = svd.singularValues();
    if (s(5) <= 0.0 || s(0) / s(5) > 1e15)
        return std::numeric_limits<double>::infinity();
    return s(0) / s(5);
}

double CouplingMatrix::conditionNumberMillimetres() const
{
    Matrix6 mm = m_matrix;
    mm.bottomRows<3>() *= 1000.0;
    return CouplingMatrix(mm).conditionNumber();
}

int CouplingMatrix::rank() const
{
    Eigen::FullPivLU<Matrix6> lu(m_matrix);
    return static_cast<int>(lu.rank());
}

Wrench CouplingMatrix::wrenchFromElementForces(const Vector6 &forcesN) const
{
    return Wrench::fromEigen(m_matrix * forcesN);
}

Expected<Vector6> CouplingMatrix::elementForcesFromWrench(const Wrench &w) const
{
    auto inv = inverse();
    if (!inv)
        return inv.error();
    return Vector6(*inv * w.toEigen());
}

Expected<AxisValues> CouplingMatrix::axisRange(double elementLimitN) const
{
    if (!(elementLimitN > 0.0))
        return makeError(QStringLiteral("the element limit must be greater than zero"));
    auto inv = inverse();
    if (!inv)
        return inv.error();
    AxisValues out {};
    for (int axis = 0; axis < 6; ++axis) {
        // A load on this axis alone loads element i with M⁻¹(i, axis) per unit; the first element
        // to reach its limit ends the range.
        const double worst = inv->col(axis).cwiseAbs().maxCoeff();
        out[static_cast<std::size_t>(axis)] = elementLimitN / worst;
    }
    return out;
}

AxisValues CouplingMatrix::axisResolution(double elementResolutionN) const
{
    // Tables II, IIA and III: the axis uncertainty is the sum of the element uncertainties
    // weighted by |M(axis, i)| (e.g. ΔFz = 6b·ΔF, ΔFx = 8a·ΔF for version 2: 0.63 N, 0.24 N).
    AxisValues out {};
    for (int axis = 0; axis < 6; ++axis)
        out[static_cast<std::size_t>(axis)] = m_matrix.row(axis).cwiseAbs().sum() * elementResolutionN;
    return out;
}

} // namespace sc::calibration
