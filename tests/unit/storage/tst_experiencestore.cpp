#include "core/learning/ExperienceCsv.h"
#include "core/learning/GradingIndices.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"
#include "core/storage/Schema.h"

#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>
#include <limits>

using namespace sc::core::learning;
using namespace sc::core::storage;

namespace {

State st(TaskPhase phase, std::initializer_list<int> levels)
{
    State s;
    s.phase = phase;
    std::size_t i = 0;
    for (int l : levels)
        s.levels[i++] = static_cast<std::int8_t>(l);
    return s;
}

MoveRecord rec(int index, TaskPhase phase, State before, Move move, MoveOutcome outcome, State after)
{
    MoveRecord r;
    r.index = index;
    r.phase = phase;
    r.move = move;
    r.commanded = {0.1 + 0.0005 * index, -0.2, 0.05 - 0.0004 * index, 0.01 * index};
    r.wrench.v = {0.5 * index, -1.0, -12.5, 0.01, -0.02, 0.003 * index};
    r.stateBefore = before;
    r.state = after;
    const LevelWeights w {TuningProfile {}};
    r.eBefore = w.evaluate(before);
    r.e = w.evaluate(after);
    r.outcome = outcome;
    return r;
}

/// A small successful assembly: approach onto the face, a failed try, two corrections, insertion.
AssemblyRecord assembly(int ordinal, bool success)
{
    using P = TaskPhase;
    using K = MoveKind;
    using O = MoveOutcome;
    const State free = st(P::Approach, {0, 0, 0, 0, 0, 0});
    const State face = st(P::FineMotion, {0, 0, -2, 0, 2, 0});
    const State worse = st(P::FineMotion, {0, 0, -3, 0, 3, 0});
    const State chamfer = st(P::FineMotion, {1, 0, -1, 0, 0, 0});
    const State in = st(P::Insertion, {0, 0, 0, 0, 0, 0});
    AssemblyRecord a;
    a.ordinal = ordinal;
    a.seed = 1234567890123ull + static_cast<unsigned>(ordinal);
    a.success = success;
    a.abortReason = success ? QString() : QStringLiteral("second jam");
    a.cycleTimeS = 7.5;
    a.profileName = QStringLiteral("thesis-default");
    a.profileVersion = 1;
    a.moves = {rec(0, P::Approach, free, Move(K::GuardedApproach), O::Progressed, face),
               rec(1, P::FineMotion, face, Move(K::PlusX), O::Failed, worse),
               rec(2, P::FineMotion, worse, Move(K::MinusX, 2), O::Succeeded, chamfer),
               rec(3, P::FineMotion, chamfer, Move(K::MinusX), O::Succeeded, in),
               rec(4, P::Insertion, in, Move(K::InsertZ), O::Progressed, in)};
    return a;
}

qint64 count(Database &db, const QString &table)
{
    QSqlQuery q(db.connection());
    if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM ") + table) || !q.next())
        return -1;
    return q.value(0).toLongLong();
}

QList<qint64> counts(Database &db)
{
    QList<qint64> out;
    for (const char *t :
         {"assemblies", "assembly_moves", "experience_states", "experience_sequences", "experience_steps"})
        out << count(db, QString::fromLatin1(t));
    return out;
}

} // namespace

/// The experience database in SQLite: one transaction per assembly, load, export/import, reset.
class TestExperienceStore : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void migrationCreatesTables()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("a.db")));
        QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
        QVERIFY((*db)->schemaVersion() >= 3);
        const QStringList tables = (*db)->connection().tables();
        for (const char *t : {"assemblies", "assembly_moves", "experience_moves", "experience_states",
                              "experience_sequences", "experience_steps"})
            QVERIFY2(tables.contains(QString::fromLatin1(t)), t);
        QCOMPARE(ExperienceStore::migration().version, 3);
        QCOMPARE(ExperienceStore::migration().name, QStringLiteral("experience"));
        for (const QString &sql : ExperienceStore::migration().statements)
            QVERIFY2(!sql.contains(QStringLiteral("AUTOINCREMENT")), qPrintable(sql));
    }

    void persistAndLoadRoundTrip()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("exp.db"));
        ExperienceBase base;
        std::vector<std::pair<StateKey, ExperienceBase::Continuation>> expected;
        std::int64_t firstId = 0;
        {
            auto db = Database::open(path);
            QVERIFY(db);
            ExperienceStore store(**db);
            AssemblyRecord a = assembly(0, true);
            auto p = store.persistAssembly(a, &base);
            QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
            QCOMPARE(p->assemblyId, 1);
            QCOMPARE(a.id, 1);
            QCOMPARE(p->sequenceId, 1u);
            // free → face → (failed +X, erased as a loop? no: worse is new) … the example keeps what carried
            // the task
            QCOMPARE(p->sequenceSteps, std::size_t {4});
            QCOMPARE(base.sequenceCount(), std::size_t {1});
            firstId = p->assemblyId;
            AssemblyRecord b = assembly(1, false);
            auto q = store.persistAssembly(b, &base);
            QVERIFY(q);
            QCOMPARE(q->assemblyId, 2);
            QCOMPARE(q->sequenceId, 0u); // failed assemblies are not stored (§6.7.1)
            QCOMPARE(base.sequenceCount(), std::size_t {1});
            QCOMPARE(counts(**db), (QList<qint64> {2, 10, 5, 1, 4}));
            QCOMPARE(store.assemblyCount().value(), 2);
            for (const auto &s : base.sequences()[0].steps)
                expected.push_back({s.state, *base.lookup(s.state)});
        }
        // A new connection (a restart) sees the same experience.
        auto db = Database::open(path);
        QVERIFY(db);
        ExperienceStore store(**db);
        ExperienceBase loaded;
        std::unordered_set<StateKey> visited;
        QVERIFY(store.load(loaded, &visited));
        QCOMPARE(loaded.sequenceCount(), std::size_t {1});
        QCOMPARE(loaded.sequences()[0].assemblyId, firstId);
        QCOMPARE(loaded.sequences()[0].steps, base.sequences()[0].steps);
        for (const auto &[key, c] : expected) {
            const auto l = loaded.lookup(key);
            QVERIFY(l.has_value());
            QCOMPARE(l->move, c.move);
            QCOMPARE(l->remainingE, c.remainingE);
            QCOMPARE(l->sequenceId, c.sequenceId);
        }
        QCOMPARE(visited.size(), std::size_t {5});
        // The next example gets the next id after a reload.
        AssemblyRecord c = assembly(2, true);
        auto p = store.persistAssembly(c, &loaded);
        QVERIFY(p);
        QCOMPARE(p->sequenceId, 2u);
        QCOMPARE(loaded.sequence(2)->assemblyId, p->assemblyId);
        // States count their visits; the first assembly that saw them is kept.
        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(
            QStringLiteral("SELECT visits, first_assembly_id FROM experience_states WHERE state_key = %1")
                .arg(st(TaskPhase::Insertion, {0, 0, 0, 0, 0, 0}).key())));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toInt(), 3);
        QCOMPARE(q.value(1).toLongLong(), 1);
        QVERIFY(q.exec(QStringLiteral("SELECT name FROM experience_moves WHERE move_code = %1")
                           .arg(Move(MoveKind::MinusX, 2).code())));
        QVERIFY(q.next());
        QCOMPARE(q.value(0).toString(), QStringLiteral("-X×2"));
    }

    void assemblyReadsBackAsWritten()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("r.db")));
        QVERIFY(db);
        ExperienceStore store(**db);
        AssemblyRecord a = assembly(4, false);
        QVERIFY(store.persistAssembly(a, nullptr));
        const auto back = store.assembly(a.id);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QCOMPARE(back->ordinal, 4);
        QCOMPARE(back->seed, a.seed);
        QCOMPARE(back->success, false);
        QCOMPARE(back->abortReason, QStringLiteral("second jam"));
        QCOMPARE(back->cycleTimeS, 7.5);
        QCOMPARE(back->moves.size(), a.moves.size());
        for (std::size_t i = 0; i < a.moves.size(); ++i) {
            const MoveRecord &x = a.moves[i];
            const MoveRecord &y = back->moves[i];
            QCOMPARE(y.index, x.index);
            QCOMPARE(y.phase, x.phase);
            QCOMPARE(y.move, x.move);
            QCOMPARE(y.commanded, x.commanded);
            QCOMPARE(y.wrench, x.wrench);
            QCOMPARE(y.stateBefore, x.stateBefore);
            QCOMPARE(y.state, x.state);
            QCOMPARE(y.eBefore, x.eBefore);
            QCOMPARE(y.e, x.e);
            QCOMPARE(y.outcome, x.outcome);
        }
        QVERIFY(!store.assembly(99));
    }

    void numbersReadBackBitForBit_data()
    {
        QTest::addColumn<double>("value");
        // Readings are bound as doubles, not written into the SQL as text: SQLite 3.40 reads
        // some decimal texts one ulp off (about 1 in 12,000 of readings between 1e-12 and 1e5;
        // the last four rows are such values), so the stored wrench would not replay exactly.
        QTest::newRow("1/3") << 1.0 / 3.0;
        QTest::newRow("0.1 + 0.2") << 0.1 + 0.2;
        QTest::newRow("-2/7 N") << -2.0 / 7.0;
        QTest::newRow("tiny") << 1.0e-300;
        QTest::newRow("largest") << 1.7976931348623157e308;
        QTest::newRow("integral") << -30.0;
        QTest::newRow("text off: -0.01863644540022809") << -0.01863644540022809;
        QTest::newRow("text off: -2.476220602239901e-05") << -2.476220602239901e-05;
        QTest::newRow("text off: -5.114942166678194e-05") << -5.114942166678194e-05;
        QTest::newRow("text off: -2.760610609046858e-10") << -2.760610609046858e-10;
    }
    void numbersReadBackBitForBit()
    {
        QFETCH(double, value);
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("n.db")));
        QVERIFY(db);
        ExperienceStore store(**db);
        AssemblyRecord a = assembly(1, true);
        MoveRecord &m = a.moves[1];
        m.commanded.x = value;
        m.commanded.theta = -value;
        m.wrench.v = {value, -value, value / 3.0, value * 0.7, -value / 9.0, value};
        m.e = std::abs(value);
        m.eBefore = std::abs(value) / 7.0;
        a.cycleTimeS = std::abs(value);
        QVERIFY(store.persistAssembly(a, nullptr));
        const auto back = store.assembly(a.id);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        const MoveRecord &y = back->moves[1];
        const auto same = [](double p, double q) { return std::memcmp(&p, &q, sizeof p) == 0; };
        QVERIFY2(same(y.commanded.x, m.commanded.x), qPrintable(QString::number(y.commanded.x, 'g', 17)));
        QVERIFY(same(y.commanded.theta, m.commanded.theta));
        for (std::size_t i = 0; i < m.wrench.v.size(); ++i)
            QVERIFY2(same(y.wrench.v[i], m.wrench.v[i]), qPrintable(QString::number(y.wrench.v[i], 'g', 17)));
        QVERIFY(same(y.e, m.e));
        QVERIFY(same(y.eBefore, m.eBefore));
    }

    void failedTransactionLeavesNothing()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("f.db")));
        QVERIFY(db);
        ExperienceStore store(**db);
        ExperienceBase base;
        AssemblyRecord good = assembly(0, true);
        QVERIFY(store.persistAssembly(good, &base));
        const QList<qint64> before = counts(**db);
        const std::size_t baseStates = base.stateCount();

        // 40 moves, the last repeating index 0: the assembly row and the first
        // block of 32 moves are written before the database refuses the second block — all of
        // which must disappear with the rollback.
        AssemblyRecord bad = assembly(1, true);
        while (bad.moves.size() < 40) {
            MoveRecord m = bad.moves.back();
            m.index = static_cast<int>(bad.moves.size());
            bad.moves.push_back(m);
        }
        bad.moves.back().index = 0;
        const auto r = store.persistAssembly(bad, &base);
        QVERIFY(!r);
        QVERIFY2(r.error().message.contains(QStringLiteral("cannot store moves 32…0 of assembly 1")),
                 qPrintable(r.error().toString()));
        QCOMPARE(counts(**db), before);
        QCOMPARE(bad.id, 0);
        QCOMPARE(base.sequenceCount(), std::size_t {1});
        QCOMPARE(base.stateCount(), baseStates);

        // And the store still works afterwards.
        AssemblyRecord next = assembly(1, true);
        const auto ok = store.persistAssembly(next, &base);
        QVERIFY(ok);
        QCOMPARE(ok->assemblyId, 2);
    }

    void nonFiniteValuesRefused_data()
    {
        QTest::addColumn<int>("what");
        QTest::newRow("pose") << 0;
        QTest::newRow("wrench") << 1;
        QTest::newRow("E") << 2;
        QTest::newRow("cycle time") << 3;
        QTest::newRow("invalid move") << 4;
    }
    void nonFiniteValuesRefused()
    {
        QFETCH(int, what);
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("n.db")));
        QVERIFY(db);
        ExperienceStore store(**db);
        AssemblyRecord a = assembly(3, true);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        switch (what) {
        case 0:
            a.moves[2].commanded.z = nan;
            break;
        case 1:
            a.moves[1].wrench.v[5] = std::numeric_limits<double>::infinity();
            break;
        case 2:
            a.moves[0].e = nan;
            break;
        case 3:
            a.cycleTimeS = nan;
            break;
        default:
            a.moves[1].move = Move(MoveKind::None);
            break;
        }
        const auto r = store.persistAssembly(a, nullptr);
        QVERIFY(!r);
        QVERIFY2(r.error().message.contains(QStringLiteral("assembly 3")), qPrintable(r.error().toString()));
        QCOMPARE(counts(**db), (QList<qint64> {0, 0, 0, 0, 0}));
    }

    void exportImportReset()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("e.db")));
        QVERIFY(db);
        ExperienceStore store(**db);
        ExperienceBase base;
        for (int i = 0; i < 3; ++i) {
            AssemblyRecord a = assembly(i, true);
            if (i == 1) // a different example: an extra correction on the chamfer
                a.moves[3].move = Move(MoveKind::MinusY);
            QVERIFY(store.persistAssembly(a, &base));
        }
        QCOMPARE(base.sequenceCount(), std::size_t {3});
        const QString csv = dir.filePath(QStringLiteral("exp.csv"));
        // Export is the engineer's too (the experience is the cell's know-how).
        QVERIFY(!store.exportCsv(csv, sc::core::access::Session::anonymousOperator()));
        QVERIFY(!QFile::exists(csv));
        const auto exported = store.exportCsv(csv, sc::core::access::Session::accessControlDisabled());
        QVERIFY2(exported, qPrintable(exported ? QString() : exported.error().toString()));
        QCOMPARE(*exported, std::size_t {3});
        const auto file = ExperienceCsv::read(csv);
        QVERIFY(file);
        QCOMPARE(file->size(), std::size_t {3});
        const State chamfer = st(TaskPhase::FineMotion, {1, 0, -1, 0, 0, 0});
        const auto best = base.lookup(chamfer.key());

        // An operator may not reset or import (engineer level, enforced in core): nothing changes.
        const auto refusedReset = store.reset(sc::core::access::Session::anonymousOperator(), &base);
        QVERIFY(!refusedReset);
        QVERIFY(refusedReset.error().message.contains(QStringLiteral("engineer")));
        QVERIFY(!store.importCsv(csv, ExperienceStore::ImportMode::Replace,
                                 sc::core::access::Session::anonymousOperator(), &base));
        QVERIFY(!base.isEmpty());

        // Reset forgets the experience but keeps the history.
        QVERIFY(store.reset(sc::core::access::Session::accessControlDisabled(), &base));
        QVERIFY(base.isEmpty());
        QCOMPARE(counts(**db), (QList<qint64> {3, 15, 0, 0, 0}));

        // Replace brings it back (as imported examples, without their assemblies).
        auto n = store.importCsv(csv, ExperienceStore::ImportMode::Replace,
                                 sc::core::access::Session::accessControlDisabled(), &base);
        QVERIFY2(n, qPrintable(n ? QString() : n.error().toString()));
        QCOMPARE(*n, std::size_t {3});
        QCOMPARE(base.sequenceCount(), std::size_t {3});
        QCOMPARE(base.lookup(chamfer.key())->move, best->move);
        QCOMPARE(base.lookup(chamfer.key())->remainingE, best->remainingE);
        QCOMPARE(count(**db, QStringLiteral("experience_sequences WHERE assembly_id IS NULL")), 3);
        QCOMPARE(count(**db, QStringLiteral("experience_states")), 4);

        // Append adds; Replace again replaces.
        QVERIFY(store.importCsv(csv, ExperienceStore::ImportMode::Append,
                                sc::core::access::Session::accessControlDisabled(), &base));
        QCOMPARE(base.sequenceCount(), std::size_t {6});
        QVERIFY(store.importCsv(csv, ExperienceStore::ImportMode::Replace,
                                sc::core::access::Session::accessControlDisabled(), &base));
        QCOMPARE(base.sequenceCount(), std::size_t {3});
        QCOMPARE(count(**db, QStringLiteral("experience_steps")), 12);

        // A bad file changes nothing.
        QFile bad(dir.filePath(QStringLiteral("bad.csv")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(
            "# splinecell-experience 1\nsequence,assembly,step,phase,Fx,Fy,Fz,Mx,My,Mz,move,e\n1,0,0,x\n");
        bad.close();
        const auto refused = store.importCsv(bad.fileName(), ExperienceStore::ImportMode::Replace,
                                             sc::core::access::Session::accessControlDisabled(), &base);
        QVERIFY(!refused);
        QCOMPARE(refused.error().line, 3);
        QCOMPARE(base.sequenceCount(), std::size_t {3});
        QCOMPARE(count(**db, QStringLiteral("experience_steps")), 12);
    }

    void loadRefusesDamagedRows()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("d.db")));
        QVERIFY(db);
        ExperienceStore store(**db);
        ExperienceBase base;
        AssemblyRecord a = assembly(0, true);
        QVERIFY(store.persistAssembly(a, &base));
        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("UPDATE experience_steps SET move_code = 255 WHERE step_index = 1")));
        ExperienceBase loaded;
        const auto r = store.load(loaded);
        QVERIFY(!r);
        QCOMPARE(r.error().field, QStringLiteral("experience_steps.move_code"));
        QVERIFY(r.error().message.contains(QStringLiteral("255")));
    }
};

QTEST_GUILESS_MAIN(TestExperienceStore)
#include "tst_experiencestore.moc"
