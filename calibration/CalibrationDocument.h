#pragma once

#include "calibration/CouplingMatrix.h"
#include "calibration/ElementFit.h"
#include "calibration/Expected.h"
#include "calibration/SensorGeometry.h"
#include "calibration/Wrench.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace sc::calibration {

/**
 * @brief A complete sensor calibration as a technician accepts it and the cell uses it: the
 * six element fits, the geometry and its coupling matrix M, and/or a direct voltage → wrench
 * matrix (from an ATI file or a least-squares fit of a loading set), with who, when, which
 * sensor and notes. Saved as JSON (format "splinecell-calibration", version 1).
 *
 * volts → wrench: with element fits and M, W = M · f where f_i = (V_i - b_i)/s_i; with only a
 * voltage matrix C (and offset c0), W = C · V + c0.
 */
struct CalibrationDocument
{
    QString sensorSerial;
    QString technician;
    QString notes;
    QDateTime date; ///< when the calibration was made (UTC)
    std::vector<ElementFit> elements; ///< the six fits, element order (may be empty for ATI imports)
    std::optional<SensorGeometry> geometry;
    std::optional<Matrix6> couplingMatrix; ///< M (element forces → wrench)
    std::optional<Matrix6> voltageMatrix; ///< C (volts → wrench), when given directly
    Vector6 voltageOffset = Vector6::Zero(); ///< c0 for voltageMatrix, N and N·m
    std::optional<AxisValues> axisMax; ///< rated per-axis range (ATI "max"), SI
    QString origin; ///< "elements+geometry", "ati-import", "loading-fit", …

    /// The element fit of element @p element (1..6), or nullptr.
    const ElementFit *fit(int element) const;

    /// @brief True when volts → wrench is defined (six fits and M, or a voltage matrix).
    bool canConvert() const;
    /// @brief The effective voltage → wrench matrix (C, or M · diag(1/s)) and its offset.
    Expected<std::pair<Matrix6, Vector6>> effectiveVoltageMatrix() const;
    /// @brief Whether the document may be stored (a sensor serial, some content) and, when
    /// @p toActivate, made the cell's active calibration (a usable volts → wrench matrix);
    /// the error names the field.
    Expected<void> acceptable(bool toActivate) const;
    /// @brief The wrench (SI) for six element voltages.
    Expected<Wrench> wrenchFromVolts(const std::array<double, 6> &volts) const;

    QJsonObject toJson() const;
    static Expected<CalibrationDocument> fromJson(const QJsonObject &object, const QString &source);
    static Expected<CalibrationDocument> loadFile(const QString &path);
    Expected<void> saveFile(const QString &path) const;
};

/// @brief JSON form of one element fit (also used by `calibrate elements --json`).
QJsonObject elementFitToJson(const ElementFit &fit, bool withPoints);
Expected<ElementFit> elementFitFromJson(const QJsonObject &object, const QString &source);

} // namespace sc::calibration
