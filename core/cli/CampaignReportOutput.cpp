#include "core/cli/CampaignReportOutput.h"

#include <QJsonArray>
#include <QJsonObject>

#include <map>

namespace sc::core::cli {

namespace {

QJsonValue optionalNumber(const std::optional<double> &v)
{
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

} // namespace

void CampaignReportOutput::write(const assembly::Campaign::Report &report, const QString &heading,
                                 int excludeFirst, CliOutput &out)
{
    const assembly::CampaignSummary &s = report.summary;
    if (out.json()) {
        QJsonArray list;
        for (const assembly::AssemblyResult &r : report.assemblies) {
            list.append(QJsonObject {
                {QStringLiteral("index"), r.index},
                {QStringLiteral("success"), r.success},
                {QStringLiteral("abort_reason"),
                 r.success ? QJsonValue(QJsonValue::Null) : QJsonValue(r.abortReason)},
                {QStringLiteral("moves"), r.moves},
                {QStringLiteral("task_moves"), r.taskMoves},
                {QStringLiteral("visited_states"), r.visitedStates},
                {QStringLiteral("new_states"), r.newStates},
                {QStringLiteral("cycle_time_s"), r.cycleTimeS},
                {QStringLiteral("oracle_moves"), r.oracleMoves},
            });
        }
        out.document(QJsonObject {
            {QStringLiteral("assemblies"), list},
            {QStringLiteral("summary"),
             QJsonObject {
                 {QStringLiteral("success_rate"), s.successRate},
                 {QStringLiteral("gi_s"), optionalNumber(s.giS)},
                 {QStringLiteral("gi_l"), optionalNumber(s.giL)},
                 {QStringLiteral("mean_moves_first10"), s.meanMovesFirst10},
                 {QStringLiteral("mean_moves_last20"), s.meanMovesLast20},
             }},
        });
        return;
    }
    std::map<QString, int> reasons;
    double oracle = 0.0;
    for (const assembly::AssemblyResult &r : report.assemblies) {
        oracle += r.oracleMoves;
        if (!r.success)
            ++reasons[r.abortReason];
    }
    if (!report.assemblies.empty()) // no assemblies, no mean (rather than "nan")
        oracle /= static_cast<double>(report.assemblies.size());
    const auto fmt = [](const std::optional<double> &v) {
        return v ? QString::number(*v, 'f', 3) : QStringLiteral("—");
    };
    out.text(heading);
    out.text(QStringLiteral("  assemblies           %1").arg(s.assemblies));
    out.text(QStringLiteral("  successes            %1 (%2 %)")
                 .arg(s.successes)
                 .arg(100.0 * s.successRate, 0, 'f', 1));
    out.text(QStringLiteral("  GI_S                 %1  (first %2 excluded, §7.3.2)")
                 .arg(fmt(s.giS))
                 .arg(excludeFirst));
    out.text(QStringLiteral("  GI_L                 %1").arg(fmt(s.giL)));
    out.text(QStringLiteral("  mean moves, first 10 %1").arg(s.meanMovesFirst10, 0, 'f', 2));
    out.text(QStringLiteral("  mean moves, last 20  %1").arg(s.meanMovesLast20, 0, 'f', 2));
    out.text(QStringLiteral("  mean oracle moves    %1").arg(oracle, 0, 'f', 2));
    out.text(QStringLiteral("  mean cycle time      %1 s").arg(s.meanCycleTimeS, 0, 'f', 1));
    for (const auto &[reason, n] : reasons)
        out.text(QStringLiteral("  aborted: %1 × %2").arg(n).arg(reason));
}

} // namespace sc::core::cli
