#include "calibration/SensorGeometry.h"

#include "calibration/JsonFile.h"
#include "calibration/Units.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <utility>

namespace sc::calibration {

namespace {

const QString kFormat = QStringLiteral("splinecell-sensor-geometry");

/// A required positive (or non-negative) number under @p key.
Expected<double> number(const QJsonObject &o, const QString &key, const QString &source, bool positive,
                        const QString &prefix = {})
{
    const QString field = prefix.isEmpty() ? key : prefix + QLatin1Char('.') + key;
    if (!o.contains(key))
        return makeError(QStringLiteral("missing"), source, 0, field);
    const QJsonValue v = o.value(key);
    if (!v.isDouble())
        return makeError(QStringLiteral("is not a number"), source, 0, field);
    const double d = v.toDouble();
    if (!std::isfinite(d))
        return makeError(QStringLiteral("is not finite"), source, 0, field);
    if (positive && d <= 0.0)
        return makeError(QStringLiteral("must be greater than zero (is %1)").arg(d), source, 0, field);
    if (!positive && d < 0.0)
        return makeError(QStringLiteral("must not be negative (is %1)").arg(d), source, 0, field);
    return d;
}

Expected<Eigen::Vector3d> point(const QJsonValue &v, double toMetre, const QString &source,
                                const QString &field)
{
    if (!v.isArray() || v.toArray().size() != 3)
        return makeError(QStringLiteral("must be an array of three numbers [x, y, z]"), source, 0, field);
    const QJsonArray a = v.toArray();
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) {
        if (!a.at(i).isDouble() || !std::isfinite(a.at(i).toDouble()))
            return makeError(QStringLiteral("coordinate %1 is not a finite number").arg(i + 1), source, 0,
                             field);
        p(i) = a.at(i).toDouble() * toMetre;
        if (!(std::abs(p(i)) <= SensorGeometry::kMaxCoordinateM))
            return makeError(QStringLiteral("coordinate %1 is %2 m from the sensor origin, beyond ±%3 m")
                                 .arg(i + 1)
                                 .arg(p(i), 0, 'g', 6)
                                 .arg(SensorGeometry::kMaxCoordinateM, 0, 'g', 3),
                             source, 0, field);
    }
    return p;
}

QJsonArray toMmArray(const Eigen::Vector3d &p)
{
    return QJsonArray {units::toMm(p.x()), units::toMm(p.y()), units::toMm(p.z())};
}

} // namespace

SensorGeometry SensorGeometry::fromParameters(const ThesisGeometryParameters &p)
{
    // App. A, Figs. A1–A6 and A33: rod 1 meets the top plate at (R - d/2, -d·√3/2) and leans
    // along the horizontal direction 60°; rod 2 is its mirror in the X axis. Rods 3–4 and 5–6 are
    // the pair 1–2 turned by 120° and 240°. The horizontal projection of a rod is R - 2d and the
    // vertical one H (A2: cos = (R-2d)/L, sin = h/L); the base plate lies H below the top one.
    const double s3 = std::sqrt(3.0);
    const double r = p.radiusM;
    const double d = p.offsetM;
    const double span = r - 2.0 * d;
    const Eigen::Vector3d p1(r - d / 2.0, -d * s3 / 2.0, 0.0);
    const Eigen::Vector3d p2(r - d / 2.0, d * s3 / 2.0, 0.0);
    const Eigen::Vector3d h1(0.5, s3 / 2.0, 0.0);
    const Eigen::Vector3d h2(0.5, -s3 / 2.0, 0.0);

    SensorGeometry g;
    for (int pair = 0; pair < 3; ++pair) {
        const Eigen::Matrix3d rot
            = Eigen::AngleAxisd(pair * 2.0 * units::kPi / 3.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const std::size_t i = static_cast<std::size_t>(2 * pair);
        g.m_top[i] = rot * p1;
        g.m_top[i + 1] = rot * p2;
        g.m_base[i] = g.m_top[i] - span * (rot * h1) - p.heightM * Eigen::Vector3d::UnitZ();
        g.m_base[i + 1] = g.m_top[i + 1] - span * (rot * h2) - p.heightM * Eigen::Vector3d::UnitZ();
    }
    g.m_parameters = p;
    return g;
}

Expected<SensorGeometry> SensorGeometry::fromPoints(const Points &top, const Points &base)
{
    SensorGeometry g;
    for (std::size_t i = 0; i < kElements; ++i) {
        if (!top[i].allFinite() || !base[i].allFinite())
            return makeError(
                QStringLiteral("rod %1 has a coordinate that is not a finite number").arg(i + 1));
        if (!(top[i].cwiseAbs().maxCoeff() <= kMaxCoordinateM)
            || !(base[i].cwiseAbs().maxCoeff() <= kMaxCoordinateM))
            return makeError(QStringLiteral("rod %1 has a coordinate beyond ±%2 m from the sensor origin")
                                 .arg(i + 1)
                                 .arg(kMaxCoordinateM, 0, 'g', 3));
        // stableNorm: the plain norm squares the components and overflows for huge ones.
        if ((top[i] - base[i]).stableNorm() < 1e-9)
            return makeError(
                QStringLiteral("rod %1 has zero length (top and base points coincide)").arg(i + 1));
    }
    g.m_top = top;
    g.m_base = base;
    return g;
}

Eigen::Vector3d SensorGeometry::direction(int i) const
{
    const std::size_t k = static_cast<std::size_t>(i);
    return (m_top[k] - m_base[k]).stableNormalized();
}

double SensorGeometry::rodLength(int i) const
{
    const std::size_t k = static_cast<std::size_t>(i);
    return (m_top[k] - m_base[k]).stableNorm();
}

double SensorGeometry::impliedRodLengthM() const
{
    if (!m_parameters)
        return rodLength(0);
    const double span = m_parameters->radiusM - 2.0 * m_parameters->offsetM;
    return std::hypot(span, m_parameters->heightM);
}

double SensorGeometry::impliedRodAngleRad() const
{
    if (!m_parameters) {
        const Eigen::Vector3d u = direction(0);
        return std::atan2(std::abs(u.z()), std::hypot(u.x(), u.y()));
    }
    const double span = m_parameters->radiusM - 2.0 * m_parameters->offsetM;
    return std::atan2(m_parameters->heightM, span);
}

Expected<SensorGeometry> SensorGeometry::fromJsonFile(const QString &path)
{
    return JsonFile::read(path, &SensorGeometry::fromJson);
}

Expected<SensorGeometry> SensorGeometry::fromJson(const QJsonObject &o, const QString &source)
{
    if (o.value(QStringLiteral("format")).toString() != kFormat)
        return makeError(QStringLiteral("is not a sensor geometry (expected \"%1\")").arg(kFormat), source, 0,
                         QStringLiteral("format"));
    // "version" is the document format's (toJson writes 1), not the sensor's: the version-2
    // sensor's file is a version-1 document.
    if (!o.contains(QStringLiteral("version")))
        return makeError(QStringLiteral("missing (the document format version, 1)"), source, 0,
                         QStringLiteral("version"));
    if (const QJsonValue version = o.value(QStringLiteral("version"));
        !version.isDouble() || version.toDouble() != kFormatVersion)
        return makeError(QStringLiteral("%1 is not a geometry format this build reads (it reads version %2)")
                             .arg(version.isDouble() ? QString::number(version.toDouble())
                                                     : QStringLiteral("a non-number"))
                             .arg(kFormatVersion),
                         source, 0, QStringLiteral("version"));
    const QString unit = o.value(QStringLiteral("length_unit")).toString();
    const auto toMetre = units::lengthFactorToMetre(unit);
    if (!toMetre)
        return makeError(QStringLiteral("unknown length unit '%1' (use m, mm or in)").arg(unit), source, 0,
                         QStringLiteral("length_unit"));

    SensorGeometry g;
    const bool hasParameters = o.contains(QStringLiteral("parameters"));
    const bool hasRods = o.contains(QStringLiteral("rods"));
    if (hasParameters == hasRods)
        return makeError(QStringLiteral("give either \"parameters\" (R, H, d, L, rod_angle_deg) or \"rods\" "
                                        "(six top/base points), not %1")
                             .arg(hasParameters ? QStringLiteral("both") : QStringLiteral("neither")),
                         source);
    if (hasParameters) {
        const QJsonObject p = o.value(QStringLiteral("parameters")).toObject();
        const QString pre = QStringLiteral("parameters");
        ThesisGeometryParameters tp;
        auto r = number(p, QStringLiteral("R"), source, true, pre);
        if (!r)
            return r.error();
        auto h = number(p, QStringLiteral("H"), source, true, pre);
        if (!h)
            return h.error();
        auto d = number(p, QStringLiteral("d"), source, false, pre);
        if (!d)
            return d.error();
        auto l = number(p, QStringLiteral("L"), source, true, pre);
        if (!l)
            return l.error();
        auto a = number(p, QStringLiteral("rod_angle_deg"), source, true, pre);
        if (!a)
            return a.error();
        tp.radiusM = *r * *toMetre;
        tp.heightM = *h * *toMetre;
        tp.offsetM = *d * *toMetre;
        tp.rodLengthM = *l * *toMetre;
        const std::array<std::pair<double, const char *>, 4> lengths {
            {{tp.radiusM, "R"}, {tp.heightM, "H"}, {tp.offsetM, "d"}, {tp.rodLengthM, "L"}}};
        for (const auto &[metres, key] : lengths)
            if (!(metres <= kMaxCoordinateM))
                return makeError(QStringLiteral("%1 m is beyond the %2 m a sensor dimension may be")
                                     .arg(metres, 0, 'g', 6)
                                     .arg(kMaxCoordinateM, 0, 'g', 3),
                                 source, 0, pre + QLatin1Char('.') + QLatin1String(key));
        tp.rodAngleRad = units::deg(*a);
        if (tp.radiusM - 2.0 * tp.offsetM <= 0.0)
            return makeError(QStringLiteral("R - 2d must be positive (the rods' horizontal projection)"),
                             source, 0, QStringLiteral("parameters.d"));
        g = fromParameters(tp);
        // L and the rod angle are printed alongside R, H, d, which alone place the rods: a
        // typing error in one of the five shows as rods that do not have the printed length or
        // angle. The tolerances admit the thesis' own rounding (version 1: 102.74 mm / 75.3°
        // against the printed 103 mm / 74.8°).
        for (int i = 0; i < kElements; ++i) {
            const double length = g.rodLength(i);
            if (std::abs(length - tp.rodLengthM) > kRodLengthTolerance * tp.rodLengthM)
                return makeError(
                    QStringLiteral("rod %1 is %2 %3 long between its attachment points (from R, H "
                                   "and d), but L is %4 %3: more than %5 % apart")
                        .arg(i + 1)
                        .arg(length / *toMetre, 0, 'g', 5)
                        .arg(unit)
                        .arg(*l)
                        .arg(100.0 * kRodLengthTolerance),
                    source, 0, pre + QStringLiteral(".L"));
            const Eigen::Vector3d u = g.direction(i);
            const double angleDeg = units::toDeg(std::atan2(std::abs(u.z()), std::hypot(u.x(), u.y())));
            if (std::abs(angleDeg - *a) > kRodAngleToleranceDeg)
                return makeError(QStringLiteral("rod %1 leans at %2° from the plate plane (from R, H and d), "
                                                "but rod_angle_deg is %3°: more than %4° apart")
                                     .arg(i + 1)
                                     .arg(angleDeg, 0, 'f', 2)
                                     .arg(*a)
                                     .arg(kRodAngleToleranceDeg),
                                 source, 0, pre + QStringLiteral(".rod_angle_deg"));
        }
    } else {
        const QJsonValue rodsValue = o.value(QStringLiteral("rods"));
        if (!rodsValue.isArray() || rodsValue.toArray().size() != kElements)
            return makeError(QStringLiteral("must be an array of six rods"), source, 0,
                             QStringLiteral("rods"));
        Points top {};
        Points base {};
        std::array<bool, kElements> seen {};
        const QJsonArray rods = rodsValue.toArray();
        for (int i = 0; i < kElements; ++i) {
            const QJsonObject rod = rods.at(i).toObject();
            const QString field = QStringLiteral("rods[%1]").arg(i);
            const int element = rod.value(QStringLiteral("element")).toInt(0);
            if (element < 1 || element > kElements)
                return makeError(QStringLiteral("\"element\" must be 1..6"), source, 0,
                                 field + QStringLiteral(".element"));
            const std::size_t k = static_cast<std::size_t>(element - 1);
            if (seen[k])
                return makeError(QStringLiteral("element %1 appears twice").arg(element), source, 0,
                                 field + QStringLiteral(".element"));
            seen[k] = true;
            auto t
                = point(rod.value(QStringLiteral("top")), *toMetre, source, field + QStringLiteral(".top"));
            if (!t)
                return t.error();
            auto b
                = point(rod.value(QStringLiteral("base")), *toMetre, source, field + QStringLiteral(".base"));
            if (!b)
                return b.error();
            top[k] = *t;
            base[k] = *b;
        }
        auto built = fromPoints(top, base);
        if (!built)
            return makeError(built.error().message, source, 0, QStringLiteral("rods"));
        g = std::move(built).value();
    }

    if (o.contains(QStringLiteral("element_limit_N"))) {
        auto lim = number(o, QStringLiteral("element_limit_N"), source, true);
        if (!lim)
            return lim.error();
        g.m_elementLimitN = *lim;
    }
    if (o.contains(QStringLiteral("element_resolution_N"))) {
        auto res = number(o, QStringLiteral("element_resolution_N"), source, true);
        if (!res)
            return res.error();
        g.m_elementResolutionN = *res;
    }
    g.m_name = o.value(QStringLiteral("name")).toString();
    g.m_source = o.value(QStringLiteral("source")).toString();
    g.m_reference = o.value(QStringLiteral("reference")).toObject();
    return g;
}

QJsonObject SensorGeometry::toJson() const
{
    QJsonObject o {{QStringLiteral("format"), kFormat},
                   {QStringLiteral("version"), kFormatVersion},
                   {QStringLiteral("name"), m_name},
                   {QStringLiteral("source"), m_source},
                   {QStringLiteral("length_unit"), QStringLiteral("mm")}};
    if (m_parameters) {
        o.insert(QStringLiteral("parameters"),
                 QJsonObject {{QStringLiteral("R"), units::toMm(m_parameters->radiusM)},
                              {QStringLiteral("H"), units::toMm(m_parameters->heightM)},
                              {QStringLiteral("d"), units::toMm(m_parameters->offsetM)},
                              {QStringLiteral("L"), units::toMm(m_parameters->rodLengthM)},
                              {QStringLiteral("rod_angle_deg"), units::toDeg(m_parameters->rodAngleRad)}});
    } else {
        QJsonArray rods;
        for (int i = 0; i < kElements; ++i) {
            const std::size_t k = static_cast<std::size_t>(i);
            rods.append(QJsonObject {{QStringLiteral("element"), i + 1},
                                     {QStringLiteral("top"), toMmArray(m_top[k])},
                                     {QStringLiteral("base"), toMmArray(m_base[k])}});
        }
        o.insert(QStringLiteral("rods"), rods);
    }
    if (m_elementLimitN > 0.0)
        o.insert(QStringLiteral("element_limit_N"), m_elementLimitN);
    if (m_elementResolutionN > 0.0)
        o.insert(QStringLiteral("element_resolution_N"), m_elementResolutionN);
    if (!m_reference.isEmpty())
        o.insert(QStringLiteral("reference"), m_reference);
    return o;
}

} // namespace sc::calibration
