#pragma once

#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>

namespace sc::ui {

/**
 * @brief A labelled grid of coloured cells with their values printed in them (the cross-talk
 * table of the assembled-sensor check). White at zero, through amber to red at the top of the
 * scale; cells without a value (NaN) are grey and print "—". A legend under the grid shows the
 * scale, and the diagonal can be set apart (a square table whose diagonal means something else).
 */
class HeatMapWidget : public QWidget
{
    Q_OBJECT
public:
    explicit HeatMapWidget(const QString &objectName, QWidget *parent = nullptr);

    /// @brief Row and column labels (their count sets the grid size).
    void setLabels(const QStringList &rows, const QStringList &columns);
    /// @brief values[row][column]; missing cells count as NaN.
    void setValues(const QList<QList<double>> &values);
    /// @brief The value drawn fully red (0 or less: the largest |value|).
    void setScaleMaximum(double maximum);
    /// @brief Title drawn above the grid, e.g. "Cross-talk (% FS)"; the unit belongs in it.
    void setTitle(const QString &title);
    /// @brief Digits after the decimal point of the printed values.
    void setDecimals(int decimals);
    /// @brief Shows the colour scale under the grid, its top labelled in @p unit (empty: no scale).
    void setLegendUnit(const QString &unit);
    QString legendUnit() const { return m_legendUnit; }
    /// @brief Draws the diagonal apart from the scale (framed, neutral), named @p label in the
    /// legend; empty: the diagonal is coloured like every other cell.
    void setDiagonalLabel(const QString &label);
    QString diagonalLabel() const { return m_diagonalLabel; }
    /// @brief The fill of a cell as drawn (the diagonal's own when it is set apart).
    QColor cellColour(int row, int column) const;

    double value(int row, int column) const;
    QStringList rowLabels() const { return m_rows; }
    QStringList columnLabels() const { return m_columns; }
    /// @brief The colour of a cell holding @p value on the current scale.
    QColor colourFor(double value) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    double effectiveMaximum() const;
    bool isMarkedDiagonal(int row, int column) const;
    void paintLegend(QPainter &p, const QRect &area, const QFont &font) const;

    QStringList m_rows;
    QStringList m_columns;
    QList<QList<double>> m_values;
    double m_maximum = 0.0;
    int m_decimals = 2;
    QString m_title;
    QString m_legendUnit;
    QString m_diagonalLabel;
};

} // namespace sc::ui
