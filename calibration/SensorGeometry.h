#pragma once

#include "calibration/Expected.h"
#include "calibration/ThesisGeometryParameters.h"

#include <Eigen/Core>

#include <QJsonObject>
#include <QString>

#include <array>
#include <optional>

namespace sc::calibration {

/**
 * @brief The six straining rods of the wrist sensor (thesis Ch. 4.2, App. A): for each rod
 * the attachment point on the top plate (the plate the load is applied to; the sensor origin
 * is its centre, in the attachment plane) and on the base plate, in metres, plus the element
 * limit and resolution of Tables II/IIA.
 *
 * Sign convention (App. A): an element force is positive in tension; the unit direction u_i
 * points from the base attachment to the top attachment, so that the wrench applied to the top
 * plate is W = Σ f_i [u_i; p_i × u_i] (z up, base plate below the top plate).
 */
class SensorGeometry
{
public:
    static constexpr int kElements = 6;
    /// Largest |coordinate| of an attachment point (and largest R, H, d, L), m: a typing error
    /// beyond it would make the coupling matrix overflow.
    static constexpr double kMaxCoordinateM = 1e3;
    /// The document format version fromJson reads and toJson writes (the "version" field).
    static constexpr int kFormatVersion = 1;
    /// How far (relative) each rod's length from R, H, d may be from the stated L.
    static constexpr double kRodLengthTolerance = 0.02;
    /// How far each rod's angle from the plate plane may be from the stated rod_angle_deg, °.
    static constexpr double kRodAngleToleranceDeg = 1.0;
    using Points = std::array<Eigen::Vector3d, kElements>;

    SensorGeometry() = default;

    /// @brief The thesis' arrangement: three pairs of rods 120° apart (App. A, Fig. A1–A6).
    static SensorGeometry fromParameters(const ThesisGeometryParameters &p);
    /// @brief Any arrangement, point by point (metres). Fails when a rod has zero length.
    static Expected<SensorGeometry> fromPoints(const Points &top, const Points &base);
    /// @brief Reads a geometry document (format in calibration/data/README.md). Refuses a
    /// "version" other than kFormatVersion and parameters whose L or rod_angle_deg disagree with
    /// the rods R, H and d place (kRodLengthTolerance, kRodAngleToleranceDeg), naming the rod.
    static Expected<SensorGeometry> fromJsonFile(const QString &path);
    /// @brief Parses a geometry document; @p source names it in errors.
    static Expected<SensorGeometry> fromJson(const QJsonObject &object, const QString &source);
    /// @brief The document form (lengths in mm, as the thesis prints them).
    QJsonObject toJson() const;

    const Points &topPoints() const { return m_top; }
    const Points &basePoints() const { return m_base; }
    /// Unit direction of rod @p i (0-based), base → top.
    Eigen::Vector3d direction(int i) const;
    /// Rod length |top - base| of rod @p i (0-based), m.
    double rodLength(int i) const;

    /// The thesis parameters when built from them.
    const std::optional<ThesisGeometryParameters> &parameters() const { return m_parameters; }
    /// Rod length and angle implied by R, H, d (only with parameters()).
    double impliedRodLengthM() const;
    double impliedRodAngleRad() const;

    QString name() const { return m_name; }
    void setName(const QString &name) { m_name = name; }
    QString source() const { return m_source; }
    void setSource(const QString &source) { m_source = source; }

    /// Largest force an element may carry, N (Tables II/IIA "force measurable maximum … per element").
    double elementLimitN() const { return m_elementLimitN; }
    void setElementLimitN(double n) { m_elementLimitN = n; }
    /// Smallest change of element force that is resolved, N (Tables II/IIA "absolute uncertainty").
    double elementResolutionN() const { return m_elementResolutionN; }
    void setElementResolutionN(double n) { m_elementResolutionN = n; }

    /// The printed per-axis figures for comparison (Tables II/IIA/III), when the file has them.
    const QJsonObject &reference() const { return m_reference; }
    void setReference(const QJsonObject &r) { m_reference = r; }

private:
    Points m_top {};
    Points m_base {};
    std::optional<ThesisGeometryParameters> m_parameters;
    QString m_name;
    QString m_source;
    double m_elementLimitN = 0.0;
    double m_elementResolutionN = 0.0;
    QJsonObject m_reference;
};

} // namespace sc::calibration
