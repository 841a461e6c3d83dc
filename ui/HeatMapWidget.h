#pragma once

#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>

namespace sc::ui {

/**
 * @brief A labelled grid of coloured cells with their values printed in them (the cross-talk
 * table of the assembled-sensor check). White at zero, through amber to red at the top of the
 * scale; cells without a value (NaN) are grey and print "—".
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

    QStringList m_rows;
    QStringList m_columns;
    QList<QList<double>> m_values;
    double m_maximum = 0.0;
    int m_decimals = 2;
    QString m_title;
};

} // namespace sc::ui
