#pragma once

#include <QString>

#include <optional>

namespace sc::calibration {

/**
 * @brief Unit conversions at the edges. Inside SplineCell everything is SI (N, N·m, m, rad);
 * files and the thesis use kgf, lbf, in, mm and degrees.
 */
namespace units {

inline constexpr double kStandardGravity = 9.80665; ///< m/s², defines the kgf
inline constexpr double kNewtonPerKgf = kStandardGravity;
inline constexpr double kNewtonPerLbf = 4.4482216152605;
inline constexpr double kMetrePerInch = 0.0254;
inline constexpr double kMetrePerMm = 1e-3;
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;

constexpr double mm(double v)
{
    return v * kMetrePerMm;
}
constexpr double inch(double v)
{
    return v * kMetrePerInch;
}
constexpr double deg(double v)
{
    return v * kRadPerDeg;
}
constexpr double toMm(double metres)
{
    return metres / kMetrePerMm;
}
constexpr double toDeg(double radians)
{
    return radians / kRadPerDeg;
}

/// Factor that converts a force given in @p unit ("N", "kgf", "lbf", case-insensitive) to
/// newtons; nullopt for an unknown unit.
std::optional<double> forceFactorToNewton(const QString &unit);

/// Factor that converts a length given in @p unit ("m", "mm", "in") to metres.
std::optional<double> lengthFactorToMetre(const QString &unit);

} // namespace units
} // namespace sc::calibration
