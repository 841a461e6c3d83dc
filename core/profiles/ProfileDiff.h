#pragma once

#include "core/learning/TuningProfile.h"

#include <QJsonArray>
#include <QJsonValue>
#include <QString>

#include <vector>

namespace sc::core::profiles {

/// @brief One field that differs between two profiles: its JSON path and both values (in the
/// units of the JSON file: mm, deg, N, N·m). A value missing on one side is undefined.
struct FieldChange
{
    QString field; ///< e.g. "edges.Fz.negative[2]", "increments.z_mm", "search_sizes[1]"
    QJsonValue before;
    QJsonValue after;

    /// A value as the diff prints it ("—" for a missing one).
    static QString text(const QJsonValue &value);
};

/**
 * @brief The field-by-field difference of two tuning profiles, named by the JSON field paths
 * of TuningProfileJson so that an engineer finds each change in the file.
 */
class ProfileDiff
{
public:
    /// @brief Every leaf field of @p before and @p after whose values differ, in file order.
    static std::vector<FieldChange> compute(const learning::TuningProfile &before,
                                            const learning::TuningProfile &after);
    /// @brief The changes as a JSON array of {field, before, after}.
    static QJsonArray toJson(const std::vector<FieldChange> &changes);
};

} // namespace sc::core::profiles
