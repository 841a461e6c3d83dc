#include "core/learning/TuningProfileJson.h"

#include "calibration/JsonFile.h"
#include "core/learning/TuningProfileValidator.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QSet>

#include <cmath>
#include <limits>
#include <optional>

namespace sc::core::learning {

using calibration::Error;
using calibration::Expected;
using calibration::makeError;
namespace units = calibration::units;

namespace {

const QString kFormat = QStringLiteral("splinecell-tuning-profile");
constexpr double kToMm = 1.0 / units::kMetrePerMm;
constexpr double kToDeg = 1.0 / units::kRadPerDeg;

QString axisName(std::size_t a)
{
    return QString::fromLatin1(calibration::Wrench::kAxisNames[a]);
}

/// Unit conversion leaves 0.49999999999999994 for 0.5; twelve digits are far below any resolution.
double clean(double v)
{
    return QString::number(v, 'g', 12).toDouble();
}

template<std::size_t N> QJsonArray toArray(const std::array<double, N> &a)
{
    QJsonArray out;
    for (double v : a)
        out.append(v);
    return out;
}

/// Strict reader of one JSON object: remembers the first problem, with the field's path.
class Reader
{
public:
    Reader(const QJsonObject &object, QString path, std::optional<Error> *error, const QString &source)
        : m_object(object)
        , m_path(std::move(path))
        , m_error(error)
        , m_source(source)
    { }

    bool failed() const { return m_error->has_value(); }

    void fail(const QString &field, const QString &message)
    {
        if (!failed())
            *m_error = makeError(message, m_source, 0, field);
    }
    QString field(const QString &key) const
    {
        return m_path.isEmpty() ? key : m_path + QLatin1Char('.') + key;
    }

    /// Refuses keys not in @p known (typos must not silently fall back to defaults).
    void onlyKeys(const QStringList &known)
    {
        for (auto it = m_object.begin(); it != m_object.end(); ++it) {
            if (!known.contains(it.key()))
                fail(field(it.key()), QStringLiteral("unknown field"));
        }
    }

    QJsonValue value(const QString &key)
    {
        const QJsonValue v = m_object.value(key);
        if (v.isUndefined())
            fail(field(key), QStringLiteral("missing"));
        return v;
    }
    double number(const QString &key, double scale = 1.0)
    {
        const QJsonValue v = value(key);
        if (!v.isUndefined() && !v.isDouble())
            fail(field(key), QStringLiteral("must be a number"));
        return v.toDouble() * scale;
    }
    int integer(const QString &key)
    {
        const double d = number(key);
        if (failed())
            return 0;
        // Range first: converting an out-of-range double to an integer is undefined behaviour.
        if (!std::isfinite(d) || d < static_cast<double>(std::numeric_limits<int>::min())
            || d > static_cast<double>(std::numeric_limits<int>::max())) {
            fail(field(key),
                 QStringLiteral("must be a whole number between %1 and %2")
                     .arg(std::numeric_limits<int>::min())
                     .arg(std::numeric_limits<int>::max()));
            return 0;
        }
        if (d != std::trunc(d)) {
            fail(field(key), QStringLiteral("must be a whole number"));
            return 0;
        }
        return static_cast<int>(d);
    }
    QString string(const QString &key)
    {
        const QJsonValue v = value(key);
        if (!v.isUndefined() && !v.isString())
            fail(field(key), QStringLiteral("must be a string"));
        return v.toString();
    }
    bool boolean(const QString &key)
    {
        const QJsonValue v = value(key);
        if (!v.isUndefined() && !v.isBool())
            fail(field(key), QStringLiteral("must be true or false"));
        return v.toBool();
    }
    Reader object(const QString &key)
    {
        const QJsonValue v = value(key);
        if (!v.isUndefined() && !v.isObject())
            fail(field(key), QStringLiteral("must be an object"));
        return Reader(v.toObject(), field(key), m_error, m_source);
    }
    template<std::size_t N> std::array<double, N> numbers(const QString &key)
    {
        std::array<double, N> out {};
        const QJsonValue v = value(key);
        if (v.isUndefined())
            return out;
        if (!v.isArray() || v.toArray().size() != static_cast<qsizetype>(N)) {
            fail(field(key), QStringLiteral("must be an array of %1 numbers").arg(N));
            return out;
        }
        const QJsonArray a = v.toArray();
        for (std::size_t i = 0; i < N; ++i) {
            if (!a.at(static_cast<qsizetype>(i)).isDouble())
                fail(QStringLiteral("%1[%2]").arg(field(key)).arg(i), QStringLiteral("must be a number"));
            out[i] = a.at(static_cast<qsizetype>(i)).toDouble();
        }
        return out;
    }
    Move move(const QString &key)
    {
        const QString text = string(key);
        if (failed())
            return {};
        const auto m = Move::parse(text);
        if (!m) {
            fail(field(key),
                 QStringLiteral("'%1' is not a move (use +X, -X, +Y, -Y, +T, -T, +Z or -Z)").arg(text));
            return {};
        }
        return *m;
    }

private:
    QJsonObject m_object;
    QString m_path;
    std::optional<Error> *m_error;
    QString m_source;
};

} // namespace

QJsonObject TuningProfileJson::toJson(const TuningProfile &p)
{
    QJsonObject edges;
    for (std::size_t a = 0; a < kAxes; ++a)
        edges.insert(axisName(a),
                     QJsonObject {{QStringLiteral("negative"), toArray(p.edges[a].negative)},
                                  {QStringLiteral("positive"), toArray(p.edges[a].positive)}});
    QJsonObject thresholds;
    for (int a = 0; a < 3; ++a)
        thresholds.insert(axisName(static_cast<std::size_t>(a)),
                          QJsonObject {{QStringLiteral("lower"), p.threshold(a).lower},
                                       {QStringLiteral("upper"), p.threshold(a).upper}});
    QJsonObject corrective;
    for (std::size_t a = 0; a < kAxes; ++a)
        corrective.insert(axisName(a),
                          QJsonObject {{QStringLiteral("negative"), p.corrective.forNegative[a].name()},
                                       {QStringLiteral("positive"), p.corrective.forPositive[a].name()}});
    QJsonArray sizes;
    for (int s : p.searchSizes)
        sizes.append(s);

    return QJsonObject {
        {QStringLiteral("format"), kFormat},
        {QStringLiteral("format_version"), kFormatVersion},
        {QStringLiteral("name"), p.name},
        {QStringLiteral("version"), p.version},
        {QStringLiteral("description"), p.description},
        {QStringLiteral("edges"), edges},
        {QStringLiteral("weights"), toArray(p.weights)},
        {QStringLiteral("thresholds_N"), thresholds},
        {QStringLiteral("increments"),
         QJsonObject {{QStringLiteral("xy_mm"), clean(p.increments.xy * kToMm)},
                      {QStringLiteral("z_mm"), clean(p.increments.z * kToMm)},
                      {QStringLiteral("theta_deg"), clean(p.increments.theta * kToDeg)}}},
        {QStringLiteral("rotation_search"),
         QJsonObject {{QStringLiteral("step_deg"), clean(p.rotation.step * kToDeg)},
                      {QStringLiteral("limit_deg"), clean(p.rotation.limit * kToDeg)},
                      {QStringLiteral("positive_first"), p.rotation.positiveFirst}}},
        {QStringLiteral("spiral"),
         QJsonObject {{QStringLiteral("pitch_mm"), clean(p.spiral.pitch * kToMm)},
                      {QStringLiteral("arc_step_mm"), clean(p.spiral.arcStep * kToMm)},
                      {QStringLiteral("max_radius_mm"), clean(p.spiral.maxRadius * kToMm)},
                      {QStringLiteral("set_move_y_mm"), clean(p.spiral.setMoveY * kToMm)},
                      {QStringLiteral("max_set_moves"), p.spiral.maxSetMoves}}},
        {QStringLiteral("termination"),
         QJsonObject {
             {QStringLiteral("bottom_tolerance_mm"), clean(p.termination.bottomTolerance * kToMm)},
             {QStringLiteral("point_contact_force_N"), p.termination.pointContactForce},
             {QStringLiteral("contact_force_factor"), p.termination.contactForceFactor},
             {QStringLiteral("bottom_slope_N_per_mm"), clean(p.termination.bottomSlope * units::kMetrePerMm)},
             {QStringLiteral("max_jam_restarts"), p.termination.maxJamRestarts},
             {QStringLiteral("retract_mm"), clean(p.termination.retractDistance * kToMm)},
             {QStringLiteral("max_moves"), p.termination.maxMoves}}},
        {QStringLiteral("start_moves"),
         QJsonObject {{QStringLiteral("distribution"),
                       p.startMoves.kind == StartMoveDistribution::Kind::Gaussian
                           ? QStringLiteral("gaussian")
                           : QStringLiteral("uniform")},
                      {QStringLiteral("lateral_spread_mm"), clean(p.startMoves.lateralSpread * kToMm)},
                      {QStringLiteral("angular_spread_deg"), clean(p.startMoves.angularSpread * kToDeg)},
                      // As a string: JSON numbers lose 64-bit integers.
                      {QStringLiteral("seed"), QString::number(p.startMoves.seed)}}},
        {QStringLiteral("corrective_moves"), corrective},
        {QStringLiteral("search_sizes"), sizes},
        {QStringLiteral("grading"), QJsonObject {{QStringLiteral("exclude_first"), p.gradingExcludeFirst}}},
    };
}

Expected<TuningProfile> TuningProfileJson::fromJson(const QJsonObject &object, const QString &source)
{
    std::optional<Error> error;
    Reader r(object, {}, &error, source);
    TuningProfile p;

    r.onlyKeys({QStringLiteral("format"), QStringLiteral("format_version"), QStringLiteral("name"),
                QStringLiteral("version"), QStringLiteral("description"), QStringLiteral("edges"),
                QStringLiteral("weights"), QStringLiteral("thresholds_N"), QStringLiteral("increments"),
                QStringLiteral("rotation_search"), QStringLiteral("spiral"), QStringLiteral("termination"),
                QStringLiteral("start_moves"), QStringLiteral("corrective_moves"),
                QStringLiteral("search_sizes"), QStringLiteral("grading")});
    if (const QString format = r.string(QStringLiteral("format")); !r.failed() && format != kFormat)
        r.fail(
            QStringLiteral("format"),
            QStringLiteral("'%1' is not a SplineCell tuning profile (expected '%2')").arg(format, kFormat));
    if (const int fv = r.integer(QStringLiteral("format_version")); !r.failed() && fv != kFormatVersion)
        r.fail(
            QStringLiteral("format_version"),
            QStringLiteral("%1 is not supported (this build reads version %2)").arg(fv).arg(kFormatVersion));
    p.name = r.string(QStringLiteral("name"));
    p.version = r.integer(QStringLiteral("version"));
    p.description = r.string(QStringLiteral("description"));

    Reader edges = r.object(QStringLiteral("edges"));
    QStringList axes;
    for (std::size_t a = 0; a < kAxes; ++a)
        axes << axisName(a);
    edges.onlyKeys(axes);
    for (std::size_t a = 0; a < kAxes; ++a) {
        Reader axis = edges.object(axisName(a));
        axis.onlyKeys({QStringLiteral("negative"), QStringLiteral("positive")});
        p.edges[a].negative = axis.numbers<kMaxLevel>(QStringLiteral("negative"));
        p.edges[a].positive = axis.numbers<kMaxLevel>(QStringLiteral("positive"));
    }
    p.weights = r.numbers<kMaxLevel + 1>(QStringLiteral("weights"));

    Reader thresholds = r.object(QStringLiteral("thresholds_N"));
    thresholds.onlyKeys({QStringLiteral("Fx"), QStringLiteral("Fy"), QStringLiteral("Fz")});
    for (int a = 0; a < 3; ++a) {
        Reader t = thresholds.object(axisName(static_cast<std::size_t>(a)));
        t.onlyKeys({QStringLiteral("lower"), QStringLiteral("upper")});
        ForceThreshold &ft = a == 0 ? p.fx : a == 1 ? p.fy : p.fz;
        ft.lower = t.number(QStringLiteral("lower"));
        ft.upper = t.number(QStringLiteral("upper"));
    }

    Reader inc = r.object(QStringLiteral("increments"));
    inc.onlyKeys({QStringLiteral("xy_mm"), QStringLiteral("z_mm"), QStringLiteral("theta_deg")});
    p.increments.xy = inc.number(QStringLiteral("xy_mm"), units::kMetrePerMm);
    p.increments.z = inc.number(QStringLiteral("z_mm"), units::kMetrePerMm);
    p.increments.theta = inc.number(QStringLiteral("theta_deg"), units::kRadPerDeg);

    Reader rot = r.object(QStringLiteral("rotation_search"));
    rot.onlyKeys({QStringLiteral("step_deg"), QStringLiteral("limit_deg"), QStringLiteral("positive_first")});
    p.rotation.step = rot.number(QStringLiteral("step_deg"), units::kRadPerDeg);
    p.rotation.limit = rot.number(QStringLiteral("limit_deg"), units::kRadPerDeg);
    p.rotation.positiveFirst = rot.boolean(QStringLiteral("positive_first"));

    Reader sp = r.object(QStringLiteral("spiral"));
    sp.onlyKeys({QStringLiteral("pitch_mm"), QStringLiteral("arc_step_mm"), QStringLiteral("max_radius_mm"),
                 QStringLiteral("set_move_y_mm"), QStringLiteral("max_set_moves")});
    p.spiral.pitch = sp.number(QStringLiteral("pitch_mm"), units::kMetrePerMm);
    p.spiral.arcStep = sp.number(QStringLiteral("arc_step_mm"), units::kMetrePerMm);
    p.spiral.maxRadius = sp.number(QStringLiteral("max_radius_mm"), units::kMetrePerMm);
    p.spiral.setMoveY = sp.number(QStringLiteral("set_move_y_mm"), units::kMetrePerMm);
    p.spiral.maxSetMoves = sp.integer(QStringLiteral("max_set_moves"));

    Reader term = r.object(QStringLiteral("termination"));
    term.onlyKeys({QStringLiteral("bottom_tolerance_mm"), QStringLiteral("point_contact_force_N"),
                   QStringLiteral("contact_force_factor"), QStringLiteral("bottom_slope_N_per_mm"),
                   QStringLiteral("max_jam_restarts"), QStringLiteral("retract_mm"),
                   QStringLiteral("max_moves")});
    p.termination.bottomTolerance = term.number(QStringLiteral("bottom_tolerance_mm"), units::kMetrePerMm);
    p.termination.pointContactForce = term.number(QStringLiteral("point_contact_force_N"));
    p.termination.contactForceFactor = term.number(QStringLiteral("contact_force_factor"));
    p.termination.bottomSlope
        = term.number(QStringLiteral("bottom_slope_N_per_mm"), 1.0 / units::kMetrePerMm);
    p.termination.maxJamRestarts = term.integer(QStringLiteral("max_jam_restarts"));
    p.termination.retractDistance = term.number(QStringLiteral("retract_mm"), units::kMetrePerMm);
    p.termination.maxMoves = term.integer(QStringLiteral("max_moves"));

    Reader start = r.object(QStringLiteral("start_moves"));
    start.onlyKeys({QStringLiteral("distribution"), QStringLiteral("lateral_spread_mm"),
                    QStringLiteral("angular_spread_deg"), QStringLiteral("seed")});
    const QString dist = start.string(QStringLiteral("distribution"));
    if (dist == QLatin1String("gaussian"))
        p.startMoves.kind = StartMoveDistribution::Kind::Gaussian;
    else if (dist == QLatin1String("uniform"))
        p.startMoves.kind = StartMoveDistribution::Kind::Uniform;
    else
        start.fail(start.field(QStringLiteral("distribution")),
                   QStringLiteral("'%1' is not a distribution (use gaussian or uniform)").arg(dist));
    p.startMoves.lateralSpread = start.number(QStringLiteral("lateral_spread_mm"), units::kMetrePerMm);
    p.startMoves.angularSpread = start.number(QStringLiteral("angular_spread_deg"), units::kRadPerDeg);
    const QString seed = start.string(QStringLiteral("seed"));
    bool seedOk = false;
    p.startMoves.seed = seed.toULongLong(&seedOk);
    if (!seedOk)
        start.fail(start.field(QStringLiteral("seed")),
                   QStringLiteral("'%1' is not a whole number 0…18446744073709551615").arg(seed));

    Reader corr = r.object(QStringLiteral("corrective_moves"));
    corr.onlyKeys(axes);
    for (std::size_t a = 0; a < kAxes; ++a) {
        Reader axis = corr.object(axisName(a));
        axis.onlyKeys({QStringLiteral("negative"), QStringLiteral("positive")});
        p.corrective.forNegative[a] = axis.move(QStringLiteral("negative"));
        p.corrective.forPositive[a] = axis.move(QStringLiteral("positive"));
    }

    const QJsonValue sizes = r.value(QStringLiteral("search_sizes"));
    p.searchSizes.clear();
    if (!sizes.isUndefined() && !sizes.isArray())
        r.fail(QStringLiteral("search_sizes"), QStringLiteral("must be an array of whole numbers"));
    const QJsonArray sizeArray = sizes.toArray();
    for (qsizetype i = 0; i < sizeArray.size(); ++i) {
        const QJsonValue v = sizeArray.at(i);
        if (!v.isDouble() || v.toDouble() != static_cast<double>(v.toInt()))
            r.fail(QStringLiteral("search_sizes[%1]").arg(i), QStringLiteral("must be a whole number"));
        p.searchSizes.push_back(v.toInt());
    }

    Reader grading = r.object(QStringLiteral("grading"));
    grading.onlyKeys({QStringLiteral("exclude_first")});
    p.gradingExcludeFirst = grading.integer(QStringLiteral("exclude_first"));

    if (error)
        return *error;
    const auto problems = TuningProfileValidator::validate(p);
    if (!problems.empty()) {
        Error e = problems.front();
        e.file = source;
        return e;
    }
    return p;
}

Expected<TuningProfile> TuningProfileJson::read(const QString &path)
{
    return calibration::JsonFile::read(path, &TuningProfileJson::fromJson);
}

Expected<void> TuningProfileJson::write(const QString &path, const TuningProfile &profile)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(QStringLiteral("cannot be written: ") + file.errorString(), path);
    file.write(QJsonDocument(toJson(profile)).toJson(QJsonDocument::Indented));
    if (!file.commit())
        return makeError(QStringLiteral("cannot be written: ") + file.errorString(), path);
    return {};
}

} // namespace sc::core::learning
