#include "core/cli/MeshSimCommand.h"

#include "core/cli/ExitCode.h"
#include "core/sim/MeshingSimulation.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <vector>

namespace sc::core::cli {

void MeshSimCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("p-first"),
                      QStringLiteral("Probability of NOT meshing at the first contact (0..1)."),
                      QStringLiteral("P1")});
    parser.addOption({QStringLiteral("p-second"),
                      QStringLiteral("Probability of NOT meshing at every later contact (0..1)."),
                      QStringLiteral("P2")});
    parser.addOption({QStringLiteral("attempts"),
                      QStringLiteral("Number of assembly attempts (1..100000000)."), QStringLiteral("N")});
    parser.addOption({QStringLiteral("direction"),
                      QStringLiteral("Rotation direction, cw or ccw (default cw)."), QStringLiteral("cw|ccw"),
                      QStringLiteral("cw")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Seed of the random stream (default 1)."),
                      QStringLiteral("S"), QStringLiteral("1")});
}

int MeshSimCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("mesh-sim: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    for (const char *required : {"p-first", "p-second", "attempts"}) {
        if (!parser.isSet(QString::fromLatin1(required))) {
            out.error(QStringLiteral("mesh-sim: --%1 is required").arg(QString::fromLatin1(required)));
            return kExitUsage;
        }
    }
    bool ok1 = false, ok2 = false, ok3 = false, ok4 = false;
    sim::MeshingSimulation::Settings s;
    s.pNotMeshFirst = parser.value(QStringLiteral("p-first")).toDouble(&ok1);
    s.pNotMeshSecond = parser.value(QStringLiteral("p-second")).toDouble(&ok2);
    s.attempts = parser.value(QStringLiteral("attempts")).toLongLong(&ok3);
    s.seed = parser.value(QStringLiteral("seed")).toULongLong(&ok4);
    if (!ok1 || !ok2 || !ok3 || !ok4) {
        const QString which = !ok1 ? QStringLiteral("p-first")
                                   : (!ok2 ? QStringLiteral("p-second")
                                           : (!ok3 ? QStringLiteral("attempts") : QStringLiteral("seed")));
        out.error(
            QStringLiteral("mesh-sim: --%1 '%2' is not a valid number").arg(which, parser.value(which)));
        return kExitUsage;
    }
    const QString direction = parser.value(QStringLiteral("direction"));
    if (direction == QLatin1String("cw"))
        s.direction = sim::MeshingSimulation::Direction::Clockwise;
    else if (direction == QLatin1String("ccw"))
        s.direction = sim::MeshingSimulation::Direction::CounterClockwise;
    else {
        out.error(QStringLiteral("mesh-sim: --direction must be 'cw' or 'ccw', not '%1'").arg(direction));
        return kExitUsage;
    }
    auto simulation = sim::MeshingSimulation::create(s);
    if (!simulation) {
        out.error(
            QStringLiteral("mesh-sim: --%1: %2").arg(simulation.error().field, simulation.error().message));
        return kExitUsage;
    }
    const sim::MeshingSimulation::Result r = simulation->run();

    // The table's figures, for the text and the JSON alike.
    struct Row
    {
        double expected = 0.0;
        double cumulativePct = 0.0;
    };
    std::vector<Row> rows;
    std::int64_t cumulative = 0;
    int p90 = -1;
    for (std::size_t k = 0; k < r.histogram.size(); ++k) {
        cumulative += r.histogram[k];
        const double frac = static_cast<double>(cumulative) / static_cast<double>(s.attempts);
        if (p90 < 0 && frac >= 0.9)
            p90 = static_cast<int>(k);
        const double expected
            = sim::MeshingSimulation::probability(static_cast<int>(k), s.pNotMeshFirst, s.pNotMeshSecond)
            * static_cast<double>(s.attempts);
        rows.push_back({expected, 100.0 * frac});
    }

    if (out.json()) {
        // Every figure of the text, under the names it prints them with (units in the key).
        QJsonObject histogram;
        QJsonArray table;
        for (std::size_t k = 0; k < r.histogram.size(); ++k) {
            histogram.insert(QString::number(k), static_cast<qint64>(r.histogram[k]));
            table.append(QJsonObject {{QStringLiteral("rotation_deg"), static_cast<int>(k)},
                                      {QStringLiteral("attempts"), static_cast<qint64>(r.histogram[k])},
                                      {QStringLiteral("expected"), rows[k].expected},
                                      {QStringLiteral("cumulative_pct"), rows[k].cumulativePct}});
        }
        out.document(QJsonObject {
            {QStringLiteral("attempts"), static_cast<qint64>(s.attempts)},
            {QStringLiteral("direction"), direction},
            // A string: a 64-bit seed does not fit a JSON number (a double) exactly.
            {QStringLiteral("seed"), QString::number(s.seed)},
            {QStringLiteral("p_first"), s.pNotMeshFirst},
            {QStringLiteral("threshold_first"), sim::MeshingSimulation::threshold(s.pNotMeshFirst)},
            {QStringLiteral("effective_p_first"), sim::MeshingSimulation::effectiveNotMesh(s.pNotMeshFirst)},
            {QStringLiteral("p_second"), s.pNotMeshSecond},
            {QStringLiteral("threshold_second"), sim::MeshingSimulation::threshold(s.pNotMeshSecond)},
            {QStringLiteral("effective_p_second"),
             sim::MeshingSimulation::effectiveNotMesh(s.pNotMeshSecond)},
            {QStringLiteral("histogram"), histogram},
            {QStringLiteral("rotations"), table},
            {QStringLiteral("mean_deg"), r.meanDeg},
            {QStringLiteral("rotation_90pct_deg"), p90},
            {QStringLiteral("attempts_23_deg_or_more"), static_cast<qint64>(r.beyondThesisCounter)}});
        return kExitOk;
    }
    out.text(QStringLiteral(
                 "App. G2 meshing simulation: %1 attempts, %2, P(not mesh) first %3 (rule: random(100) > %4, "
                 "effective %5), later %6 (> %7, effective %8), seed %9")
                 .arg(s.attempts)
                 .arg(direction)
                 .arg(s.pNotMeshFirst)
                 .arg(sim::MeshingSimulation::threshold(s.pNotMeshFirst))
                 .arg(sim::MeshingSimulation::effectiveNotMesh(s.pNotMeshFirst))
                 .arg(s.pNotMeshSecond)
                 .arg(sim::MeshingSimulation::threshold(s.pNotMeshSecond))
                 .arg(sim::MeshingSimulation::effectiveNotMesh(s.pNotMeshSecond))
                 .arg(s.seed));
    out.text(QStringLiteral("rotation  attempts  expected   cumulative"));
    for (std::size_t k = 0; k < r.histogram.size(); ++k)
        out.text(QStringLiteral("%1°  %2  %3  %4%")
                     .arg(k, 7)
                     .arg(r.histogram[k], 8)
                     .arg(rows[k].expected, 9, 'f', 1)
                     .arg(rows[k].cumulativePct, 9, 'f', 2));
    out.text(
        QStringLiteral("mean %1°, 90% of attempts within 0 to %2° (Fig. 7.2's 'maximum rotation range'), "
                       "%3 attempt(s) at 23° or more (G2's count[23] drops them)")
            .arg(r.meanDeg, 0, 'f', 2)
            .arg(p90)
            .arg(r.beyondThesisCounter));
    return kExitOk;
}

} // namespace sc::core::cli
