#pragma once

#include "calibration/Expected.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <utility>

namespace sc::calibration {

/**
 * @brief Reads a file that must hold one JSON object — calibration documents, sensor
 * geometries, tuning profiles — with one set of errors that name the file and, for a parse
 * error, the line (from QJsonParseError's byte offset): "FILE: cannot be read: …",
 * "FILE:LINE: is not valid JSON (REASON at offset N, column C)", "FILE:LINE: must hold one JSON
 * object". (The readers' tests and the .expect files of tests/data/bad look for "not valid JSON",
 * "one JSON object" and "cannot be read".)
 *
 * QJsonDocument keeps no positions, so a reader's error about a field (e.g.
 * "parameters.L", "edges.Fx.negative[4]") gets its line from the raw text: read() finds the
 * key — or array element — with exactly that path; when there is none or more than one (a
 * duplicate key, a key with a '.' in it) the line stays unknown rather than wrong.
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
    /// @brief The 1-based line where the key (or array element) with path @p field starts in
    /// the JSON text @p bytes, or 0 when no single one has that path. Paths join keys with '.'
    /// and give array indices (0-based) as [i]: "rods[2].top".
    static int lineOfField(const QByteArray &bytes, const QString &field);
    /// @brief @p error with its line filled from lineOfField when it is about @p path's field
    /// and has no line yet.
    static Error withFieldLine(Error error, const QByteArray &bytes, const QString &path);

    /**
     * @brief Reads @p path and hands its object to @p parse (called as parse(object, path),
     * answering an Expected); a field error of parse's gets the field's line.
     */
    template<typename Parse> static auto read(const QString &path, Parse &&parse)
    {
        using Result = decltype(parse(QJsonObject(), path));
        auto bytes = readBytes(path);
        if (!bytes)
            return Result(bytes.error());
        auto object = parseObject(*bytes, path);
        if (!object)
            return Result(object.error());
        Result result = std::forward<Parse>(parse)(*object, path);
        if (!result)
            return Result(withFieldLine(result.error(), *bytes, path));
        return result;
    }

private:
    static Expected<QByteArray> readBytes(const QString &path);
};

} // namespace sc::calibration
