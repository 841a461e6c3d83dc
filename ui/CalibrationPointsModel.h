#pragma once

#include "calibration/ElementFit.h"
#include "calibration/ElementSeries.h"
#include "calibration/Expected.h"

#include <QAbstractTableModel>

#include <optional>
#include <vector>

namespace sc::ui {

/**
 * @brief The editable points of one element (loading rows first, then unloading rows) with the
 * residuals of the current fit, for the element calibration panel's table.
 *
 * Values are kept in SI (N, V); the load column is shown and edited in the chosen load unit
 * (N, kgf or lbf) so that a technician can type the numbers of the load sheet. Row r < the
 * loading count is loading row r, the 0-based index used by ElementFit.
 */
class CalibrationPointsModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column {
        UseColumn,
        LoadColumn,
        VoltsColumn,
        SeriesColumn,
        ResidualColumn,
        StudentisedColumn,
        FlagColumn,
        ColumnCount
    };

    explicit CalibrationPointsModel(QObject *parent = nullptr);

    /// @brief Replaces the points (and forgets the fit and the hand exclusions).
    void setSeries(const calibration::ElementSeries &series);
    const calibration::ElementSeries &series() const { return m_series; }

    /// @brief The unit of the load column: "N", "kgf" or "lbf" (unknown units are ignored).
    void setLoadUnit(const QString &unit);
    QString loadUnit() const { return m_loadUnit; }

    /// @brief Shows the residuals and flags of @p fit (nullopt: none).
    void setFit(const std::optional<calibration::ElementFit> &fit);

    /// @brief Loading rows the technician unticked (0-based).
    std::vector<int> excludedRows() const;
    void setExcludedRows(const std::vector<int> &rows);

    /**
     * @brief Replaces every point with spreadsheet text: one row per line, cells separated by
     * tabs (or, failing that, by commas, semicolons or spaces): load (in loadUnit()), output
     * (V), optionally `loading`/`unloading`. A first line that is not numeric is a header. The
     * points must pass the same checks as a file; otherwise nothing changes and the error names
     * the line and the field.
     */
    calibration::Expected<void> pasteText(const QString &text);
    /// @brief Tab-separated text of the points (load in loadUnit()), the form pasteText reads.
    QString toText() const;

    /// @brief Appends a loading point after the last loading row.
    void appendLoadingPoint(double loadN, double volts);
    /// @brief Removes table row @p row (loading or unloading).
    void removePoint(int row);

    int loadingCount() const { return int(m_series.loadsN.size()); }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;

Q_SIGNALS:
    /// @brief A point was edited, added, removed, pasted or (un)ticked by the user.
    void pointsEdited();

private:
    double toDisplayLoad(double newtons) const { return newtons / m_loadFactor; }
    bool isLoadingRow(int row) const { return row < loadingCount(); }

    calibration::ElementSeries m_series;
    std::optional<calibration::ElementFit> m_fit;
    std::vector<bool> m_excluded; ///< per loading row
    QString m_loadUnit = QStringLiteral("N");
    double m_loadFactor = 1.0; ///< newtons per display unit
};

} // namespace sc::ui
