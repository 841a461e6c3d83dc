#include "calibration/CalibrationReport.h"

#include "calibration/CalibrationDocument.h"
#include "calibration/Units.h"

#include <cmath>

namespace sc::calibration {

namespace {

QString axisName(std::size_t i)
{
    return QString::fromLatin1(Wrench::kAxisNames[i]);
}

QJsonValue num(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QString rowsText(const Matrix6 &m, int precision)
{
    QString out;
    for (int r = 0; r < 6; ++r) {
        out += QStringLiteral("  %1").arg(axisName(static_cast<std::size_t>(r)), -3);
        for (int c = 0; c < 6; ++c)
            out += QStringLiteral(" %1").arg(m(r, c), 11, 'g', precision);
        if (r < 5)
            out += QLatin1Char('\n');
    }
    return out;
}

QString axesText(const AxisValues &v, int precision)
{
    QStringList parts;
    for (std::size_t i = 0; i < 6; ++i)
        parts << QStringLiteral("%1 %2").arg(axisName(i)).arg(v[i], 0, 'g', precision);
    return parts.join(QStringLiteral(", "));
}

} // namespace

QJsonArray CalibrationReport::matrix(const Matrix6 &m)
{
    QJsonArray rows;
    for (int r = 0; r < 6; ++r) {
        QJsonArray row;
        for (int c = 0; c < 6; ++c)
            row.append(num(m(r, c)));
        rows.append(row);
    }
    return rows;
}

QJsonObject CalibrationReport::axes(const AxisValues &v)
{
    QJsonObject o;
    for (std::size_t i = 0; i < 6; ++i)
        o.insert(axisName(i), num(v[i]));
    return o;
}

QJsonObject CalibrationReport::elements(const std::vector<ElementFit> &fits, bool withPoints)
{
    QJsonArray list;
    QJsonArray failing;
    for (const ElementFit &f : fits) {
        list.append(elementFitToJson(f, withPoints));
        if (!f.withinTolerance)
            failing.append(f.element);
    }
    return QJsonObject {
        {QStringLiteral("elements"), list},
        {QStringLiteral("failing_elements"), failing},
        {QStringLiteral("outlier_rule"),
         QStringLiteral(
             "|externally studentised residual| > outlier_threshold (default: Bonferroni critical value of "
             "Student's t, n-3 degrees of freedom, family-wise 5 %)")},
        {QStringLiteral("full_scale_rule"), QStringLiteral("full-scale output = |slope| x largest |load|")}};
}

QStringList CalibrationReport::elementsText(const std::vector<ElementFit> &fits)
{
    QStringList out;
    out << QStringLiteral(
        "element  slope V/N    slope V/kgf  intercept V   R²        SE V      max dev %FS  hyst %FS  "
        "tolerance  outliers (rows)");
    for (const ElementFit &f : fits) {
        QStringList outliers;
        for (int r : f.outliers)
            outliers << QString::number(r);
        out << QStringLiteral("%1  %2  %3  %4  %5  %6  %7  %8  %9  %10")
                   .arg(f.element, 7)
                   .arg(f.slopeVPerN, 11, 'g', 6)
                   .arg(f.slopeVPerN * units::kNewtonPerKgf, 11, 'g', 6)
                   .arg(f.interceptV, 11, 'f', 5)
                   .arg(f.r2, 8, 'f', 6)
                   .arg(f.standardError, 8, 'f', 5)
                   .arg(f.maxDeviationPctFs, 11, 'f', 3)
                   .arg(f.hasHysteresis() ? QString::number(f.hysteresisPctFs, 'f', 3) : QStringLiteral("-"),
                        8)
                   .arg(f.withinTolerance ? QStringLiteral("ok") : QStringLiteral("FAILS"), 9)
                   .arg(outliers.isEmpty() ? QStringLiteral("-") : outliers.join(QLatin1Char(' ')));
    }
    QStringList failing;
    for (const ElementFit &f : fits)
        if (!f.withinTolerance)
            failing << QString::number(f.element);
    if (!fits.empty())
        out << QStringLiteral("tolerance %1 % FS; %2")
                   .arg(fits.front().tolerancePctFs)
                   .arg(
                       failing.isEmpty()
                           ? QStringLiteral("every element is within it")
                           : QStringLiteral("element(s) %1 fail it").arg(failing.join(QStringLiteral(", "))));
    if (!fits.empty() && std::isfinite(fits.front().outlierThreshold))
        out << QStringLiteral("outlier rule: |externally studentised residual| > %1 (rows are 0-based)")
                   .arg(fits.front().outlierThreshold, 0, 'f', 2);
    return out;
}

QJsonObject CalibrationReport::coupling(const SensorGeometry &g)
{
    const CouplingMatrix m = CouplingMatrix::fromGeometry(g);
    QJsonObject o {
        {QStringLiteral("name"), g.name()},
        {QStringLiteral("matrix"), matrix(m.matrix())},
        {QStringLiteral("matrix_units"),
         QStringLiteral("rows Fx,Fy,Fz,Mx,My,Mz; columns elements 1-6; force rows dimensionless, moment rows "
                        "N·m per N")},
        {QStringLiteral("condition_number"), num(m.conditionNumber())},
        {QStringLiteral("condition_number_length_unit"), QStringLiteral("m")},
        {QStringLiteral("condition_number_mm"), num(m.conditionNumberMillimetres())},
        {QStringLiteral("rank"), m.rank()}};
    if (auto inv = m.inverse())
        o.insert(QStringLiteral("inverse"), matrix(*inv));
    if (g.elementLimitN() > 0.0) {
        if (auto range = m.axisRange(g.elementLimitN()))
            o.insert(QStringLiteral("axis_range"), axes(*range));
        o.insert(QStringLiteral("element_limit_N"), g.elementLimitN());
    } else {
        o.insert(QStringLiteral("axis_range"), QJsonValue(QJsonValue::Null));
    }
    if (g.elementResolutionN() > 0.0) {
        o.insert(QStringLiteral("axis_resolution"), axes(m.axisResolution(g.elementResolutionN())));
        o.insert(QStringLiteral("element_resolution_N"), g.elementResolutionN());
    } else {
        o.insert(QStringLiteral("axis_resolution"), QJsonValue(QJsonValue::Null));
    }
    o.insert(QStringLiteral("axis_range_rule"),
             QStringLiteral(
                 "element limit / max_i |inverse(i, axis)|: the load on one axis at which the most loaded "
                 "element reaches its limit"));
    o.insert(QStringLiteral("axis_resolution_rule"),
             QStringLiteral("sum_i |M(axis, i)| x element resolution (worst case, as Tables II, IIA, III)"));
    if (const auto &p = g.parameters()) {
        const Matrix6 a50 = CouplingMatrix::closedFormA50(*p, g.impliedRodLengthM());
        const Matrix6 a50Printed = CouplingMatrix::closedFormA50(*p, p->rodLengthM);
        o.insert(
            QStringLiteral("closed_form_a50"),
            QJsonObject {{QStringLiteral("max_abs_difference"), (m.matrix() - a50).cwiseAbs().maxCoeff()},
                         {QStringLiteral("max_abs_difference_with_printed_L"),
                          (m.matrix() - a50Printed).cwiseAbs().maxCoeff()},
                         {QStringLiteral("rod_length_implied_mm"), units::toMm(g.impliedRodLengthM())},
                         {QStringLiteral("rod_length_printed_mm"), units::toMm(p->rodLengthM)},
                         {QStringLiteral("rod_angle_implied_deg"), units::toDeg(g.impliedRodAngleRad())},
                         {QStringLiteral("rod_angle_printed_deg"), units::toDeg(p->rodAngleRad)}});
    }
    if (!g.reference().isEmpty())
        o.insert(QStringLiteral("reference"), g.reference());
    return o;
}

QStringList CalibrationReport::couplingText(const SensorGeometry &g)
{
    const CouplingMatrix m = CouplingMatrix::fromGeometry(g);
    QStringList out;
    out << QStringLiteral("%1: coupling matrix M (wrench = M · element forces; moment rows in N·m per N)")
               .arg(g.name().isEmpty() ? QStringLiteral("geometry") : g.name());
    out << rowsText(m.matrix(), 6);
    out << QStringLiteral("condition number %1 (lengths in m); %2 with lengths in mm")
               .arg(m.conditionNumber(), 0, 'g', 5)
               .arg(m.conditionNumberMillimetres(), 0, 'g', 5);
    if (g.elementLimitN() > 0.0) {
        if (auto range = m.axisRange(g.elementLimitN()))
            out << QStringLiteral("axis range (element limit %1 N): %2")
                       .arg(g.elementLimitN())
                       .arg(axesText(*range, 4));
    }
    if (g.elementResolutionN() > 0.0)
        out << QStringLiteral("axis resolution (element resolution %1 N): %2")
                   .arg(g.elementResolutionN())
                   .arg(axesText(m.axisResolution(g.elementResolutionN()), 3));
    if (const auto &p = g.parameters()) {
        const Matrix6 a50 = CouplingMatrix::closedFormA50(*p, g.impliedRodLengthM());
        out << QStringLiteral(
                   "closed form A50: max |M - A50| = %1 (rod length %2 mm from R, H, d; printed %3 mm)")
                   .arg((m.matrix() - a50).cwiseAbs().maxCoeff(), 0, 'g', 3)
                   .arg(units::toMm(g.impliedRodLengthM()), 0, 'f', 2)
                   .arg(units::toMm(p->rodLengthM));
    }
    return out;
}

QJsonObject CalibrationReport::check(const CheckResult &r)
{
    QJsonObject errors;
    QJsonObject cross;
    for (std::size_t a = 0; a < 6; ++a) {
        errors.insert(axisName(a),
                      QJsonObject {{QStringLiteral("max"), num(r.maxErrorPctFs[a])},
                                   {QStringLiteral("rms"), num(r.rmsErrorPctFs[a])}});
        cross.insert(axisName(a), axes(r.crossTalkPctFs[a]));
    }
    QJsonArray cases;
    for (const CaseCheck &c : r.cases) {
        cases.append(QJsonObject {
            {QStringLiteral("line"), c.line},
            {QStringLiteral("applied"), axes(c.applied.v)},
            {QStringLiteral("measured"), axes(c.measured.v)},
            {QStringLiteral("error_pct_fs"), axes(c.errorPctFs)},
            {QStringLiteral("dominant_axis"),
             c.dominantAxis >= 0 ? axisName(static_cast<std::size_t>(c.dominantAxis)) : QString()}});
    }
    const FittedMatrix &f = r.fitted;
    QJsonObject fitted {{QStringLiteral("possible"), f.possible},
                        {QStringLiteral("reason"), f.reason},
                        {QStringLiteral("rank"), f.rank},
                        {QStringLiteral("design_condition_number"), num(f.conditionNumber)},
                        {QStringLiteral("geometric_matrix"), matrix(f.geometric)}};
    if (f.possible) {
        QJsonArray offset;
        for (int i = 0; i < 6; ++i)
            offset.append(f.offset(i));
        fitted.insert(QStringLiteral("matrix"), matrix(f.matrix));
        fitted.insert(QStringLiteral("offset"), offset);
        fitted.insert(QStringLiteral("relative_difference"), num(f.relativeDifference));
        fitted.insert(QStringLiteral("max_error_pct_fs"), axes(f.maxErrorPctFs));
    }
    return QJsonObject {
        {QStringLiteral("cases"), static_cast<int>(r.cases.size())},
        {QStringLiteral("full_scale"), axes(r.fullScale)},
        {QStringLiteral("full_scale_source"), r.fullScaleSource},
        {QStringLiteral("axis_error_pct_fs"), errors},
        {QStringLiteral("cross_talk_pct_fs"), cross},
        {QStringLiteral("cross_talk_rule"),
         QStringLiteral("cross_talk_pct_fs[A][B]: largest |error on B| (% of B's full scale) over the "
                        "cases whose dominant load is on A; null when no case loads A")},
        {QStringLiteral("load_cases"), cases},
        {QStringLiteral("fitted_matrix"), fitted}};
}

QStringList CalibrationReport::checkText(const CheckResult &r)
{
    QStringList out;
    out << QStringLiteral("%1 load cases; full scale (%2): %3")
               .arg(r.cases.size())
               .arg(r.fullScaleSource)
               .arg(axesText(r.fullScale, 4));
    out << QStringLiteral("axis  max error %FS  rms error %FS");
    for (std::size_t a = 0; a < 6; ++a)
        out << QStringLiteral("%1  %2  %3")
                   .arg(axisName(a), -4)
                   .arg(r.maxErrorPctFs[a], 13, 'f', 3)
                   .arg(r.rmsErrorPctFs[a], 13, 'f', 3);
    out << QStringLiteral("cross-talk %FS (row: dominant load, column: response)");
    QString head = QStringLiteral("      ");
    for (std::size_t b = 0; b < 6; ++b)
        head += QStringLiteral("%1").arg(axisName(b), 9);
    out << head;
    for (std::size_t a = 0; a < 6; ++a) {
        QString line = QStringLiteral("  %1").arg(axisName(a), -4);
        for (std::size_t b = 0; b < 6; ++b)
            line += std::isnan(r.crossTalkPctFs[a][b])
                ? QStringLiteral("%1").arg(QStringLiteral("-"), 9)
                : QStringLiteral("%1").arg(r.crossTalkPctFs[a][b], 9, 'f', 3);
        out << line;
    }
    if (r.fitted.possible) {
        out << QStringLiteral("fitted 6×6 matrix (W = C·V + c0; %1):").arg(r.fitted.reason);
        out << rowsText(r.fitted.matrix, 6);
        out << QStringLiteral("relative difference from the geometric matrix: %1 %")
                   .arg(100.0 * r.fitted.relativeDifference, 0, 'f', 3);
        out << QStringLiteral("fitted matrix max error %FS: %1").arg(axesText(r.fitted.maxErrorPctFs, 3));
    } else {
        out << QStringLiteral("no fitted matrix: %1").arg(r.fitted.reason);
    }
    return out;
}

QJsonObject CalibrationReport::ati(const AtiCalibration &cal)
{
    QJsonObject o {{QStringLiteral("serial"), cal.serial},
                   {QStringLiteral("body_style"), cal.bodyStyle},
                   {QStringLiteral("family"), cal.family},
                   {QStringLiteral("part_number"), cal.partNumber},
                   {QStringLiteral("cal_date"), cal.calDate},
                   {QStringLiteral("force_units"), cal.forceUnits},
                   {QStringLiteral("torque_units"), cal.torqueUnits},
                   {QStringLiteral("dist_units"), cal.distUnits},
                   {QStringLiteral("matrix_source"), cal.matrixSource},
                   {QStringLiteral("matrix"), matrix(cal.matrix)},
                   {QStringLiteral("max"), axes(cal.max)},
                   {QStringLiteral("matrix_si"), matrix(cal.siMatrix())},
                   {QStringLiteral("max_si"), axes(cal.siMax())}};
    if (cal.basicTransform) {
        const auto &t = *cal.basicTransform;
        o.insert(QStringLiteral("basic_transform"),
                 QJsonObject {{QStringLiteral("Dx"), t[0]},
                              {QStringLiteral("Dy"), t[1]},
                              {QStringLiteral("Dz"), t[2]},
                              {QStringLiteral("Rx"), t[3]},
                              {QStringLiteral("Ry"), t[4]},
                              {QStringLiteral("Rz"), t[5]}});
    }
    return o;
}

QStringList CalibrationReport::atiText(const AtiCalibration &cal)
{
    QStringList out;
    out << QStringLiteral("ATI sensor %1 (%2, %3), calibrated %4; units %5, %6, %7; matrix from %8")
               .arg(cal.serial, cal.bodyStyle, cal.partNumber, cal.calDate, cal.forceUnits, cal.torqueUnits,
                    cal.distUnits, cal.matrixSource);
    out << rowsText(cal.matrix, 6);
    out << QStringLiteral("max: %1").arg(axesText(cal.max, 6));
    if (cal.basicTransform) {
        const auto &t = *cal.basicTransform;
        out << QStringLiteral("basic transform: D = (%1, %2, %3) %4, R = (%5, %6, %7) deg")
                   .arg(t[0])
                   .arg(t[1])
                   .arg(t[2])
                   .arg(cal.distUnits)
                   .arg(t[3])
                   .arg(t[4])
                   .arg(t[5]);
    }
    return out;
}

} // namespace sc::calibration
