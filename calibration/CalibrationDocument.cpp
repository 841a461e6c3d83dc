#include "calibration/CalibrationDocument.h"

#include "calibration/JsonFile.h"
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace sc::calibration {

namespace {

const QString kFormat = QStringLiteral("splinecell-calibration");

QJsonArray intArray(const std::vector<int> &v)
{
    QJsonArray a;
    for (int i : v)
        a.append(i);
    return a;
}

QJsonValue finiteOrNull(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonArray matrixToJson(const Matrix6 &m)
{
    QJsonArray rows;
    for (int r = 0; r < 6; ++r) {
        QJsonArray row;
        for (int c = 0; c < 6; ++c)
            row.append(m(r, c));
        rows.append(row);
    }
    return rows;
}

Expected<Matrix6> matrixFromJson(const QJsonValue &v, const QString &source, const QString &field)
{
    if (!v.isArray() || v.toArray().size() != 6)
        return makeError(QStringLiteral("must be 6 rows of 6 numbers"), source, 0, field);
    Matrix6 m;
    const QJsonArray rows = v.toArray();
    for (int r = 0; r < 6; ++r) {
        const QJsonArray row = rows.at(r).toArray();
        if (row.size() != 6)
            return makeError(QStringLiteral("row %1 does not have 6 numbers").arg(r + 1), source, 0, field);
        for (int c = 0; c < 6; ++c) {
            if (!row.at(c).isDouble() || !std::isfinite(row.at(c).toDouble()))
                return makeError(
                    QStringLiteral("row %1, column %2 is not a finite number").arg(r + 1).arg(c + 1), source,
                    0, field);
            m(r, c) = row.at(c).toDouble();
        }
    }
    return m;
}

Expected<double> requiredNumber(const QJsonObject &o, const QString &key, const QString &source,
                                const QString &prefix)
{
    const QJsonValue v = o.value(key);
    if (!v.isDouble() || !std::isfinite(v.toDouble()))
        return makeError(v.isUndefined() ? QStringLiteral("missing")
                                         : QStringLiteral("is not a finite number"),
                         source, 0, prefix + key);
    return v.toDouble();
}

std::vector<int> intsFromJson(const QJsonValue &v)
{
    std::vector<int> out;
    for (const QJsonValue &x : v.toArray())
        out.push_back(x.toInt());
    return out;
}

} // namespace

QJsonObject elementFitToJson(const ElementFit &f, bool withPoints)
{
    QJsonObject o {{QStringLiteral("element"), f.element},
                   {QStringLiteral("slope_V_per_N"), f.slopeVPerN},
                   {QStringLiteral("intercept_V"), f.interceptV},
                   {QStringLiteral("r2"), f.r2},
                   {QStringLiteral("standard_error_V"), f.standardError},
                   {QStringLiteral("slope_standard_error_V_per_N"), f.slopeStandardError},
                   {QStringLiteral("max_deviation_pct_fs"), finiteOrNull(f.maxDeviationPctFs)},
                   {QStringLiteral("full_scale_load_N"), f.fullScaleLoadN},
                   {QStringLiteral("full_scale_output_V"), f.fullScaleOutputV},
                   {QStringLiteral("hysteresis_pct_fs"), finiteOrNull(f.hysteresisPctFs)},
                   {QStringLiteral("tolerance_pct_fs"), f.tolerancePctFs},
                   {QStringLiteral("outlier_threshold"), finiteOrNull(f.outlierThreshold)},
                   {QStringLiteral("outliers"), intArray(f.outliers)},
                   {QStringLiteral("excluded"), intArray(f.excluded)},
                   {QStringLiteral("points_used"), f.pointsUsed},
                   {QStringLiteral("within_tolerance"), f.withinTolerance}};
    if (withPoints) {
        QJsonArray points;
        for (std::size_t i = 0; i < f.loadsN.size(); ++i) {
            QJsonObject p {{QStringLiteral("load_N"), f.loadsN[i]},
                           {QStringLiteral("volts"), i < f.volts.size() ? f.volts[i] : 0.0}};
            if (i < f.residuals.size())
                p.insert(QStringLiteral("residual_V"), f.residuals[i]);
            if (i < f.studentised.size())
                p.insert(QStringLiteral("studentised"), finiteOrNull(f.studentised[i]));
            points.append(p);
        }
        o.insert(QStringLiteral("points"), points);
    }
    return o;
}

/// The fit at position @p index of "elements" (fields are named by that position, as JSON
/// paths, so that JsonFile can find their line).
Expected<ElementFit> elementFitFromJson(const QJsonObject &o, const QString &source, qsizetype index)
{
    ElementFit f;
    const QString prefix = QStringLiteral("elements[%1].").arg(index);
    const int element = o.value(QStringLiteral("element")).toInt(0);
    if (element < 1 || element > 6)
        return makeError(QStringLiteral("must be 1..6"), source, 0, prefix + QStringLiteral("element"));
    f.element = element;
    auto slope = requiredNumber(o, QStringLiteral("slope_V_per_N"), source, prefix);
    if (!slope)
        return slope.error();
    if (*slope == 0.0)
        return makeError(QStringLiteral("must not be zero (the element would not respond)"), source, 0,
                         prefix + QStringLiteral("slope_V_per_N"));
    auto intercept = requiredNumber(o, QStringLiteral("intercept_V"), source, prefix);
    if (!intercept)
        return intercept.error();
    f.slopeVPerN = *slope;
    f.interceptV = *intercept;
    f.r2 = o.value(QStringLiteral("r2")).toDouble();
    f.standardError = o.value(QStringLiteral("standard_error_V")).toDouble();
    f.slopeStandardError = o.value(QStringLiteral("slope_standard_error_V_per_N")).toDouble();
    f.maxDeviationPctFs = o.value(QStringLiteral("max_deviation_pct_fs")).toDouble();
    f.fullScaleLoadN = o.value(QStringLiteral("full_scale_load_N")).toDouble();
    f.fullScaleOutputV = o.value(QStringLiteral("full_scale_output_V")).toDouble();
    if (o.value(QStringLiteral("hysteresis_pct_fs")).isDouble())
        f.hysteresisPctFs = o.value(QStringLiteral("hysteresis_pct_fs")).toDouble();
    f.tolerancePctFs = o.value(QStringLiteral("tolerance_pct_fs")).toDouble(1.0);
    f.outlierThreshold = o.value(QStringLiteral("outlier_threshold")).toDouble(0.0);
    f.outliers = intsFromJson(o.value(QStringLiteral("outliers")));
    f.excluded = intsFromJson(o.value(QStringLiteral("excluded")));
    f.pointsUsed = o.value(QStringLiteral("points_used")).toInt();
    f.withinTolerance = o.value(QStringLiteral("within_tolerance")).toBool();
    for (const QJsonValue &pv : o.value(QStringLiteral("points")).toArray()) {
        const QJsonObject p = pv.toObject();
        f.loadsN.push_back(p.value(QStringLiteral("load_N")).toDouble());
        f.volts.push_back(p.value(QStringLiteral("volts")).toDouble());
        f.residuals.push_back(p.value(QStringLiteral("residual_V")).toDouble());
        const QJsonValue t = p.value(QStringLiteral("studentised"));
        f.studentised.push_back(t.isDouble() ? t.toDouble() : std::nan(""));
    }
    return f;
}

const ElementFit *CalibrationDocument::fit(int element) const
{
    for (const ElementFit &f : elements)
        if (f.element == element)
            return &f;
    return nullptr;
}

Expected<void> CalibrationDocument::acceptable(bool toActivate) const
{
    if (sensorSerial.trimmed().isEmpty())
        return makeError(QStringLiteral("a calibration needs a sensor serial to be accepted"), QString(), 0,
                         QStringLiteral("sensor_serial"));
    if (elements.empty() && !voltageMatrix)
        return makeError(QStringLiteral("the calibration is empty: no element fits and no voltage matrix"));
    if (toActivate) {
        if (auto ok = effectiveVoltageMatrix(); !ok) {
            Error e = ok.error();
            e.message = QStringLiteral("cannot make this calibration active: ") + e.message;
            return e;
        }
    }
    return {};
}

bool CalibrationDocument::canConvert() const
{
    return effectiveVoltageMatrix().hasValue();
}

namespace {
/// Largest condition number of the volts → wrench matrix we accept. The thesis sensor's coupling
/// matrix has 52.6 (App. A, lengths in m) and its element slopes agree within a factor of two; a
/// matrix a thousand times worse amplifies the gauges' noise a thousand times more in some load
/// direction, and a singular one (a zero or repeated row, a slope of 1e-300) cannot see that
/// direction at all — the force limits would never trip on it.
constexpr double kMaxConditionNumber = 1e4;

Expected<std::pair<Matrix6, Vector6>> usable(const Matrix6 &c, const Vector6 &c0, const QString &field)
{
    if (!c.allFinite() || !c0.allFinite())
        return makeError(QStringLiteral("the volts → wrench matrix is not finite"), QString(), 0, field);
    const Eigen::JacobiSVD<Matrix6> svd(c);
    const auto sv = svd.singularValues();
    const double smallest = sv(5);
    const double condition = smallest > 0.0 ? sv(0) / smallest : std::numeric_limits<double>::infinity();
    if (!(condition <= kMaxConditionNumber))
        return makeError(
            QStringLiteral("the volts → wrench matrix is singular or nearly so (condition number "
                           "%1, at most %2 accepted): some loads would read as zero")
                .arg(condition, 0, 'g', 3)
                .arg(kMaxConditionNumber, 0, 'g', 3),
            QString(), 0, field);
    return std::make_pair(c, c0);
}
} // namespace

Expected<std::pair<Matrix6, Vector6>> CalibrationDocument::effectiveVoltageMatrix() const
{
    if (voltageMatrix)
        return usable(*voltageMatrix, voltageOffset, QStringLiteral("voltage_matrix"));
    if (!couplingMatrix)
        return makeError(
            QStringLiteral("the calibration has neither a coupling matrix (geometry) nor a voltage "
                           "matrix: it cannot turn voltages into a wrench"));
    Vector6 invSlope;
    Vector6 intercept;
    for (int e = 1; e <= 6; ++e) {
        const ElementFit *f = fit(e);
        if (!f)
            return makeError(QStringLiteral("the calibration has no fit for element %1").arg(e));
        if (f->slopeVPerN == 0.0 || !std::isfinite(f->slopeVPerN))
            return makeError(QStringLiteral("element %1 has a zero or non-finite slope").arg(e));
        invSlope(e - 1) = 1.0 / f->slopeVPerN;
        intercept(e - 1) = f->interceptV;
    }
    // W = M · diag(1/s) · (V - b) = C V + c0 with C = M diag(1/s), c0 = -C b.
    const Matrix6 c = *couplingMatrix * invSlope.asDiagonal();
    return usable(c, Vector6(-c * intercept), QStringLiteral("coupling_matrix"));
}

Expected<Wrench> CalibrationDocument::wrenchFromVolts(const std::array<double, 6> &volts) const
{
    auto cm = effectiveVoltageMatrix();
    if (!cm)
        return cm.error();
    Vector6 v;
    for (int i = 0; i < 6; ++i)
        v(i) = volts[static_cast<std::size_t>(i)];
    return Wrench::fromEigen(cm->first * v + cm->second);
}

QJsonObject CalibrationDocument::toJson() const
{
    QJsonObject o {{QStringLiteral("format"), kFormat},
                   {QStringLiteral("version"), 1},
                   {QStringLiteral("sensor_serial"), sensorSerial},
                   {QStringLiteral("technician"), technician},
                   {QStringLiteral("notes"), notes},
                   {QStringLiteral("date"), date.isValid() ? date.toUTC().toString(Qt::ISODate) : QString()},
                   {QStringLiteral("origin"), origin}};
    QJsonArray fits;
    for (const ElementFit &f : elements)
        fits.append(elementFitToJson(f, true));
    o.insert(QStringLiteral("elements"), fits);
    if (geometry)
        o.insert(QStringLiteral("geometry"), geometry->toJson());
    if (couplingMatrix)
        o.insert(QStringLiteral("coupling_matrix"), matrixToJson(*couplingMatrix));
    if (voltageMatrix) {
        o.insert(QStringLiteral("voltage_matrix"), matrixToJson(*voltageMatrix));
        QJsonArray off;
        for (int i = 0; i < 6; ++i)
            off.append(voltageOffset(i));
        o.insert(QStringLiteral("voltage_offset"), off);
    }
    if (axisMax) {
        QJsonObject m;
        for (std::size_t i = 0; i < 6; ++i)
            m.insert(QString::fromLatin1(Wrench::kAxisNames[i]), (*axisMax)[i]);
        o.insert(QStringLiteral("axis_max"), m);
    }
    return o;
}

Expected<CalibrationDocument> CalibrationDocument::fromJson(const QJsonObject &o, const QString &source)
{
    if (o.value(QStringLiteral("format")).toString() != kFormat)
        return makeError(QStringLiteral("is not a SplineCell calibration (expected \"%1\")").arg(kFormat),
                         source, 0, QStringLiteral("format"));
    if (o.value(QStringLiteral("version")).toInt() != 1)
        return makeError(QStringLiteral("version %1 is not supported (this build reads version 1)")
                             .arg(o.value(QStringLiteral("version")).toInt()),
                         source, 0, QStringLiteral("version"));
    CalibrationDocument d;
    d.sensorSerial = o.value(QStringLiteral("sensor_serial")).toString();
    d.technician = o.value(QStringLiteral("technician")).toString();
    d.notes = o.value(QStringLiteral("notes")).toString();
    d.origin = o.value(QStringLiteral("origin")).toString();
    const QString date = o.value(QStringLiteral("date")).toString();
    if (!date.isEmpty()) {
        d.date = QDateTime::fromString(date, Qt::ISODate);
        if (!d.date.isValid())
            return makeError(QStringLiteral("'%1' is not an ISO 8601 date").arg(date), source, 0,
                             QStringLiteral("date"));
    }
    std::array<bool, 6> seen {};
    const QJsonArray elements = o.value(QStringLiteral("elements")).toArray();
    for (qsizetype i = 0; i < elements.size(); ++i) {
        auto f = elementFitFromJson(elements.at(i).toObject(), source, i);
        if (!f)
            return f.error();
        const std::size_t k = static_cast<std::size_t>(f->element - 1);
        if (seen[k])
            return makeError(QStringLiteral("element %1 appears twice").arg(f->element), source, 0,
                             QStringLiteral("elements[%1].element").arg(i));
        seen[k] = true;
        d.elements.push_back(std::move(f).value());
    }
    if (o.contains(QStringLiteral("geometry"))) {
        auto g = SensorGeometry::fromJson(o.value(QStringLiteral("geometry")).toObject(), source);
        if (!g)
            return makeError(g.error().message, source, 0, QStringLiteral("geometry.") + g.error().field);
        d.geometry = std::move(g).value();
    }
    if (o.contains(QStringLiteral("coupling_matrix"))) {
        auto m = matrixFromJson(o.value(QStringLiteral("coupling_matrix")), source,
                                QStringLiteral("coupling_matrix"));
        if (!m)
            return m.error();
        d.couplingMatrix = *m;
    } else if (d.geometry) {
        d.couplingMatrix = CouplingMatrix::fromGeometry(*d.geometry).matrix();
    }
    if (o.contains(QStringLiteral("voltage_matrix"))) {
        auto m = matrixFromJson(o.value(QStringLiteral("voltage_matrix")), source,
                                QStringLiteral("voltage_matrix"));
        if (!m)
            return m.error();
        d.voltageMatrix = *m;
        const QJsonArray off = o.value(QStringLiteral("voltage_offset")).toArray();
        if (!off.isEmpty() && off.size() != 6)
            return makeError(QStringLiteral("must have 6 numbers"), source, 0,
                             QStringLiteral("voltage_offset"));
        for (int i = 0; i < off.size(); ++i)
            d.voltageOffset(i) = off.at(i).toDouble();
    }
    if (o.contains(QStringLiteral("axis_max"))) {
        const QJsonObject m = o.value(QStringLiteral("axis_max")).toObject();
        AxisValues a {};
        for (std::size_t i = 0; i < 6; ++i) {
            const QJsonValue v = m.value(QString::fromLatin1(Wrench::kAxisNames[i]));
            if (!v.isDouble())
                return makeError(QStringLiteral("missing or not a number"), source, 0,
                                 QStringLiteral("axis_max.") + QString::fromLatin1(Wrench::kAxisNames[i]));
            a[i] = v.toDouble();
        }
        d.axisMax = a;
    }
    return d;
}

Expected<CalibrationDocument> CalibrationDocument::loadFile(const QString &path)
{
    return JsonFile::read(path, &CalibrationDocument::fromJson);
}

Expected<void> CalibrationDocument::saveFile(const QString &path) const
{
    // QSaveFile: a crash or a full disk never leaves a half-written calibration behind.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(QStringLiteral("cannot write: ") + file.errorString(), path);
    file.write(QJsonDocument(toJson()).toJson(QJsonDocument::Indented));
    if (!file.commit())
        return makeError(QStringLiteral("cannot write: ") + file.errorString(), path);
    return {};
}

} // namespace sc::calibration
