#pragma once

#include <QString>

namespace sc::calibration {

/**
 * @brief The five dimensions by which the thesis describes a sensor (App. D Tables I and IA,
 * App. A): plate radius R, height H between the attachment planes, pair offset d, rod length L
 * and rod angle from the plate plane. SI units (m, rad).
 *
 * They over-determine the geometry: the rods' horizontal projection is R - 2d and their
 * vertical one H (App. A: cos = (R-2d)/L, sin = H/L), so L and the angle follow from R, H, d.
 * SensorGeometry::fromParameters builds the points from R, H and d and reports how far the
 * printed L and angle are from the ones those imply.
 */
struct ThesisGeometryParameters
{
    double radiusM = 0.0; ///< R
    double heightM = 0.0; ///< H (the thesis' h in A50)
    double offsetM = 0.0; ///< d
    double rodLengthM = 0.0; ///< L as printed
    double rodAngleRad = 0.0; ///< rod angle as printed
};

} // namespace sc::calibration
