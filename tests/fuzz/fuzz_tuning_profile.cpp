// Fuzzes the tuning-profile reader (JSON → TuningProfile with field-by-field validation).
#include "core/learning/TuningProfileJson.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QJsonDocument doc
        = QJsonDocument::fromJson(QByteArray(reinterpret_cast<const char *>(data), qsizetype(size)));
    if (!doc.isObject())
        return 0;
    auto profile = sc::core::learning::TuningProfileJson::fromJson(doc.object(), QStringLiteral("fuzz.json"));
    if (!profile)
        (void)profile.error().toString();
    return 0;
}
