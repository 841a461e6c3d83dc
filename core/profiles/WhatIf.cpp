#include "core/profiles/WhatIf.h"

#include "core/assembly/Campaign.h"

#include <QJsonArray>

namespace sc::core::profiles {

using calibration::Expected;

namespace {

QJsonValue optional(const std::optional<double> &v)
{
    return v ? QJsonValue(*v) : QJsonValue();
}

Expected<WhatIfCurve> curve(const learning::TuningProfile &profile, int assemblies, std::uint64_t seed,
                            const std::function<void()> &step, const device::CancelToken *cancel)
{
    assembly::CampaignOptions options;
    options.assemblies = assemblies;
    options.seed = seed;
    options.strategy = QStringLiteral("learned");
    // No database: the experience base starts empty and lives in memory only.
    options.profile = profile;
    auto report = assembly::Campaign::run(
        options, nullptr,
        [&](const assembly::AssemblyResult &) {
            if (step)
                step();
        },
        cancel);
    if (!report)
        return report.error();
    WhatIfCurve c;
    c.profileName = profile.name;
    c.profileVersion = profile.version;
    for (const auto &r : report->assemblies) {
        c.moves.push_back(r.moves);
        c.success.push_back(r.success);
    }
    c.summary = report->summary;
    return c;
}

} // namespace

QJsonObject WhatIfCurve::toJson() const
{
    QJsonArray m, s;
    for (int v : moves)
        m.append(v);
    for (bool v : success)
        s.append(v);
    return QJsonObject {
        {QStringLiteral("profile"),
         QJsonObject {{QStringLiteral("name"), profileName}, {QStringLiteral("version"), profileVersion}}},
        {QStringLiteral("moves"), m},
        {QStringLiteral("success"), s},
        {QStringLiteral("summary"),
         QJsonObject {{QStringLiteral("assemblies"), summary.assemblies},
                      {QStringLiteral("successes"), summary.successes},
                      {QStringLiteral("success_rate"), summary.successRate},
                      {QStringLiteral("gi_s"), optional(summary.giS)},
                      {QStringLiteral("gi_l"), optional(summary.giL)},
                      {QStringLiteral("mean_moves_first_10"), summary.meanMovesFirst10},
                      {QStringLiteral("mean_moves_last_20"), summary.meanMovesLast20},
                      {QStringLiteral("mean_cycle_time_s"), summary.meanCycleTimeS}}},
    };
}

QJsonObject WhatIfResult::toJson() const
{
    return QJsonObject {{QStringLiteral("assemblies"), assemblies},
                        {QStringLiteral("seed"), QString::number(seed)},
                        {QStringLiteral("candidate"), candidate.toJson()},
                        {QStringLiteral("active"), active.toJson()}};
}

Expected<WhatIfResult> WhatIf::run(const learning::TuningProfile &candidate,
                                   const learning::TuningProfile &active, int assemblies, std::uint64_t seed,
                                   const Progress &progress, const device::CancelToken *cancel)
{
    int done = 0;
    const int total = 2 * assemblies;
    const auto step = [&] {
        ++done;
        if (progress)
            progress(done, total);
    };
    WhatIfResult out;
    out.assemblies = assemblies;
    out.seed = seed;
    auto c = curve(candidate, assemblies, seed, step, cancel);
    if (!c)
        return c.error();
    auto a = curve(active, assemblies, seed, step, cancel);
    if (!a)
        return a.error();
    out.candidate = std::move(c).value();
    out.active = std::move(a).value();
    return out;
}

} // namespace sc::core::profiles
