#pragma once

#include "calibration/Expected.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace sc::calibration {

/**
 * @brief Reads a file that must hold one JSON object — calibration documents, sensor
 * geometries, tuning profiles — with one set of errors that name the file and, for a parse
 * error, the line (from QJsonParseError's byte offset): "FILE: cannot be read: …",
 * "FILE:LINE: is not valid JSON (REASON at offset N)", "FILE:LINE: must hold one JSON object".
 * (The readers' tests and the .expect files of tests/data/bad look for "not valid JSON",
 * "one JSON object" and "cannot be read".)
 */
class JsonFile
{
public:
    /// @brief The object in @p path, or an error naming @p path (and the line).
    static Expected<QJsonObject> readObject(const QString &path);
    /// @brief The same for bytes already read; @p source names them in errors.
    static Expected<QJsonObject> parseObject(const QByteArray &bytes, const QString &source);
    /// @brief The 1-based line of byte @p offset in @p bytes.
    static int lineAt(const QByteArray &bytes, qsizetype offset);
};

} // namespace sc::calibration
