#pragma once

#include "calibration/CouplingMatrix.h"

#include <QString>

#include <array>
#include <optional>

namespace sc::calibration {

/**
 * @brief The content of an ATI F/T calibration file (`.cal`, XML), as written: the matrix
 * from the (six) gauge voltages to Fx, Fy, Fz, Tx, Ty, Tz in the file's units, the per-axis
 * rated maximum, the units and the optional BasicTransform (tool frame offset).
 */
struct AtiCalibration
{
    QString serial;
    QString bodyStyle;
    QString family;
    QString partNumber;
    QString calDate; ///< as written (ATI uses M/D/YYYY)
    QString calFileVersion;
    QString forceUnits = QStringLiteral("N"); ///< N, lbf, kgf, kN, klbf, g
    QString torqueUnits = QStringLiteral("N-m"); ///< N-m, N-mm, lbf-in, lbf-ft, kgf-cm, kN-m, …
    QString distUnits = QStringLiteral("m"); ///< m, mm, cm, in, ft
    int numGages = 6;
    Matrix6 matrix = Matrix6::Zero(); ///< rows Fx..Tz, file units per volt
    AxisValues max {}; ///< rated maximum per axis, file units
    QString matrixSource; ///< "UserAxis" or "Axis/scale with BasicTransform"
    /// BasicTransform: Dx, Dy, Dz (DistUnits), Rx, Ry, Rz (degrees)
    std::optional<std::array<double, 6>> basicTransform;

    /// Factor file force unit → N, file torque unit → N·m, file length unit → m (nullopt: unknown).
    static std::optional<double> forceFactor(const QString &unit);
    static std::optional<double> torqueFactor(const QString &unit);
    static std::optional<double> distanceFactor(const QString &unit);

    /// The matrix in SI (N and N·m per volt); requires known units (checked on reading).
    Matrix6 siMatrix() const;
    /// The rated maxima in SI.
    AxisValues siMax() const;
};

} // namespace sc::calibration
