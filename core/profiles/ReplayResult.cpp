#include "core/profiles/ReplayResult.h"

#include "calibration/Wrench.h"

#include <QJsonArray>

namespace sc::core::profiles {

QJsonObject ReplayResult::toJson() const
{
    const auto optional = [](const std::optional<double> &v) { return v ? QJsonValue(*v) : QJsonValue(); };
    QJsonObject histogram;
    for (std::size_t a = 0; a < learning::kAxes; ++a) {
        QJsonArray counts;
        for (int c : levelHistogram[a])
            counts.append(c);
        histogram.insert(QString::fromLatin1(calibration::Wrench::kAxisNames[a]), counts);
    }
    QJsonObject crossings;
    for (std::size_t f = 0; f < 3; ++f)
        crossings.insert(QString::fromLatin1(calibration::Wrench::kAxisNames[f]),
                         thresholdCrossingsPerAxis[f]);
    return QJsonObject {
        {QStringLiteral("assemblies"), assemblies},
        {QStringLiteral("moves"), moves},
        {QStringLiteral("distinct_states"), distinctStates},
        {QStringLiteral("recorded_distinct_states"), recordedDistinctStates},
        {QStringLiteral("states_changed"), statesChanged},
        {QStringLiteral("gi_l"), optional(giL)},
        {QStringLiteral("recorded_gi_l"), optional(recordedGiL)},
        {QStringLiteral("level_histogram_levels"), QStringLiteral("-5..5")},
        {QStringLiteral("level_histogram"), histogram},
        {QStringLiteral("threshold_crossings"), thresholdCrossings},
        {QStringLiteral("threshold_crossings_per_axis"), crossings},
    };
}

} // namespace sc::core::profiles
