#include "calibration/LoadingSetReader.h"

#include "calibration/CsvTable.h"
#include "calibration/Units.h"

#include <QFile>
#include <QRegularExpression>
#include <QTextStream>

#include <cmath>

namespace sc::calibration {

Expected<LoadingSet> LoadingSetReader::readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return makeError(QStringLiteral("cannot read: ") + file.errorString(), path);
    return parse(QString::fromUtf8(file.readAll()), path);
}

Expected<LoadingSet> LoadingSetReader::parse(const QString &text, const QString &sourceName)
{
    auto table = CsvTable::parse(text, sourceName);
    if (!table)
        return table.error();
    const CsvTable &t = *table;
    const int hl = t.headerLine();

    static const QRegularExpression loadRe(QStringLiteral("^load_(.*)$"),
                                           QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression pointRe(QStringLiteral("^point_([xyz])_(.*)$"),
                                            QRegularExpression::CaseInsensitiveOption);
    int loadCol = -1;
    double toNewton = 1.0;
    std::array<int, 3> dirCol {-1, -1, -1};
    std::array<int, 3> pointCol {-1, -1, -1};
    QString pointUnit;
    double toMetre = 1.0;
    std::array<int, 6> voltCol {-1, -1, -1, -1, -1, -1};
    for (int c = 0; c < t.header().size(); ++c) {
        const QString name = t.header().at(c);
        const QString lower = name.toLower();
        if (auto m = loadRe.match(name); m.hasMatch()) {
            const auto f = units::forceFactorToNewton(m.captured(1));
            if (!f || m.captured(1).isEmpty())
                return makeError(
                    QStringLiteral("unknown load unit '%1' (declare kgf, N or lbf)").arg(m.captured(1)),
                    sourceName, hl, name);
            loadCol = c;
            toNewton = *f;
        } else if (lower == QLatin1String("dir_x") || lower == QLatin1String("dir_y")
                   || lower == QLatin1String("dir_z")) {
            dirCol[static_cast<std::size_t>(lower.at(4).unicode() - 'x')] = c;
        } else if (auto p = pointRe.match(name); p.hasMatch()) {
            const QString u = p.captured(2);
            const auto f = units::lengthFactorToMetre(u);
            if (!f || u.isEmpty())
                return makeError(QStringLiteral("unknown length unit '%1' (use m, mm or in)").arg(u),
                                 sourceName, hl, name);
            if (!pointUnit.isEmpty() && pointUnit.compare(u, Qt::CaseInsensitive) != 0)
                return makeError(
                    QStringLiteral("the point coordinates must share one unit (%1 and %2)").arg(pointUnit, u),
                    sourceName, hl, name);
            pointUnit = u;
            toMetre = *f;
            pointCol[static_cast<std::size_t>(p.captured(1).toLower().at(0).unicode() - 'x')] = c;
        } else if (lower.startsWith(QLatin1String("element_")) && lower.endsWith(QLatin1String("_v"))) {
            bool ok = false;
            const int e = lower.mid(8, lower.size() - 10).toInt(&ok);
            if (!ok || e < 1 || e > 6)
                return makeError(QStringLiteral("element number outside 1..6"), sourceName, hl, name);
            voltCol[static_cast<std::size_t>(e - 1)] = c;
        } else {
            return makeError(
                QStringLiteral("unknown column (expected load_<unit>, dir_x/y/z, point_x/y/z_<unit>, "
                               "element_1_V … element_6_V)"),
                sourceName, hl, name);
        }
    }
    if (loadCol < 0)
        return makeError(QStringLiteral("missing column load_<unit>"), sourceName, hl,
                         QStringLiteral("load"));
    const char *axes = "xyz";
    for (std::size_t i = 0; i < 3; ++i) {
        if (dirCol[i] < 0)
            return makeError(QStringLiteral("missing column"), sourceName, hl,
                             QStringLiteral("dir_") + QLatin1Char(axes[i]));
        if (pointCol[i] < 0)
            return makeError(
                QStringLiteral("missing column (with a unit, e.g. point_%1_mm)").arg(QLatin1Char(axes[i])),
                sourceName, hl, QStringLiteral("point_") + QLatin1Char(axes[i]));
    }
    for (std::size_t i = 0; i < 6; ++i)
        if (voltCol[i] < 0)
            return makeError(QStringLiteral("missing column"), sourceName, hl,
                             QStringLiteral("element_%1_V").arg(i + 1));

    LoadingSet set;
    set.sourceFile = sourceName;
    std::vector<std::pair<std::vector<double>, int>> seen;
    for (const CsvTable::Row &row : t.rows()) {
        std::vector<double> values;
        for (int c = 0; c < t.header().size(); ++c) {
            auto v = t.number(row, c);
            if (!v)
                return v.error();
            values.push_back(*v);
        }
        for (const auto &[prior, line] : seen)
            if (prior == values)
                return makeError(QStringLiteral("duplicate row: the same as line %1").arg(line), sourceName,
                                 row.line, t.header().at(loadCol));
        seen.emplace_back(values, row.line);
        LoadCase lc;
        lc.line = row.line;
        // The bounds are checked in SI, after the unit conversion, so that e.g. 1e308 kgf is
        // refused rather than becoming infinity.
        lc.magnitudeN = values[static_cast<std::size_t>(loadCol)] * toNewton;
        if (!(std::abs(lc.magnitudeN) <= kMaxLoadN))
            return makeError(QStringLiteral("load %1 N is beyond ±%2 N (the largest load a loading set may "
                                            "state)")
                                 .arg(lc.magnitudeN, 0, 'g', 6)
                                 .arg(kMaxLoadN, 0, 'g', 3),
                             sourceName, row.line, t.header().at(loadCol));
        Eigen::Vector3d dir;
        for (std::size_t i = 0; i < 3; ++i) {
            dir(static_cast<Eigen::Index>(i)) = values[static_cast<std::size_t>(dirCol[i])];
            const double p = values[static_cast<std::size_t>(pointCol[i])] * toMetre;
            if (!(std::abs(p) <= kMaxPointM))
                return makeError(QStringLiteral("coordinate %1 m is beyond ±%2 m from the sensor origin")
                                     .arg(p, 0, 'g', 6)
                                     .arg(kMaxPointM, 0, 'g', 3),
                                 sourceName, row.line, t.header().at(pointCol[i]));
            lc.pointM(static_cast<Eigen::Index>(i)) = p;
        }
        // Scale by the largest component before normalising: the squared norm of a finite
        // direction such as (1e200, 0, 0) overflows to infinity, which made a zero direction.
        const double largest = dir.cwiseAbs().maxCoeff();
        if (largest == 0.0)
            return makeError(QStringLiteral("the load direction is the zero vector"), sourceName, row.line,
                             QStringLiteral("dir_x"));
        lc.direction = (dir / largest).normalized();
        for (std::size_t i = 0; i < 6; ++i) {
            const double v = values[static_cast<std::size_t>(voltCol[i])];
            if (!(std::abs(v) <= kMaxVolts))
                return makeError(
                    QStringLiteral("%1 V is beyond ±%2 V (no bridge amplifier puts out that much)")
                        .arg(v, 0, 'g', 6)
                        .arg(kMaxVolts, 0, 'g', 3),
                    sourceName, row.line, t.header().at(voltCol[i]));
            lc.volts[i] = v;
        }
        set.cases.push_back(lc);
    }
    if (set.cases.empty())
        return makeError(QStringLiteral("has a header but no load cases"), sourceName, hl);
    return set;
}

QString LoadingSetReader::toCsv(const LoadingSet &set, const QString &headerComment)
{
    QString out;
    QTextStream s(&out);
    for (const QString &line : headerComment.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        s << "# " << line << '\n';
    s << "load_N,dir_x,dir_y,dir_z,point_x_mm,point_y_mm,point_z_mm,element_1_V,element_2_V,element_3_V,"
         "element_4_V,element_5_V,element_6_V\n";
    for (const LoadCase &c : set.cases) {
        s << QString::number(c.magnitudeN, 'g', 10);
        for (int i = 0; i < 3; ++i)
            s << ',' << QString::number(c.direction(i), 'g', 10);
        for (int i = 0; i < 3; ++i)
            s << ',' << QString::number(units::toMm(c.pointM(i)), 'g', 10);
        for (double v : c.volts)
            s << ',' << QString::number(v, 'f', 5);
        s << '\n';
    }
    return out;
}

} // namespace sc::calibration
