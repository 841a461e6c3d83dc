#include "core/profiles/RecordedAssemblies.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>

#include <algorithm>
#include <map>
#include <set>

namespace sc::core::profiles {

using calibration::Expected;
using calibration::makeError;
using namespace sc::core::learning;

Expected<std::int64_t> RecordedAssemblies::count(const storage::Database &database)
{
    QSqlQuery q(database.connection());
    if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM assemblies")) || !q.next())
        return makeError(QStringLiteral("cannot count assemblies: ") + q.lastError().text(), database.path());
    return q.value(0).toLongLong();
}

Expected<std::vector<AssemblyRecord>> RecordedAssemblies::load(const storage::Database &database,
                                                               const std::vector<std::int64_t> &ids)
{
    const QString path = database.path();
    const std::set<std::int64_t> wanted(ids.begin(), ids.end());
    QSqlQuery q(database.connection());
    q.setForwardOnly(true);
    if (!q.exec(
            QStringLiteral("SELECT id, ordinal, strategy, part, seed, success, abort_reason, cycle_time_s, "
                           "visited_states, new_states, profile_name, profile_version FROM assemblies "
                           "ORDER BY id")))
        return makeError(QStringLiteral("cannot read the assemblies: ") + q.lastError().text(), path);
    std::vector<AssemblyRecord> out;
    std::map<std::int64_t, std::size_t> index;
    while (q.next()) {
        const std::int64_t id = q.value(0).toLongLong();
        if (!wanted.empty() && !wanted.count(id))
            continue;
        AssemblyRecord r;
        r.id = id;
        r.ordinal = q.value(1).toInt();
        r.strategy = q.value(2).toString();
        r.part = q.value(3).toString();
        r.seed = q.value(4).toString().toULongLong();
        r.success = q.value(5).toInt() != 0;
        r.abortReason = q.value(6).toString();
        r.cycleTimeS = q.value(7).toDouble();
        r.visitedStates = q.value(8).toInt();
        r.newStates = q.value(9).toInt();
        r.profileName = q.value(10).toString();
        r.profileVersion = q.value(11).toInt();
        index[id] = out.size();
        out.push_back(std::move(r));
    }
    for (const std::int64_t id : wanted) {
        if (!index.count(id))
            return makeError(QStringLiteral("has no assembly %1").arg(id), path, 0,
                             QStringLiteral("assemblies"));
    }
    if (out.empty())
        return out;

    if (!q.exec(
            QStringLiteral("SELECT assembly_id, move_index, phase, move_code, x, y, z, theta, fx, fy, fz, "
                           "mx, my, mz, state_before, e_before, state_key, e, outcome FROM assembly_moves "
                           "ORDER BY assembly_id, move_index")))
        return makeError(QStringLiteral("cannot read the recorded moves: ") + q.lastError().text(), path);
    while (q.next()) {
        const auto it = index.find(q.value(0).toLongLong());
        if (it == index.end())
            continue;
        AssemblyRecord &r = out[it->second];
        MoveRecord m;
        m.index = q.value(1).toInt();
        const int phase = q.value(2).toInt();
        const auto move = Move::fromCode(q.value(3).toInt());
        const auto before = State::fromKey(static_cast<StateKey>(q.value(14).toLongLong()));
        const auto after = State::fromKey(static_cast<StateKey>(q.value(16).toLongLong()));
        const int outcome = q.value(18).toInt();
        if (phase < 0 || phase >= kTaskPhaseCount || !move || !before || !after || outcome < 0
            || outcome > static_cast<int>(MoveOutcome::Retracted))
            return makeError(QStringLiteral("move %1 of assembly %2 is damaged").arg(m.index).arg(r.id), path,
                             0, QStringLiteral("assembly_moves"));
        m.phase = static_cast<TaskPhase>(phase);
        m.move = *move;
        m.commanded
            = {q.value(4).toDouble(), q.value(5).toDouble(), q.value(6).toDouble(), q.value(7).toDouble()};
        for (std::size_t i = 0; i < 6; ++i)
            m.wrench.v[i] = q.value(8 + static_cast<int>(i)).toDouble();
        m.stateBefore = *before;
        m.eBefore = q.value(15).toDouble();
        m.state = *after;
        m.e = q.value(17).toDouble();
        m.outcome = static_cast<MoveOutcome>(outcome);
        r.moves.push_back(m);
    }
    return out;
}

} // namespace sc::core::profiles
