#include "calibration/CsvTable.h"

#include <cmath>

namespace sc::calibration {

Expected<CsvTable> CsvTable::parse(const QString &text, const QString &source)
{
    CsvTable t;
    t.m_source = source;
    const QStringList lines = text.split(QLatin1Char('\n'));
    for (int i = 0; i < lines.size(); ++i) {
        QString line = lines.at(i);
        if (line.endsWith(QLatin1Char('\r')))
            line.chop(1);
        const QString trimmed = line.trimmed();
        if (trimmed.isEmpty() || trimmed.startsWith(QLatin1Char('#')))
            continue;
        QStringList cells = line.split(QLatin1Char(','));
        for (QString &c : cells)
            c = c.trimmed();
        const int lineNo = i + 1;
        if (t.m_header.isEmpty()) {
            t.m_header = cells;
            t.m_headerLine = lineNo;
            for (int c = 0; c < cells.size(); ++c) {
                if (cells.at(c).isEmpty())
                    return makeError(QStringLiteral("header column %1 has no name").arg(c + 1), source,
                                     lineNo);
                for (int k = 0; k < c; ++k)
                    if (cells.at(k).compare(cells.at(c), Qt::CaseInsensitive) == 0)
                        return makeError(QStringLiteral("column appears twice in the header"), source, lineNo,
                                         cells.at(c));
            }
            continue;
        }
        if (cells.size() != t.m_header.size()) {
            const QString missing
                = cells.size() < t.m_header.size() ? t.m_header.at(cells.size()) : QString();
            return makeError(QStringLiteral("expected %1 fields as in the header, found %2%3")
                                 .arg(t.m_header.size())
                                 .arg(cells.size())
                                 .arg(cells.size() < t.m_header.size() ? QStringLiteral(" (missing columns)")
                                                                       : QStringLiteral(" (extra columns)")),
                             source, lineNo, missing);
        }
        t.m_rows.push_back(Row {lineNo, cells});
    }
    if (t.m_header.isEmpty())
        return makeError(QStringLiteral("is empty: no header line"), source);
    return t;
}

int CsvTable::column(const QString &name) const
{
    for (int i = 0; i < m_header.size(); ++i)
        if (m_header.at(i).compare(name, Qt::CaseInsensitive) == 0)
            return i;
    return -1;
}

Expected<double> CsvTable::number(const Row &row, int col) const
{
    const QString &cell = row.cells.at(col);
    const QString &field = m_header.at(col);
    if (cell.isEmpty())
        return makeError(QStringLiteral("missing value"), m_source, row.line, field);
    const QString lower = cell.toLower();
    if (lower.contains(QLatin1String("nan")) || lower.contains(QLatin1String("inf")))
        return makeError(
            QStringLiteral("'%1' is not a finite number (NaN and infinity are not allowed)").arg(cell),
            m_source, row.line, field);
    bool ok = false;
    const double v = cell.toDouble(&ok);
    if (!ok)
        return makeError(QStringLiteral("'%1' is not a number").arg(cell), m_source, row.line, field);
    if (!std::isfinite(v))
        return makeError(QStringLiteral("'%1' is not a finite number").arg(cell), m_source, row.line, field);
    return v;
}

} // namespace sc::calibration
