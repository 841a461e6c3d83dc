#pragma once

#include <Eigen/Core>

#include <QMetaType>

#include <array>
#include <cstddef>

namespace sc::calibration {

/**
 * @brief A force/moment vector at the sensor origin, in the sensor frame (SI: N and N·m).
 *
 * Order everywhere in SplineCell: Fx, Fy, Fz, Mx, My, Mz. A plain value type so that it can
 * travel in queued signals.
 */
struct Wrench
{
    static constexpr std::size_t kAxes = 6;
    std::array<double, kAxes> v {};

    double fx() const { return v[0]; }
    double fy() const { return v[1]; }
    double fz() const { return v[2]; }
    double mx() const { return v[3]; }
    double my() const { return v[4]; }
    double mz() const { return v[5]; }
    double &operator[](std::size_t i) { return v[i]; }
    double operator[](std::size_t i) const { return v[i]; }

    static Wrench fromEigen(const Eigen::Matrix<double, 6, 1> &e)
    {
        Wrench w;
        for (std::size_t i = 0; i < kAxes; ++i)
            w.v[i] = e(static_cast<Eigen::Index>(i));
        return w;
    }
    Eigen::Matrix<double, 6, 1> toEigen() const
    {
        Eigen::Matrix<double, 6, 1> e;
        for (std::size_t i = 0; i < kAxes; ++i)
            e(static_cast<Eigen::Index>(i)) = v[i];
        return e;
    }

    friend Wrench operator-(const Wrench &a, const Wrench &b)
    {
        Wrench r;
        for (std::size_t i = 0; i < kAxes; ++i)
            r.v[i] = a.v[i] - b.v[i];
        return r;
    }
    friend Wrench operator+(const Wrench &a, const Wrench &b)
    {
        Wrench r;
        for (std::size_t i = 0; i < kAxes; ++i)
            r.v[i] = a.v[i] + b.v[i];
        return r;
    }
    friend bool operator==(const Wrench &, const Wrench &) = default;

    /// Axis names in order, for reports and JSON keys.
    static constexpr std::array<const char *, kAxes> kAxisNames {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
};

} // namespace sc::calibration

Q_DECLARE_METATYPE(sc::calibration::Wrench)
