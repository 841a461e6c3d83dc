#include "calibration/JsonFile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <vector>

namespace sc::calibration {

namespace {

/**
 * Walks JSON text that QJsonDocument has already accepted and records the line of every key
 * and array element whose path equals the one sought. Only the structure matters: values are
 * skipped, keys are decoded (escapes included) so that they compare as QJsonObject's do.
 */
class FieldLocator
{
public:
    FieldLocator(const QByteArray &bytes, QString target)
        : m_bytes(bytes)
        , m_target(std::move(target))
    { }

    std::vector<int> find()
    {
        skipSpace();
        value(QString());
        return m_lines;
    }

private:
    bool atEnd() const { return m_pos >= m_bytes.size(); }
    char peek() const { return atEnd() ? '\0' : m_bytes.at(m_pos); }
    void advance()
    {
        if (peek() == '\n')
            ++m_line;
        ++m_pos;
    }
    void skipSpace()
    {
        while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\r' || peek() == '\n'))
            advance();
    }
    void found(const QString &path)
    {
        if (path == m_target)
            m_lines.push_back(m_line);
    }

    /// The string at m_pos (on its opening quote), decoded.
    QString string()
    {
        advance(); // "
        QByteArray raw;
        while (!atEnd() && peek() != '"') {
            if (peek() == '\\') {
                raw += peek();
                advance();
            }
            raw += peek();
            advance();
        }
        advance(); // "
        // Let QJsonDocument decode the escapes exactly as it did for the object itself.
        const QJsonDocument doc = QJsonDocument::fromJson("[\"" + raw + "\"]");
        return doc.array().at(0).toString();
    }

    void value(const QString &path)
    {
        const char c = peek();
        if (c == '{') {
            advance();
            skipSpace();
            while (!atEnd() && peek() != '}') {
                const int keyLine = m_line;
                const QString key = string();
                const QString child = path.isEmpty() ? key : path + QLatin1Char('.') + key;
                if (child == m_target)
                    m_lines.push_back(keyLine);
                skipSpace();
                advance(); // :
                skipSpace();
                value(child);
                skipSpace();
                if (peek() == ',') {
                    advance();
                    skipSpace();
                }
            }
            advance(); // }
        } else if (c == '[') {
            advance();
            skipSpace();
            for (int i = 0; !atEnd() && peek() != ']'; ++i) {
                const QString child = path + QStringLiteral("[%1]").arg(i);
                found(child);
                value(child);
                skipSpace();
                if (peek() == ',') {
                    advance();
                    skipSpace();
                }
            }
            advance(); // ]
        } else if (c == '"') {
            string();
        } else {
            // A number, true, false or null: up to the next delimiter.
            while (!atEnd() && peek() != ',' && peek() != '}' && peek() != ']' && peek() != ' '
                   && peek() != '\t' && peek() != '\r' && peek() != '\n')
                advance();
        }
    }

    const QByteArray &m_bytes;
    QString m_target;
    qsizetype m_pos = 0;
    int m_line = 1;
    std::vector<int> m_lines;
};

} // namespace

Expected<QByteArray> JsonFile::readBytes(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot be read: ") + file.errorString(), path);
    return file.readAll();
}

Expected<QJsonObject> JsonFile::readObject(const QString &path)
{
    auto bytes = readBytes(path);
    if (!bytes)
        return bytes.error();
    return parseObject(*bytes, path);
}

Expected<QJsonObject> JsonFile::parseObject(const QByteArray &bytes, const QString &source)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError) {
        // Column in characters (not bytes) of the line the offset is on.
        const qsizetype offset = std::clamp<qsizetype>(pe.offset, 0, bytes.size());
        const qsizetype lineStart = bytes.lastIndexOf('\n', offset - 1) + 1;
        const qsizetype column = QString::fromUtf8(bytes.mid(lineStart, offset - lineStart)).size() + 1;
        return makeError(QStringLiteral("is not valid JSON (%1 at offset %2, column %3)")
                             .arg(pe.errorString())
                             .arg(pe.offset)
                             .arg(column),
                         source, lineAt(bytes, pe.offset));
    }
    if (!doc.isObject()) {
        // Name the line where the top-level value (an array, a number …) starts.
        const auto first = std::find_if(bytes.cbegin(), bytes.cend(), [](char c) {
            return c != ' ' && c != '\t' && c != '\r' && c != '\n';
        });
        return makeError(QStringLiteral("must hold one JSON object"), source,
                         lineAt(bytes, first - bytes.cbegin()));
    }
    return doc.object();
}

int JsonFile::lineAt(const QByteArray &bytes, qsizetype offset)
{
    const qsizetype end = std::clamp<qsizetype>(offset, 0, bytes.size());
    return static_cast<int>(bytes.left(end).count('\n')) + 1;
}

int JsonFile::lineOfField(const QByteArray &bytes, const QString &field)
{
    if (field.isEmpty())
        return 0;
    // Only text QJsonDocument accepts: the walk below trusts the structure.
    QJsonParseError pe;
    QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError)
        return 0;
    const std::vector<int> lines = FieldLocator(bytes, field).find();
    return lines.size() == 1 ? lines.front() : 0;
}

Error JsonFile::withFieldLine(Error error, const QByteArray &bytes, const QString &path)
{
    if (error.line == 0 && error.file == path)
        error.line = lineOfField(bytes, error.field);
    return error;
}

} // namespace sc::calibration
