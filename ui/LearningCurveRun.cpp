#include "ui/LearningCurveRun.h"

#include <QCoreApplication>

#include <algorithm>

namespace sc::ui {

LearningCurveRun::Point LearningCurveRun::pointOf(const core::assembly::AssemblyResult &result)
{
    Point p;
    p.index = result.index;
    p.success = result.success;
    p.abortReason = result.abortReason;
    p.moves = result.moves;
    p.taskMoves = result.taskMoves;
    p.visitedStates = result.visitedStates;
    p.newStates = result.newStates;
    p.cycleTimeS = result.cycleTimeS;
    p.giS = result.giS;
    p.giL = result.giL;
    p.experienceStates = result.experienceStates;
    return p;
}

QString LearningCurveRun::label() const
{
    const QString what = QStringLiteral("%1 · %2 · seed %3 · %4 assemblies")
                             .arg(strategy, part, seed ? QString::number(*seed) : QStringLiteral("?"))
                             .arg(points.size());
    switch (source) {
    case Source::Live:
        return QCoreApplication::translate("LearningCurveRun", "Current batch: %1").arg(what);
    case Source::Csv:
        return QCoreApplication::translate("LearningCurveRun", "%1: %2").arg(origin, what);
    case Source::Database:
        break;
    }
    // Numbered 1, 2, … as stored: the first assembly's database id ("#21") means nothing to a user.
    return QCoreApplication::translate("LearningCurveRun", "Run %1 (%2): %3")
        .arg(number > 0 ? QString::number(number) : QStringLiteral("#%1").arg(firstAssemblyId))
        .arg(startedAt.left(16).replace(QLatin1Char('T'), QLatin1Char(' ')), what);
}

QString LearningCurveRun::shortName() const
{
    const QString base = strategy + QLatin1Char('/') + part;
    switch (source) {
    case Source::Live:
        return base + QCoreApplication::translate("LearningCurveRun", " (live)");
    case Source::Csv:
        return base + QStringLiteral(" (") + origin + QLatin1Char(')');
    case Source::Database:
        break;
    }
    return tag() + QStringLiteral(": ") + base;
}

QString LearningCurveRun::tag() const
{
    if (source != Source::Database)
        return shortName();
    return number > 0 ? QCoreApplication::translate("LearningCurveRun", "run %1").arg(number)
                      : QStringLiteral("#%1").arg(firstAssemblyId);
}

std::vector<double> LearningCurveRun::cumulativeSuccessRate() const
{
    std::vector<double> out;
    out.reserve(points.size());
    int successes = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        successes += points[i].success ? 1 : 0;
        out.push_back(static_cast<double>(successes) / static_cast<double>(i + 1));
    }
    return out;
}

LearningCurveRun::Totals LearningCurveRun::totals() const
{
    Totals t;
    t.assemblies = static_cast<int>(points.size());
    if (points.empty())
        return t;
    long long task = 0, graded = 0, fresh = 0, visited = 0, moves10 = 0, moves20 = 0;
    double cycle = 0.0;
    const std::size_t n = points.size();
    const std::size_t first10 = std::min<std::size_t>(10, n);
    const std::size_t last20 = std::min<std::size_t>(20, n);
    for (std::size_t i = 0; i < n; ++i) {
        const Point &p = points[i];
        t.successes += p.success ? 1 : 0;
        if (p.giS) {
            task += p.taskMoves;
            graded += p.moves;
        }
        fresh += p.newStates;
        visited += p.visitedStates;
        cycle += p.cycleTimeS;
        if (i < first10)
            moves10 += p.moves;
        if (i >= n - last20)
            moves20 += p.moves;
    }
    t.successRate = static_cast<double>(t.successes) / static_cast<double>(n);
    if (graded > 0)
        t.giS = static_cast<double>(task) / static_cast<double>(graded);
    if (visited > 0)
        t.giL = static_cast<double>(fresh) / static_cast<double>(visited);
    t.meanMovesFirst10 = static_cast<double>(moves10) / static_cast<double>(first10);
    t.meanMovesLast20 = static_cast<double>(moves20) / static_cast<double>(last20);
    t.meanCycleTimeS = cycle / static_cast<double>(n);
    t.experienceStates = points.back().experienceStates;
    return t;
}

bool LearningCurveRun::continuedBy(const core::assembly::AssemblyResult &result) const
{
    return !points.empty() && result.strategy == strategy && result.part == part && result.seed == seed
        && result.index == points.back().index + 1;
}

} // namespace sc::ui
