#pragma once

#include <QString>

namespace sc::calibration {

/**
 * @brief A user-facing error: what went wrong and where (file, line, field), so that a
 * technician can find and fix the input. Used by every layer above calibration too.
 */
struct Error
{
    QString message;
    QString file; ///< file the error is about, empty if none
    int line = 0; ///< 1-based line in that file, 0 if not applicable
    QString field; ///< column, key or field name, empty if not applicable

    /// "FILE:LINE: field 'F': message" with the parts that are known.
    QString toString() const
    {
        QString out;
        if (!file.isEmpty()) {
            out += file;
            if (line > 0)
                out += QLatin1Char(':') + QString::number(line);
            out += QStringLiteral(": ");
        } else if (line > 0) {
            out += QStringLiteral("line ") + QString::number(line) + QStringLiteral(": ");
        }
        if (!field.isEmpty())
            out += QStringLiteral("field '") + field + QStringLiteral("': ");
        out += message;
        return out;
    }
};

} // namespace sc::calibration
