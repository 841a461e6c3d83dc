#include "ui/CalibrationPointsModel.h"

#include "calibration/ElementCsvReader.h"
#include "calibration/Units.h"

#include <QBrush>
#include <QColor>
#include <QLocale>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace sc::ui {

namespace {

using calibration::Expected;
using calibration::makeError;

const QString kPastedSource = QStringLiteral("pasted data");

/// A number as typed: the C locale first (files, most spreadsheets), then the user's locale.
std::optional<double> parseNumber(const QString &text)
{
    bool ok = false;
    double v = text.trimmed().toDouble(&ok);
    if (!ok)
        v = QLocale().toDouble(text.trimmed(), &ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

QStringList splitCells(const QString &line)
{
    if (line.contains(QLatin1Char('\t')))
        return line.split(QLatin1Char('\t'));
    if (line.contains(QLatin1Char(';')))
        return line.split(QLatin1Char(';'));
    if (line.contains(QLatin1Char(',')))
        return line.split(QLatin1Char(','));
    return line.trimmed().split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
}

} // namespace

CalibrationPointsModel::CalibrationPointsModel(QObject *parent)
    : QAbstractTableModel(parent)
{ }

void CalibrationPointsModel::setSeries(const calibration::ElementSeries &series)
{
    beginResetModel();
    m_series = series;
    m_fit.reset();
    m_excluded.assign(m_series.loadsN.size(), false);
    endResetModel();
}

void CalibrationPointsModel::setLoadUnit(const QString &unit)
{
    const auto factor = calibration::units::forceFactorToNewton(unit);
    if (!factor)
        return;
    m_loadUnit = unit;
    m_loadFactor = *factor;
    Q_EMIT headerDataChanged(Qt::Horizontal, LoadColumn, LoadColumn);
    if (rowCount() > 0)
        Q_EMIT dataChanged(index(0, LoadColumn), index(rowCount() - 1, LoadColumn));
}

void CalibrationPointsModel::setFit(const std::optional<calibration::ElementFit> &fit)
{
    m_fit = fit;
    if (rowCount() > 0)
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

std::vector<int> CalibrationPointsModel::excludedRows() const
{
    std::vector<int> rows;
    for (std::size_t i = 0; i < m_excluded.size(); ++i)
        if (m_excluded[i])
            rows.push_back(int(i));
    return rows;
}

void CalibrationPointsModel::setExcludedRows(const std::vector<int> &rows)
{
    m_excluded.assign(m_series.loadsN.size(), false);
    for (int r : rows)
        if (r >= 0 && r < int(m_excluded.size()))
            m_excluded[std::size_t(r)] = true;
    if (rowCount() > 0)
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

Expected<void> CalibrationPointsModel::pasteText(const QString &text)
{
    calibration::ElementSeries pasted;
    pasted.element = m_series.element;
    pasted.sourceFile = kPastedSource;
    const QStringList lines = text.split(QRegularExpression(QStringLiteral("\r\n|\n|\r")));
    bool seenData = false;
    for (int i = 0; i < lines.size(); ++i) {
        const int lineNo = i + 1;
        const QString line = lines[i].trimmed();
        if (line.isEmpty())
            continue;
        const QStringList cells = splitCells(line);
        const auto load = parseNumber(cells.value(0));
        if (!seenData && !load)
            continue; // a header row copied with the data
        seenData = true;
        if (!load)
            return makeError(QStringLiteral("'%1' is not a number").arg(cells.value(0).trimmed()),
                             kPastedSource, lineNo, QStringLiteral("load (%1)").arg(m_loadUnit));
        if (cells.size() < 2 || cells[1].trimmed().isEmpty())
            return makeError(QStringLiteral("missing value"), kPastedSource, lineNo,
                             QStringLiteral("output (V)"));
        const auto volts = parseNumber(cells[1]);
        if (!volts)
            return makeError(QStringLiteral("'%1' is not a number").arg(cells[1].trimmed()), kPastedSource,
                             lineNo, QStringLiteral("output (V)"));
        bool unloading = false;
        if (cells.size() >= 3 && !cells[2].trimmed().isEmpty()) {
            const QString s = cells[2].trimmed().toLower();
            if (s == QStringLiteral("unloading"))
                unloading = true;
            else if (s != QStringLiteral("loading"))
                return makeError(
                    QStringLiteral("'%1' is neither 'loading' nor 'unloading'").arg(cells[2].trimmed()),
                    kPastedSource, lineNo, QStringLiteral("series"));
        }
        const double loadN = *load * m_loadFactor;
        if (unloading) {
            pasted.unloadLoadsN.push_back(loadN);
            pasted.unloadVolts.push_back(*volts);
            pasted.unloadLines.push_back(lineNo);
        } else {
            pasted.loadsN.push_back(loadN);
            pasted.volts.push_back(*volts);
            pasted.lines.push_back(lineNo);
        }
    }
    if (!seenData)
        return makeError(QStringLiteral("no numeric rows to paste"), kPastedSource);
    if (auto ok = calibration::ElementCsvReader::validate(pasted); !ok)
        return ok.error();
    setSeries(pasted);
    Q_EMIT pointsEdited();
    return {};
}

QString CalibrationPointsModel::toText() const
{
    QString out = QStringLiteral("load_%1\toutput_V\tseries\n").arg(m_loadUnit);
    auto row = [&](double n, double v, const char *series) {
        out += QString::number(toDisplayLoad(n), 'g', 10) + QLatin1Char('\t') + QString::number(v, 'g', 10)
            + QLatin1Char('\t') + QLatin1String(series) + QLatin1Char('\n');
    };
    for (std::size_t i = 0; i < m_series.loadsN.size(); ++i)
        row(m_series.loadsN[i], m_series.volts[i], "loading");
    for (std::size_t i = 0; i < m_series.unloadLoadsN.size(); ++i)
        row(m_series.unloadLoadsN[i], m_series.unloadVolts[i], "unloading");
    return out;
}

void CalibrationPointsModel::appendLoadingPoint(double loadN, double volts)
{
    const int row = loadingCount();
    beginInsertRows({}, row, row);
    m_series.loadsN.push_back(loadN);
    m_series.volts.push_back(volts);
    m_series.lines.push_back(0);
    m_excluded.push_back(false);
    m_fit.reset(); // row indices moved; the next fit brings the residuals back
    endInsertRows();
    Q_EMIT pointsEdited();
}

void CalibrationPointsModel::removePoint(int row)
{
    if (row < 0 || row >= rowCount())
        return;
    beginRemoveRows({}, row, row);
    if (isLoadingRow(row)) {
        const auto i = std::size_t(row);
        m_series.loadsN.erase(m_series.loadsN.begin() + row);
        m_series.volts.erase(m_series.volts.begin() + row);
        if (i < m_series.lines.size())
            m_series.lines.erase(m_series.lines.begin() + row);
        m_excluded.erase(m_excluded.begin() + row);
    } else {
        const int u = row - loadingCount();
        m_series.unloadLoadsN.erase(m_series.unloadLoadsN.begin() + u);
        m_series.unloadVolts.erase(m_series.unloadVolts.begin() + u);
        if (std::size_t(u) < m_series.unloadLines.size())
            m_series.unloadLines.erase(m_series.unloadLines.begin() + u);
    }
    m_fit.reset();
    endRemoveRows();
    Q_EMIT pointsEdited();
}

int CalibrationPointsModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_series.loadsN.size() + m_series.unloadLoadsN.size());
}

int CalibrationPointsModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant CalibrationPointsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const int row = index.row();
    const bool loading = isLoadingRow(row);
    const auto r = std::size_t(loading ? row : row - loadingCount());
    const double loadN = loading ? m_series.loadsN[r] : m_series.unloadLoadsN[r];
    const double volts = loading ? m_series.volts[r] : m_series.unloadVolts[r];
    const bool excluded = loading && (m_excluded[r] || (m_fit && m_fit->isExcluded(row)));
    const bool outlier = loading && m_fit && m_fit->isOutlier(row);
    const bool hasResidual = loading && m_fit && r < m_fit->residuals.size();

    if (role == Qt::CheckStateRole && index.column() == UseColumn && loading)
        return m_excluded[r] ? Qt::Unchecked : Qt::Checked;
    if (role == Qt::BackgroundRole && outlier)
        return QBrush(QColor(255, 220, 220));
    if (role == Qt::ForegroundRole && excluded)
        return QBrush(QColor(130, 130, 130));
    if (role == Qt::TextAlignmentRole && index.column() != SeriesColumn && index.column() != FlagColumn)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};

    switch (index.column()) {
    case LoadColumn:
        return role == Qt::EditRole ? QVariant(toDisplayLoad(loadN))
                                    : QVariant(QString::number(toDisplayLoad(loadN), 'f', 4));
    case VoltsColumn:
        return role == Qt::EditRole ? QVariant(volts) : QVariant(QString::number(volts, 'f', 4));
    case SeriesColumn:
        return loading ? tr("loading") : tr("unloading");
    case ResidualColumn:
        return hasResidual ? QVariant(QString::number(m_fit->residuals[r] * 1e3, 'f', 2)) : QVariant();
    case StudentisedColumn:
        if (hasResidual && r < m_fit->studentised.size() && std::isfinite(m_fit->studentised[r]))
            return QString::number(m_fit->studentised[r], 'f', 2);
        return {};
    case FlagColumn: {
        QStringList flags;
        if (outlier)
            flags << tr("outlier");
        if (excluded)
            flags << tr("excluded");
        return flags.join(QStringLiteral(", "));
    }
    default:
        return {};
    }
}

bool CalibrationPointsModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!index.isValid() || index.row() >= rowCount())
        return false;
    const int row = index.row();
    const bool loading = isLoadingRow(row);
    const auto r = std::size_t(loading ? row : row - loadingCount());
    if (role == Qt::CheckStateRole && index.column() == UseColumn && loading) {
        m_excluded[r] = Qt::CheckState(value.toInt()) == Qt::Unchecked;
        Q_EMIT dataChanged(index.siblingAtColumn(0), index.siblingAtColumn(ColumnCount - 1));
        Q_EMIT pointsEdited();
        return true;
    }
    if (role != Qt::EditRole || (index.column() != LoadColumn && index.column() != VoltsColumn))
        return false;
    bool ok = false;
    double v = value.toDouble(&ok);
    if (!ok) {
        const auto parsed = parseNumber(value.toString());
        ok = parsed.has_value();
        v = parsed.value_or(0.0);
    }
    if (!ok || !std::isfinite(v))
        return false; // the editor keeps the old value; nothing else to do
    if (index.column() == LoadColumn)
        (loading ? m_series.loadsN[r] : m_series.unloadLoadsN[r]) = v * m_loadFactor;
    else
        (loading ? m_series.volts[r] : m_series.unloadVolts[r]) = v;
    Q_EMIT dataChanged(index, index);
    Q_EMIT pointsEdited();
    return true;
}

QVariant CalibrationPointsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    // Two lines where the name is longer than the numbers under it: the table shares the panel
    // with the charts, and every column is to show whole.
    switch (section) {
    case UseColumn:
        return tr("Use");
    case LoadColumn:
        return tr("Load (%1)").arg(m_loadUnit);
    case VoltsColumn:
        return tr("Output\n(V)");
    case SeriesColumn:
        return tr("Series");
    case ResidualColumn:
        return tr("Residual\n(mV)");
    case StudentisedColumn:
        return tr("Studentised\nt");
    case FlagColumn:
        return tr("Flag");
    default:
        return {};
    }
}

Qt::ItemFlags CalibrationPointsModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == LoadColumn || index.column() == VoltsColumn)
        f |= Qt::ItemIsEditable;
    if (index.column() == UseColumn && isLoadingRow(index.row()))
        f |= Qt::ItemIsUserCheckable;
    return f;
}

} // namespace sc::ui
