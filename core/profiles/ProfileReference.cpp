#include "core/profiles/ProfileReference.h"

#include "core/learning/TuningProfileJson.h"
#include "core/profiles/ProfileStore.h"

#include <QFileInfo>

namespace sc::core::profiles {

using calibration::Expected;
using calibration::makeError;

bool ProfileReference::isFile(const QString &spec)
{
    return spec.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) || QFileInfo(spec).isFile();
}

Expected<std::pair<QString, std::optional<int>>> ProfileReference::parseName(const QString &spec)
{
    const qsizetype at = spec.lastIndexOf(QLatin1Char('@'));
    if (at < 0)
        return std::pair<QString, std::optional<int>>(spec, std::nullopt);
    bool ok = false;
    const int version = spec.mid(at + 1).toInt(&ok);
    if (!ok || version < 1)
        return makeError(QStringLiteral("'%1' is not a profile version (NAME@VERSION, VERSION 1 or more)")
                             .arg(spec.mid(at + 1)),
                         {}, 0, QStringLiteral("version"));
    return std::pair<QString, std::optional<int>>(spec.left(at), version);
}

Expected<learning::TuningProfile> ProfileReference::resolve(const QString &spec, const ProfileStore *store)
{
    if (isFile(spec))
        return learning::TuningProfileJson::read(spec);
    auto name = parseName(spec);
    if (!name)
        return name.error();
    if (!store)
        return makeError(
            QStringLiteral("'%1' is neither a profile file nor, without a database, a stored profile")
                .arg(spec));
    auto stored = store->getOrBuiltIn(name->first, name->second);
    if (!stored)
        return stored.error();
    return stored->profile;
}

} // namespace sc::core::profiles
