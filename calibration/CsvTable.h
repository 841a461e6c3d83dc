#pragma once

#include "calibration/Expected.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace sc::calibration {

/**
 * @brief A comma-separated table as the calibration readers need it: `#` comments and blank
 * lines skipped, the first remaining line the header, every row with exactly as many cells as
 * the header, line numbers kept for error messages.
 */
class CsvTable
{
public:
    struct Row
    {
        int line = 0;
        QStringList cells;
    };

    static Expected<CsvTable> parse(const QString &text, const QString &source);

    const QString &source() const { return m_source; }
    const QStringList &header() const { return m_header; }
    int headerLine() const { return m_headerLine; }
    const std::vector<Row> &rows() const { return m_rows; }
    /// Index of column @p name (case-insensitive), -1 when absent.
    int column(const QString &name) const;

    /// @brief Cell @p col of @p row as a finite number, or an error naming file, line and column.
    Expected<double> number(const Row &row, int col) const;

private:
    QString m_source;
    QStringList m_header;
    int m_headerLine = 0;
    std::vector<Row> m_rows;
};

} // namespace sc::calibration
