#include "calibration/ElementCsvReader.h"

#include "calibration/CsvTable.h"
#include "calibration/Units.h"

#include <QFile>
#include <QRegularExpression>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace sc::calibration {

namespace {

constexpr int kMinPoints = 3;

/// Rules every series obeys, whether read or typed in; @p loadField names the load column.
/// @p value (in @p unit, after conversion) within ±@p bound, else an error at @p line / @p field.
Expected<void> checkBound(double value, double bound, const QString &unit, const QString &source, int line,
                          const QString &field)
{
    if (std::abs(value) <= bound)
        return {};
    return makeError(QStringLiteral("%1 %2 is beyond ±%3 %2 (the largest a calibration point may state)")
                         .arg(value, 0, 'g', 6)
                         .arg(unit)
                         .arg(bound, 0, 'g', 3),
                     source, line, field);
}

Expected<void> checkSeries(const ElementSeries &s, const QString &source, const QString &loadField,
                           int headerLine)
{
    const QString vField = QStringLiteral("element_%1_V").arg(s.element);
    if (s.element < 1 || s.element > 6)
        return makeError(QStringLiteral("element number %1 is outside 1..6").arg(s.element), source,
                         headerLine, vField);
    if (s.loadsN.size() != s.volts.size() || s.unloadLoadsN.size() != s.unloadVolts.size())
        return makeError(QStringLiteral("loads and voltages differ in number"), source, headerLine, vField);
    auto lineOf
        = [](const std::vector<int> &lines, std::size_t i) { return i < lines.size() ? lines[i] : 0; };
    for (std::size_t i = 0; i < s.loadsN.size(); ++i) {
        if (!std::isfinite(s.loadsN[i]) || !std::isfinite(s.volts[i]))
            return makeError(QStringLiteral("row %1 is not a finite number").arg(i), source,
                             lineOf(s.lines, i), std::isfinite(s.loadsN[i]) ? vField : loadField);
    }
    if (static_cast<int>(s.loadsN.size()) < kMinPoints)
        return makeError(QStringLiteral("element %1 has %2 loading point(s); a fit needs at least %3")
                             .arg(s.element)
                             .arg(s.loadsN.size())
                             .arg(kMinPoints),
                         source, headerLine, vField);
    const auto [lo, hi] = std::minmax_element(s.loadsN.begin(), s.loadsN.end());
    if (*hi - *lo <= 0.0)
        return makeError(
            QStringLiteral("every load of element %1 is the same (%2 N); a slope needs different loads")
                .arg(s.element)
                .arg(*lo),
            source, headerLine, loadField);
    return {};
}

} // namespace

Expected<CalibrationSet> ElementCsvReader::readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return makeError(QStringLiteral("cannot read: ") + file.errorString(), path);
    return parse(QString::fromUtf8(file.readAll()), path);
}

Expected<CalibrationSet> ElementCsvReader::readFiles(const QStringList &paths)
{
    if (paths.isEmpty())
        return makeError(QStringLiteral("no calibration file given"));
    CalibrationSet all;
    for (const QString &path : paths) {
        auto one = readFile(path);
        if (!one)
            return one.error();
        if (!all.declaredLoadUnit.isEmpty() && all.declaredLoadUnit != one->declaredLoadUnit)
            all.declaredLoadUnit = QStringLiteral("mixed");
        else if (all.declaredLoadUnit.isEmpty())
            all.declaredLoadUnit = one->declaredLoadUnit;
        for (auto &s : one->elements) {
            if (const ElementSeries *prior = all.find(s.element))
                return makeError(
                    QStringLiteral("element %1 is already in %2").arg(s.element).arg(prior->sourceFile), path,
                    0, QStringLiteral("element_%1_V").arg(s.element));
            all.elements.push_back(std::move(s));
        }
    }
    std::sort(all.elements.begin(), all.elements.end(),
              [](const ElementSeries &a, const ElementSeries &b) { return a.element < b.element; });
    all.sourceFile = paths.join(QStringLiteral(", "));
    return all;
}

Expected<CalibrationSet> ElementCsvReader::parse(const QString &text, const QString &sourceName)
{
    auto table = CsvTable::parse(text, sourceName);
    if (!table)
        return table.error();
    const CsvTable &t = *table;

    static const QRegularExpression loadRe(QStringLiteral("^load_(.*)$"),
                                           QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression elementRe(QStringLiteral("^element_(\\d+)_v$"),
                                              QRegularExpression::CaseInsensitiveOption);
    int loadCol = -1;
    int seriesCol = -1;
    double toNewton = 1.0;
    QString unit;
    std::vector<std::pair<int, int>> elementCols; // (column, element)
    for (int c = 0; c < t.header().size(); ++c) {
        const QString &name = t.header().at(c);
        if (auto m = loadRe.match(name); m.hasMatch()) {
            if (loadCol >= 0)
                return makeError(QStringLiteral("a second load column"), sourceName, t.headerLine(), name);
            unit = m.captured(1);
            const auto factor = units::forceFactorToNewton(unit);
            if (!factor || unit.isEmpty())
                return makeError(
                    QStringLiteral("unknown load unit '%1' (declare kgf, N or lbf, e.g. load_kgf)").arg(unit),
                    sourceName, t.headerLine(), name);
            toNewton = *factor;
            loadCol = c;
        } else if (auto e = elementRe.match(name); e.hasMatch()) {
            const int element = e.captured(1).toInt();
            if (element < 1 || element > 6)
                return makeError(QStringLiteral("element number %1 is outside 1..6").arg(element), sourceName,
                                 t.headerLine(), name);
            elementCols.emplace_back(c, element);
        } else if (name.compare(QLatin1String("series"), Qt::CaseInsensitive) == 0) {
            seriesCol = c;
        } else {
            return makeError(QStringLiteral("unknown column (expected load_<unit>, element_<n>_V, series)"),
                             sourceName, t.headerLine(), name);
        }
    }
    if (loadCol < 0)
        return makeError(QStringLiteral("missing column load_<unit> (load_kgf, load_N or load_lbf)"),
                         sourceName, t.headerLine(), QStringLiteral("load"));
    if (elementCols.empty())
        return makeError(QStringLiteral("missing column element_<n>_V: no element voltages"), sourceName,
                         t.headerLine(), QStringLiteral("element_<n>_V"));
    if (t.rows().empty())
        return makeError(QStringLiteral("has a header but no data rows"), sourceName, t.headerLine());

    CalibrationSet set;
    set.sourceFile = sourceName;
    const auto factorName = unit.toLower();
    set.declaredLoadUnit = factorName == QLatin1String("n") ? QStringLiteral("N") : factorName;
    for (const auto &[col, element] : elementCols) {
        ElementSeries s;
        s.element = element;
        s.sourceFile = sourceName;
        set.elements.push_back(s);
    }

    // Duplicate detection: the same series with the same numbers in every column. Kept in an
    // ordered map (the line of each row first seen), not scanned: a scan made a 300,000-row file
    // take minutes.
    std::map<std::pair<bool, std::vector<double>>, int> seen;
    for (const CsvTable::Row &row : t.rows()) {
        bool unloading = false;
        if (seriesCol >= 0) {
            const QString v = row.cells.at(seriesCol).toLower();
            if (v == QLatin1String("loading") || v == QLatin1String("load") || v == QLatin1String("up"))
                unloading = false;
            else if (v == QLatin1String("unloading") || v == QLatin1String("unload")
                     || v == QLatin1String("down"))
                unloading = true;
            else
                return makeError(QStringLiteral("'%1' is not a series (use loading or unloading)")
                                     .arg(row.cells.at(seriesCol)),
                                 sourceName, row.line, t.header().at(seriesCol));
        }
        auto load = t.number(row, loadCol);
        if (!load)
            return load.error();
        if (auto ok = checkBound(*load * toNewton, kMaxLoadN, QStringLiteral("N"), sourceName, row.line,
                                 t.header().at(loadCol));
            !ok)
            return ok.error();
        std::vector<double> values {*load};
        for (std::size_t k = 0; k < elementCols.size(); ++k) {
            auto v = t.number(row, elementCols[k].first);
            if (!v)
                return v.error();
            if (auto ok = checkBound(*v, kMaxVolts, QStringLiteral("V"), sourceName, row.line,
                                     t.header().at(elementCols[k].first));
                !ok)
                return ok.error();
            values.push_back(*v);
        }
        if (const auto [it, fresh] = seen.try_emplace({unloading, values}, row.line); !fresh)
            return makeError(
                QStringLiteral("duplicate row: the same load and voltages as line %1").arg(it->second),
                sourceName, row.line, t.header().at(loadCol));
        for (std::size_t k = 0; k < elementCols.size(); ++k) {
            ElementSeries &s = set.elements[k];
            if (unloading) {
                s.unloadLoadsN.push_back(values[0] * toNewton);
                s.unloadVolts.push_back(values[k + 1]);
                s.unloadLines.push_back(row.line);
            } else {
                s.loadsN.push_back(values[0] * toNewton);
                s.volts.push_back(values[k + 1]);
                s.lines.push_back(row.line);
            }
        }
    }
    for (const ElementSeries &s : set.elements) {
        if (auto ok = checkSeries(s, sourceName, t.header().at(loadCol), t.headerLine()); !ok)
            return ok.error();
    }
    std::sort(set.elements.begin(), set.elements.end(),
              [](const ElementSeries &a, const ElementSeries &b) { return a.element < b.element; });
    return set;
}

Expected<void> ElementCsvReader::validate(const ElementSeries &series)
{
    if (auto ok = checkSeries(series, series.sourceFile, QStringLiteral("load"), 0); !ok)
        return ok;
    for (std::size_t i = 0; i < series.loadsN.size(); ++i) {
        const int line = i < series.lines.size() ? series.lines[i] : 0;
        if (auto ok = checkBound(series.loadsN[i], kMaxLoadN, QStringLiteral("N"), series.sourceFile, line,
                                 QStringLiteral("load"));
            !ok)
            return ok;
        if (i < series.volts.size())
            if (auto ok = checkBound(series.volts[i], kMaxVolts, QStringLiteral("V"), series.sourceFile, line,
                                     QStringLiteral("element_%1_V").arg(series.element));
                !ok)
                return ok;
    }
    std::map<std::pair<double, double>, std::size_t> seen; // (load, volts) → first row
    for (std::size_t i = 0; i < series.loadsN.size(); ++i) {
        if (const auto [it, fresh] = seen.try_emplace({series.loadsN[i], series.volts[i]}, i); !fresh)
            return makeError(QStringLiteral("row %1 repeats row %2").arg(i).arg(it->second),
                             series.sourceFile, i < series.lines.size() ? series.lines[i] : 0,
                             QStringLiteral("element_%1_V").arg(series.element));
    }
    return {};
}

} // namespace sc::calibration
