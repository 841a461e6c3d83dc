#include "calibration/JsonFile.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>

namespace sc::calibration {

Expected<QJsonObject> JsonFile::readObject(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot be read: ") + file.errorString(), path);
    return parseObject(file.readAll(), path);
}

Expected<QJsonObject> JsonFile::parseObject(const QByteArray &bytes, const QString &source)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError)
        return makeError(
            QStringLiteral("is not valid JSON (%1 at offset %2)").arg(pe.errorString()).arg(pe.offset),
            source, lineAt(bytes, pe.offset));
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

} // namespace sc::calibration
