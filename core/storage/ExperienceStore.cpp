#include "core/storage/ExperienceStore.h"

#include "core/storage/SqliteStatement.h"

#include "core/access/AuditLog.h"

#include "core/learning/ExampleSequence.h"
#include "core/learning/ExperienceCsv.h"

#include <QDateTime>
#include <QSqlError>
#include <QVariant>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace sc::core::storage {

using calibration::Expected;
using calibration::makeError;
using namespace sc::core::learning;

namespace {

QString sqlError(const QSqlQuery &q, const QString &what)
{
    return QStringLiteral("%1: %2").arg(what, q.lastError().text());
}

bool finitePose(const cell::Pose &p)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.theta);
}

bool finiteWrench(const calibration::Wrench &w)
{
    for (double v : w.v) {
        if (!std::isfinite(v))
            return false;
    }
    return true;
}

/// INSERT of many rows in one statement: binding and stepping one statement per row costs more
/// than the row itself. Statements are prepared once per row count and kept. The values stay
/// bound: written into the SQL as text they stored 16-25 % faster than through QSqlQuery, and
/// SQLite 3.40 read about 1 in 12,000 of them back one ulp off (tst_experiencestore,
/// numbersReadBackBitForBit).
class MultiRowInsert
{
public:
    MultiRowInsert(sqlite3 *db, QString head, int columns, int chunk, QString tail = {})
        : m_db(db)
        , m_head(std::move(head))
        , m_tail(std::move(tail))
        , m_columns(columns)
        , m_chunk(chunk)
    { }
    int chunk() const { return m_chunk; }
    int columns() const { return m_columns; }

    /// The prepared statement for @p rows rows (1…chunk()); nullptr when it cannot be prepared.
    SqliteStatement *statement(int rows, QString *error)
    {
        auto &slot = m_cache[rows];
        if (!slot) {
            QString row = QStringLiteral("(?");
            for (int c = 1; c < m_columns; ++c)
                row += QStringLiteral(", ?");
            row += QLatin1Char(')');
            QString sql = m_head + QStringLiteral(" VALUES ") + row;
            for (int r = 1; r < rows; ++r)
                sql += QStringLiteral(", ") + row;
            sql += m_tail;
            auto prepared = SqliteStatement::prepare(m_db, sql);
            if (!prepared) {
                *error = prepared.error().message;
                return nullptr;
            }
            slot = std::move(*prepared);
        }
        return slot.get();
    }

private:
    sqlite3 *m_db;
    QString m_head;
    QString m_tail;
    int m_columns;
    int m_chunk;
    std::map<int, std::unique_ptr<SqliteStatement>> m_cache;
};

} // namespace

struct ExperienceStore::Statements
{
    explicit Statements(sqlite3 *db)
        : insertMoves(
            db,
            QStringLiteral("INSERT INTO assembly_moves (assembly_id, move_index, phase, move_code, x, y, z, "
                           "theta, fx, fy, fz, mx, my, mz, state_before, e_before, state_key, e, outcome)"),
            19, 32)
        , insertSteps(db,
                      QStringLiteral(
                          "INSERT INTO experience_steps (sequence_id, step_index, state_key, move_code, e)"),
                      5, 64)
        , upsertStates(
              db,
              QStringLiteral("INSERT INTO experience_states (state_key, phase, fx, fy, fz, mx, my, mz, "
                             "first_assembly_id, visits)"),
              10, 64,
              // The keys of one statement are distinct (a set), as PostgreSQL requires.
              QStringLiteral(" ON CONFLICT (state_key) DO UPDATE SET visits = "
                             "experience_states.visits + excluded.visits"))
    { }
    std::unique_ptr<SqliteStatement> insertAssembly, insertMoveName, insertSequence;
    MultiRowInsert insertMoves, insertSteps, upsertStates;
    std::set<int> knownMoveCodes; ///< codes experience_moves is known to hold (committed)
    std::unique_ptr<SqliteStatement> nextAssemblyId, nextSequenceId;
};

Migration ExperienceStore::migration()
{
    return {
        3,
        QStringLiteral("experience"),
        {
            QStringLiteral(
                "CREATE TABLE assemblies (id INTEGER PRIMARY KEY, ordinal INTEGER NOT NULL, "
                "strategy VARCHAR(16) NOT NULL, part VARCHAR(16) NOT NULL, seed VARCHAR(20) NOT NULL, "
                "success INTEGER NOT NULL, abort_reason TEXT, cycle_time_s DOUBLE PRECISION NOT NULL, "
                "move_count INTEGER NOT NULL, task_moves INTEGER NOT NULL, "
                "visited_states INTEGER NOT NULL, new_states INTEGER NOT NULL, "
                "profile_name VARCHAR(64) NOT NULL, profile_version INTEGER NOT NULL, "
                "finished_at VARCHAR(32) NOT NULL)"),
            QStringLiteral(
                "CREATE TABLE assembly_moves (assembly_id INTEGER NOT NULL REFERENCES assemblies (id) "
                "ON DELETE CASCADE, move_index INTEGER NOT NULL, phase INTEGER NOT NULL, "
                "move_code INTEGER NOT NULL, x DOUBLE PRECISION NOT NULL, y DOUBLE PRECISION NOT NULL, "
                "z DOUBLE PRECISION NOT NULL, theta DOUBLE PRECISION NOT NULL, "
                "fx DOUBLE PRECISION NOT NULL, fy DOUBLE PRECISION NOT NULL, "
                "fz DOUBLE PRECISION NOT NULL, mx DOUBLE PRECISION NOT NULL, "
                "my DOUBLE PRECISION NOT NULL, mz DOUBLE PRECISION NOT NULL, "
                "state_before INTEGER NOT NULL, e_before DOUBLE PRECISION NOT NULL, "
                "state_key INTEGER NOT NULL, e DOUBLE PRECISION NOT NULL, outcome INTEGER NOT NULL, "
                "PRIMARY KEY (assembly_id, move_index))"),
            QStringLiteral("CREATE TABLE experience_moves (move_code INTEGER PRIMARY KEY, "
                           "name VARCHAR(16) NOT NULL)"),
            QStringLiteral(
                "CREATE TABLE experience_states (state_key INTEGER PRIMARY KEY, phase INTEGER NOT NULL, "
                "fx INTEGER NOT NULL, fy INTEGER NOT NULL, fz INTEGER NOT NULL, mx INTEGER NOT NULL, "
                "my INTEGER NOT NULL, mz INTEGER NOT NULL, first_assembly_id INTEGER REFERENCES "
                "assemblies (id) ON DELETE SET NULL, visits INTEGER NOT NULL)"),
            QStringLiteral("CREATE TABLE experience_sequences (id INTEGER PRIMARY KEY, assembly_id INTEGER "
                           "REFERENCES assemblies (id) ON DELETE SET NULL, origin VARCHAR(64) NOT NULL, "
                           "step_count INTEGER NOT NULL, total_e DOUBLE PRECISION NOT NULL, "
                           "created_at VARCHAR(32) NOT NULL)"),
            QStringLiteral(
                "CREATE TABLE experience_steps (sequence_id INTEGER NOT NULL REFERENCES "
                "experience_sequences (id) ON DELETE CASCADE, step_index INTEGER NOT NULL, "
                "state_key INTEGER NOT NULL, move_code INTEGER NOT NULL, e DOUBLE PRECISION NOT NULL, "
                "PRIMARY KEY (sequence_id, step_index))"),
            QStringLiteral(
                "CREATE INDEX experience_sequences_assembly ON experience_sequences (assembly_id)"),
        }};
}

ExperienceStore::ExperienceStore(Database &database)
    : m_db(database)
{ }

ExperienceStore::~ExperienceStore() = default;

Expected<void> ExperienceStore::prepare()
{
    if (m_statements)
        return {};
    sqlite3 *handle = SqliteStatement::handleOf(m_db.connection());
    if (!handle)
        return makeError(QStringLiteral("the experience store needs an open SQLite connection"), m_db.path());
    auto s = std::make_unique<Statements>(handle);
    for (auto [q, sql] : std::initializer_list<std::pair<std::unique_ptr<SqliteStatement> *, const char *>> {
             {&s->insertAssembly,
              "INSERT INTO assemblies (id, ordinal, strategy, part, seed, success, abort_reason, "
              "cycle_time_s, "
              "move_count, task_moves, visited_states, new_states, profile_name, profile_version, "
              "finished_at) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"},
             {&s->insertMoveName,
              "INSERT INTO experience_moves (move_code, name) VALUES (?, ?) ON CONFLICT (move_code) DO "
              "NOTHING"},
             {&s->insertSequence,
              "INSERT INTO experience_sequences (id, assembly_id, origin, step_count, total_e, created_at) "
              "VALUES (?, ?, ?, ?, ?, ?)"},
             {&s->nextAssemblyId, "SELECT COALESCE(MAX(id), 0) + 1 FROM assemblies"},
             {&s->nextSequenceId, "SELECT COALESCE(MAX(id), 0) + 1 FROM experience_sequences"},
         }) {
        auto prepared = SqliteStatement::prepare(handle, QString::fromLatin1(sql));
        if (!prepared)
            return makeError(QStringLiteral("cannot prepare '%1': %2")
                                 .arg(QString::fromLatin1(sql), prepared.error().message),
                             m_db.path());
        *q = std::move(*prepared);
    }
    m_statements = std::move(s);
    return {};
}

namespace {

QString sqlError(const SqliteStatement &q, const QString &what)
{
    return QStringLiteral("%1: %2").arg(what, q.error());
}

Expected<std::int64_t> nextId(SqliteStatement &q, const QString &path)
{
    const auto id = q.queryInteger();
    if (!id)
        return makeError(sqlError(q, QStringLiteral("cannot choose an id")), path);
    return *id;
}

/// Binds @p id, or NULL when it is 0 (an imported example has no assembly).
void bindId(SqliteStatement &q, int index, std::int64_t id)
{
    if (id == 0)
        q.bindNull(index);
    else
        q.bindInteger(index, id);
}

/// Inserts states (or counts one more visit of each), so the tables read by SQL alone.
/// @p firstAssembly is 0 for none (NULL).
Expected<void> upsertStates(MultiRowInsert &ins, const std::set<StateKey> &keys, std::int64_t firstAssembly,
                            int visits, const QString &path)
{
    std::vector<StateKey> all(keys.begin(), keys.end());
    const int n = static_cast<int>(all.size());
    for (int start = 0; start < n; start += ins.chunk()) {
        const int rows = std::min(ins.chunk(), n - start);
        QString why;
        SqliteStatement *q = ins.statement(rows, &why);
        if (!q)
            return makeError(QStringLiteral("cannot prepare the states: %1").arg(why), path);
        for (int r = 0; r < rows; ++r) {
            const StateKey key = all[static_cast<std::size_t>(start + r)];
            const auto state = State::fromKey(key);
            if (!state)
                return makeError(QStringLiteral("invalid state key %1").arg(key), path);
            const int b = r * ins.columns();
            q->bindInteger(b + 0, static_cast<std::int64_t>(key));
            q->bindInteger(b + 1, static_cast<int>(state->phase));
            for (int a = 0; a < kAxes; ++a)
                q->bindInteger(b + 2 + a, state->level(a));
            bindId(*q, b + 8, firstAssembly);
            q->bindInteger(b + 9, visits);
        }
        if (!q->exec())
            return makeError(sqlError(*q, QStringLiteral("cannot store the visited states")), path);
    }
    return {};
}

Expected<void> insertMoveNames(SqliteStatement &q, const std::set<int> &codes, const QString &path)
{
    for (const int code : codes) {
        const auto m = Move::fromCode(code);
        q.bindInteger(0, code);
        q.bindText(1, m ? m.value().name() : QStringLiteral("invalid"));
        if (!q.exec())
            return makeError(sqlError(q, QStringLiteral("cannot store move %1").arg(code)), path);
    }
    return {};
}

/// Stores one example with @p id; @p assembly is 0 for imported examples (NULL).
Expected<void> insertSequence(SqliteStatement &seqQ, MultiRowInsert &stepQ, std::uint32_t id,
                              std::int64_t assembly, const QString &origin,
                              const std::vector<SequenceStep> &steps, const QString &now, const QString &path)
{
    double total = 0.0;
    for (const auto &st : steps)
        total += st.e;
    seqQ.bindInteger(0, id);
    bindId(seqQ, 1, assembly);
    seqQ.bindText(2, origin);
    seqQ.bindInteger(3, static_cast<std::int64_t>(steps.size()));
    seqQ.bindReal(4, total);
    seqQ.bindText(5, now);
    if (!seqQ.exec())
        return makeError(sqlError(seqQ, QStringLiteral("cannot store example %1").arg(id)), path);
    const int n = static_cast<int>(steps.size());
    for (int start = 0; start < n; start += stepQ.chunk()) {
        const int rows = std::min(stepQ.chunk(), n - start);
        QString why;
        SqliteStatement *q = stepQ.statement(rows, &why);
        if (!q)
            return makeError(QStringLiteral("cannot prepare the steps of example %1: %2").arg(id).arg(why),
                             path);
        for (int r = 0; r < rows; ++r) {
            const SequenceStep &st = steps[static_cast<std::size_t>(start + r)];
            const int b = r * stepQ.columns();
            q->bindInteger(b + 0, id);
            q->bindInteger(b + 1, start + r);
            q->bindInteger(b + 2, static_cast<std::int64_t>(st.state));
            q->bindInteger(b + 3, st.move.code());
            q->bindReal(b + 4, st.e);
        }
        if (!q->exec())
            return makeError(
                sqlError(*q, QStringLiteral("cannot store steps %1… of example %2").arg(start).arg(id)),
                path);
    }
    return {};
}

} // namespace

Expected<ExperienceStore::Persisted> ExperienceStore::persistAssembly(AssemblyRecord &record,
                                                                      ExperienceBase *base)
{
    // Refuse what the database would silently turn into NULL (NaN) before anything is written.
    for (const MoveRecord &m : record.moves) {
        if (!m.move.isValid())
            return makeError(
                QStringLiteral("move %1 of assembly %2 is not a valid move").arg(m.index).arg(record.ordinal),
                m_db.path());
        if (!finitePose(m.commanded) || !finiteWrench(m.wrench) || !std::isfinite(m.e)
            || !std::isfinite(m.eBefore))
            return makeError(
                QStringLiteral("move %1 of assembly %2 holds a value that is not a finite number")
                    .arg(m.index)
                    .arg(record.ordinal),
                m_db.path());
    }
    if (!std::isfinite(record.cycleTimeS))
        return makeError(QStringLiteral("assembly %1: cycle time is not a finite number").arg(record.ordinal),
                         m_db.path());
    if (auto ok = prepare(); !ok)
        return ok.error();

    // Only the learning strategy's successes become examples: the fixed rule is the baseline
    // learning is measured against, so it must not teach the learner on the same parts.
    const std::vector<SequenceStep> example = record.success && record.strategy == QLatin1String("learned")
        ? ExampleSequence::extract(record.moves)
        : std::vector<SequenceStep> {};
    Persisted out;
    const QString path = m_db.path();
    const QString now = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    Statements &s = *m_statements;
    std::set<int> codes; // move codes to name in experience_moves

    auto result = m_db.transaction([&](QSqlDatabase &) -> Expected<void> {
        auto id = nextId(*s.nextAssemblyId, path);
        if (!id)
            return id.error();
        out.assemblyId = *id;

        int taskMoves = 0;
        for (const MoveRecord &m : record.moves)
            taskMoves += carriedTask(m.outcome) ? 1 : 0;
        SqliteStatement &a = *s.insertAssembly;
        a.bindInteger(0, out.assemblyId);
        a.bindInteger(1, record.ordinal);
        a.bindText(2, record.strategy);
        a.bindText(3, record.part);
        a.bindText(4, QString::number(record.seed));
        a.bindInteger(5, record.success ? 1 : 0);
        if (record.success)
            a.bindNull(6);
        else
            a.bindText(6, record.abortReason);
        a.bindReal(7, record.cycleTimeS);
        a.bindInteger(8, static_cast<std::int64_t>(record.moves.size()));
        a.bindInteger(9, taskMoves);
        a.bindInteger(10, record.visitedStates);
        a.bindInteger(11, record.newStates);
        a.bindText(12, record.profileName);
        a.bindInteger(13, record.profileVersion);
        a.bindText(14, now);
        if (!a.exec())
            return makeError(sqlError(a, QStringLiteral("cannot store assembly %1").arg(record.ordinal)),
                             path);

        std::set<StateKey> visited;
        MultiRowInsert &mi = s.insertMoves;
        const int n = static_cast<int>(record.moves.size());
        for (int first = 0; first < n; first += mi.chunk()) {
            const int rows = std::min(mi.chunk(), n - first);
            QString why;
            SqliteStatement *mq = mi.statement(rows, &why);
            if (!mq)
                return makeError(QStringLiteral("cannot prepare the moves: %1").arg(why), path);
            for (int r = 0; r < rows; ++r) {
                const MoveRecord &m = record.moves[static_cast<std::size_t>(first + r)];
                const int b = r * mi.columns();
                mq->bindInteger(b + 0, out.assemblyId);
                mq->bindInteger(b + 1, m.index);
                mq->bindInteger(b + 2, static_cast<int>(m.phase));
                mq->bindInteger(b + 3, m.move.code());
                mq->bindReal(b + 4, m.commanded.x);
                mq->bindReal(b + 5, m.commanded.y);
                mq->bindReal(b + 6, m.commanded.z);
                mq->bindReal(b + 7, m.commanded.theta);
                for (std::size_t i = 0; i < calibration::Wrench::kAxes; ++i)
                    mq->bindReal(b + 8 + static_cast<int>(i), m.wrench.v[i]);
                mq->bindInteger(b + 14, static_cast<std::int64_t>(m.stateBefore.key()));
                mq->bindReal(b + 15, m.eBefore);
                mq->bindInteger(b + 16, static_cast<std::int64_t>(m.state.key()));
                mq->bindReal(b + 17, m.e);
                mq->bindInteger(b + 18, static_cast<int>(m.outcome));
                codes.insert(m.move.code());
                visited.insert(m.stateBefore.key());
                visited.insert(m.state.key());
            }
            if (!mq->exec()) {
                // The database names the constraint; the message names the block of moves.
                return makeError(
                    sqlError(*mq,
                             QStringLiteral("cannot store moves %1…%2 of assembly %3")
                                 .arg(record.moves[static_cast<std::size_t>(first)].index)
                                 .arg(record.moves[static_cast<std::size_t>(first + rows - 1)].index)
                                 .arg(record.ordinal)),
                    path);
            }
        }
        if (auto ok = upsertStates(s.upsertStates, visited, out.assemblyId, 1, path); !ok)
            return ok;
        for (const int known : s.knownMoveCodes)
            codes.erase(known);
        if (auto ok = insertMoveNames(*s.insertMoveName, codes, path); !ok)
            return ok;

        if (!example.empty()) {
            auto seqId = nextId(*s.nextSequenceId, path);
            if (!seqId)
                return seqId.error();
            out.sequenceId = static_cast<std::uint32_t>(*seqId);
            out.sequenceSteps = example.size();
            if (auto ok = insertSequence(*s.insertSequence, s.insertSteps, out.sequenceId, out.assemblyId,
                                         QStringLiteral("assembly"), example, now, path);
                !ok)
                return ok;
        }
        return {};
    });
    if (!result)
        return result.error();

    record.id = out.assemblyId;
    s.knownMoveCodes.insert(codes.begin(), codes.end());
    if (base && out.sequenceId != 0)
        base->addSequence(example, out.assemblyId, out.sequenceId);
    return out;
}

Expected<void> ExperienceStore::load(ExperienceBase &base, std::unordered_set<StateKey> *visited)
{
    const QString path = m_db.path();
    QSqlQuery q(m_db.connection());
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT q.id, q.assembly_id, s.step_index, s.state_key, s.move_code, s.e "
                               "FROM experience_steps s JOIN experience_sequences q ON q.id = s.sequence_id "
                               "ORDER BY q.id, s.step_index")))
        return makeError(sqlError(q, QStringLiteral("cannot read the experience")), path);

    ExperienceBase loaded;
    std::uint32_t current = 0;
    std::int64_t currentAssembly = 0;
    std::vector<SequenceStep> steps;
    while (q.next()) {
        const auto id = static_cast<std::uint32_t>(q.value(0).toLongLong());
        if (id != current) {
            if (!steps.empty())
                loaded.addSequence(std::move(steps), currentAssembly, current);
            steps.clear();
            current = id;
            currentAssembly = q.value(1).toLongLong();
        }
        const int stepIndex = q.value(2).toInt();
        const auto key = static_cast<StateKey>(q.value(3).toLongLong());
        const auto move = Move::fromCode(q.value(4).toInt());
        if (stepIndex != static_cast<int>(steps.size()))
            return makeError(QStringLiteral("example %1 has a gap before step %2").arg(id).arg(stepIndex),
                             path, 0, QStringLiteral("experience_steps.step_index"));
        if (!State::fromKey(key))
            return makeError(
                QStringLiteral("example %1 step %2: %3 is not a state key").arg(id).arg(stepIndex).arg(key),
                path, 0, QStringLiteral("experience_steps.state_key"));
        if (!move)
            return makeError(QStringLiteral("example %1 step %2: %3 is not a move code")
                                 .arg(id)
                                 .arg(stepIndex)
                                 .arg(q.value(4).toInt()),
                             path, 0, QStringLiteral("experience_steps.move_code"));
        steps.push_back(SequenceStep {key, *move, q.value(5).toDouble()});
    }
    if (!steps.empty())
        loaded.addSequence(std::move(steps), currentAssembly, current);

    std::unordered_set<StateKey> states;
    if (visited) {
        if (!q.exec(QStringLiteral("SELECT state_key FROM experience_states")))
            return makeError(sqlError(q, QStringLiteral("cannot read the visited states")), path);
        while (q.next())
            states.insert(static_cast<StateKey>(q.value(0).toLongLong()));
        *visited = std::move(states);
    }
    base = std::move(loaded);
    return {};
}

Expected<AssemblyRecord> ExperienceStore::assembly(std::int64_t id)
{
    const QString path = m_db.path();
    QSqlQuery q(m_db.connection());
    q.prepare(QStringLiteral(
        "SELECT ordinal, strategy, part, seed, success, abort_reason, cycle_time_s, "
        "visited_states, new_states, profile_name, profile_version FROM assemblies WHERE id = ?"));
    q.addBindValue(static_cast<qint64>(id));
    if (!q.exec())
        return makeError(sqlError(q, QStringLiteral("cannot read assembly %1").arg(id)), path);
    if (!q.next())
        return makeError(QStringLiteral("has no assembly %1").arg(id), path);
    AssemblyRecord r;
    r.id = id;
    r.ordinal = q.value(0).toInt();
    r.strategy = q.value(1).toString();
    r.part = q.value(2).toString();
    r.seed = q.value(3).toString().toULongLong();
    r.success = q.value(4).toInt() != 0;
    r.abortReason = q.value(5).toString();
    r.cycleTimeS = q.value(6).toDouble();
    r.visitedStates = q.value(7).toInt();
    r.newStates = q.value(8).toInt();
    r.profileName = q.value(9).toString();
    r.profileVersion = q.value(10).toInt();

    q.prepare(QStringLiteral("SELECT move_index, phase, move_code, x, y, z, theta, fx, fy, fz, mx, my, mz, "
                             "state_before, e_before, state_key, e, outcome FROM assembly_moves "
                             "WHERE assembly_id = ? ORDER BY move_index"));
    q.addBindValue(static_cast<qint64>(id));
    if (!q.exec())
        return makeError(sqlError(q, QStringLiteral("cannot read the moves of assembly %1").arg(id)), path);
    while (q.next()) {
        MoveRecord m;
        m.index = q.value(0).toInt();
        const int phase = q.value(1).toInt();
        const auto move = Move::fromCode(q.value(2).toInt());
        const auto before = State::fromKey(static_cast<StateKey>(q.value(13).toLongLong()));
        const auto after = State::fromKey(static_cast<StateKey>(q.value(15).toLongLong()));
        const int outcome = q.value(17).toInt();
        if (phase < 0 || phase >= kTaskPhaseCount || !move || !before || !after || outcome < 0
            || outcome > static_cast<int>(MoveOutcome::Retracted))
            return makeError(QStringLiteral("move %1 of assembly %2 is damaged").arg(m.index).arg(id), path,
                             0, QStringLiteral("assembly_moves"));
        m.phase = static_cast<TaskPhase>(phase);
        m.move = *move;
        m.commanded
            = {q.value(3).toDouble(), q.value(4).toDouble(), q.value(5).toDouble(), q.value(6).toDouble()};
        for (int i = 0; i < 6; ++i)
            m.wrench.v[static_cast<std::size_t>(i)] = q.value(7 + i).toDouble();
        m.stateBefore = *before;
        m.eBefore = q.value(14).toDouble();
        m.state = *after;
        m.e = q.value(16).toDouble();
        m.outcome = static_cast<MoveOutcome>(outcome);
        r.moves.push_back(m);
    }
    return r;
}

Expected<std::int64_t> ExperienceStore::assemblyCount()
{
    QSqlQuery q(m_db.connection());
    if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM assemblies")) || !q.next())
        return makeError(sqlError(q, QStringLiteral("cannot count assemblies")), m_db.path());
    return q.value(0).toLongLong();
}

Expected<std::size_t> ExperienceStore::exportCsv(const QString &path, const access::Session &session)
{
    if (auto allowed = session.require(access::Permission::ManageExperience); !allowed)
        return allowed.error();
    ExperienceBase base;
    if (auto ok = load(base); !ok)
        return ok.error();
    if (auto ok = ExperienceCsv::write(path, base.sequences()); !ok)
        return ok.error();
    return base.sequenceCount();
}

Expected<std::size_t> ExperienceStore::importCsv(const QString &csvPath, ImportMode mode,
                                                 const access::Session &session, ExperienceBase *base)
{
    if (auto allowed = session.require(access::Permission::ManageExperience); !allowed)
        return allowed.error();
    auto read = ExperienceCsv::read(csvPath);
    if (!read)
        return read.error();
    if (auto ok = prepare(); !ok)
        return ok.error();
    const QString path = m_db.path();
    const QString now = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
    const QString origin = QStringLiteral("import");
    Statements &s = *m_statements;
    auto result = m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        if (mode == ImportMode::Replace) {
            for (const char *sql : {"DELETE FROM experience_steps", "DELETE FROM experience_sequences"}) {
                if (!q.exec(QString::fromLatin1(sql)))
                    return makeError(sqlError(q, QStringLiteral("cannot replace the experience")), path);
            }
        }
        auto first = nextId(*s.nextSequenceId, path);
        if (!first)
            return first.error();
        auto id = static_cast<std::uint32_t>(*first);
        std::set<StateKey> states;
        std::set<int> codes;
        for (const ExampleSequence &seq : *read) {
            if (auto ok
                = insertSequence(*s.insertSequence, s.insertSteps, id++, 0, origin, seq.steps, now, path);
                !ok)
                return ok;
            for (const auto &st : seq.steps) {
                states.insert(st.state);
                codes.insert(st.move.code());
            }
        }
        if (auto ok = upsertStates(s.upsertStates, states, 0, 0, path); !ok)
            return ok;
        auto audit = access::AuditLog::append(
            db, session, QStringLiteral("experience.import"), path,
            mode == ImportMode::Replace ? QStringLiteral("stored examples replaced")
                                        : QStringLiteral("stored examples kept"),
            QStringLiteral("%1 examples from %2 (%3)")
                .arg(read->size())
                .arg(csvPath,
                     mode == ImportMode::Replace ? QStringLiteral("replace") : QStringLiteral("append")));
        if (!audit)
            return audit.error();
        return insertMoveNames(*s.insertMoveName, codes, path);
    });
    if (!result)
        return result.error();
    if (base) {
        if (auto ok = load(*base); !ok)
            return ok.error();
    }
    return read->size();
}

Expected<void> ExperienceStore::reset(const access::Session &session, ExperienceBase *base)
{
    if (auto allowed = session.require(access::Permission::ManageExperience); !allowed)
        return allowed.error();
    const QString path = m_db.path();
    auto result = m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        for (const char *sql : {"DELETE FROM experience_steps", "DELETE FROM experience_sequences",
                                "DELETE FROM experience_states"}) {
            if (!q.exec(QString::fromLatin1(sql)))
                return makeError(sqlError(q, QStringLiteral("cannot reset the experience")), path);
        }
        auto audit = access::AuditLog::append(db, session, QStringLiteral("experience.reset"), path,
                                              QStringLiteral("experience database"), QStringLiteral("empty"));
        if (!audit)
            return audit.error();
        return {};
    });
    if (!result)
        return result;
    if (base)
        base->reset();
    return {};
}

} // namespace sc::core::storage
