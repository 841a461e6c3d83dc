#include "core/profiles/ProfileDiff.h"

#include "core/learning/TuningProfileJson.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <map>

namespace sc::core::profiles {

namespace {

/// Leaf values by path, in the order the JSON writer gives (keys sorted, arrays in order).
void flatten(const QJsonValue &value, const QString &path, std::vector<std::pair<QString, QJsonValue>> &out)
{
    if (value.isObject()) {
        const QJsonObject o = value.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            flatten(it.value(), path.isEmpty() ? it.key() : path + QLatin1Char('.') + it.key(), out);
    } else if (value.isArray()) {
        const QJsonArray a = value.toArray();
        for (qsizetype i = 0; i < a.size(); ++i)
            flatten(a.at(i), QStringLiteral("%1[%2]").arg(path).arg(i), out);
    } else {
        out.emplace_back(path, value);
    }
}

} // namespace

QString FieldChange::text(const QJsonValue &value)
{
    if (value.isUndefined() || value.isNull())
        return QStringLiteral("—");
    if (value.isDouble())
        return QString::number(value.toDouble(), 'g', 10);
    if (value.isBool())
        return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (value.isString())
        return value.toString();
    return QString::fromUtf8(QJsonDocument(QJsonArray {value}).toJson(QJsonDocument::Compact));
}

std::vector<FieldChange> ProfileDiff::compute(const learning::TuningProfile &before,
                                              const learning::TuningProfile &after)
{
    std::vector<std::pair<QString, QJsonValue>> a, b;
    flatten(learning::TuningProfileJson::toJson(before), {}, a);
    flatten(learning::TuningProfileJson::toJson(after), {}, b);
    std::map<QString, QJsonValue> right(b.begin(), b.end());
    std::vector<FieldChange> out;
    for (const auto &[field, value] : a) {
        const auto it = right.find(field);
        const QJsonValue other = it == right.end() ? QJsonValue(QJsonValue::Undefined) : it->second;
        if (value != other)
            out.push_back({field, value, other});
        if (it != right.end())
            right.erase(it);
    }
    // Fields only the second has (a longer search_sizes list), in its order.
    for (const auto &[field, value] : b) {
        if (right.count(field))
            out.push_back({field, QJsonValue(QJsonValue::Undefined), value});
    }
    return out;
}

QJsonArray ProfileDiff::toJson(const std::vector<FieldChange> &changes)
{
    QJsonArray out;
    for (const FieldChange &c : changes)
        out.append(QJsonObject {{QStringLiteral("field"), c.field},
                                {QStringLiteral("before"), c.before.isUndefined() ? QJsonValue() : c.before},
                                {QStringLiteral("after"), c.after.isUndefined() ? QJsonValue() : c.after}});
    return out;
}

} // namespace sc::core::profiles
