#include "core/profiles/EdgeProposal.h"

#include "calibration/Wrench.h"

#include <QJsonArray>

namespace sc::core::profiles {

QJsonObject EdgeProposal::toJson() const
{
    QJsonObject axes;
    for (std::size_t a = 0; a < learning::kAxes; ++a) {
        QJsonArray negative, positive, why;
        for (double v : profile.edges[a].negative)
            negative.append(v);
        for (double v : profile.edges[a].positive)
            positive.append(v);
        for (const QString &line : reasoning[a])
            why.append(line);
        axes.insert(QString::fromLatin1(calibration::Wrench::kAxisNames[a]),
                    QJsonObject {{QStringLiteral("negative"), negative},
                                 {QStringLiteral("positive"), positive},
                                 {QStringLiteral("sigma"), sigma[a]},
                                 {QStringLiteral("min_spacing"), k * sigma[a]},
                                 {QStringLiteral("readings"), readings[a]},
                                 {QStringLiteral("reasoning"), why}});
    }
    return QJsonObject {{QStringLiteral("k"), k}, {QStringLiteral("axes"), axes}};
}

} // namespace sc::core::profiles
