#include "core/storage/StoredRunReader.h"

#include "core/learning/GradingIndices.h"
#include "core/storage/Database.h"

#include <QSqlError>
#include <QSqlQuery>

#include <map>

namespace sc::core::storage {

namespace {

QString sqlError(const QSqlQuery &q, const QString &what)
{
    return QStringLiteral("%1: %2").arg(what, q.lastError().text());
}

} // namespace

calibration::Expected<std::vector<StoredRun>> StoredRunReader::load(const Database &database,
                                                                    int excludeFirst)
{
    QSqlQuery q(database.connection());
    q.setForwardOnly(true);
    // How many example states each assembly added to the experience base: a state counts from
    // the first sequence that contains it (imported sequences have no assembly: id 0).
    std::map<std::int64_t, std::int64_t> addedStates;
    if (!q.exec(
            QStringLiteral("SELECT first_id, COUNT(*) FROM (SELECT st.state_key AS state_key, "
                           "MIN(COALESCE(sq.assembly_id, 0)) AS first_id FROM experience_steps st "
                           "JOIN experience_sequences sq ON sq.id = st.sequence_id GROUP BY st.state_key) f "
                           "GROUP BY first_id ORDER BY first_id")))
        return calibration::makeError(sqlError(q, QStringLiteral("cannot read the experience states")),
                                      database.path());
    while (q.next())
        addedStates[q.value(0).toLongLong()] = q.value(1).toLongLong();
    q.finish();

    if (!q.exec(QStringLiteral(
            "SELECT id, ordinal, strategy, part, seed, success, abort_reason, cycle_time_s, move_count, "
            "task_moves, visited_states, new_states, finished_at FROM assemblies ORDER BY id")))
        return calibration::makeError(sqlError(q, QStringLiteral("cannot read the assembly history")),
                                      database.path());

    std::vector<StoredRun> runs;
    auto added = addedStates.cbegin();
    std::int64_t experience = 0;
    int lastOrdinal = 0;
    while (q.next()) {
        const std::int64_t id = q.value(0).toLongLong();
        while (added != addedStates.cend() && added->first <= id) {
            experience += added->second;
            ++added;
        }
        const int ordinal = q.value(1).toInt();
        const QString strategy = q.value(2).toString();
        const QString part = q.value(3).toString();
        if (runs.empty() || runs.back().strategy != strategy || runs.back().part != part
            || ordinal != lastOrdinal + 1) {
            StoredRun run;
            run.strategy = strategy;
            run.part = part;
            bool ok = false;
            const auto seed = q.value(4).toString().toULongLong(&ok);
            if (ok)
                run.seed = seed;
            run.startedAt = q.value(12).toString();
            run.firstAssemblyId = id;
            runs.push_back(std::move(run));
        }
        lastOrdinal = ordinal;

        learning::AssemblyTally t;
        t.ordinal = ordinal;
        t.moves = q.value(8).toInt();
        t.taskMoves = q.value(9).toInt();
        t.visitedStates = q.value(10).toInt();
        t.newStates = q.value(11).toInt();
        StoredRun::Point p;
        p.index = ordinal;
        p.success = q.value(5).toInt() != 0;
        p.abortReason = q.value(6).toString();
        p.moves = t.moves;
        p.taskMoves = t.taskMoves;
        p.visitedStates = t.visitedStates;
        p.newStates = t.newStates;
        p.cycleTimeS = q.value(7).toDouble();
        p.giS = learning::GradingIndices::giS(t, excludeFirst);
        p.giL = learning::GradingIndices::giL(t);
        p.experienceStates = experience;
        runs.back().points.push_back(std::move(p));
    }
    if (q.lastError().isValid())
        return calibration::makeError(sqlError(q, QStringLiteral("cannot read the assembly history")),
                                      database.path());
    return runs;
}

} // namespace sc::core::storage
