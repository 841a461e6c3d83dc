#include "core/learning/ExperienceBase.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"
#include "core/storage/StoredRunReader.h"
#include "tests/support/RecordedAssemblies.h"

#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core::learning;
using sc::core::storage::Database;
using sc::core::storage::ExperienceStore;
using sc::core::storage::StoredRun;
using sc::core::storage::StoredRunReader;

using sc::tests::recorded::assembly;
using sc::tests::recorded::rec;
using sc::tests::recorded::st;

/// The stored runs' per-assembly learning curves, read back from a real SQLite file.
class TestStoredRunReader : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
    }

    void runsFromTheDatabase()
    {
        const QString path = m_dir.filePath(QStringLiteral("history.db"));
        std::vector<std::int64_t> baseStates; // ExperienceBase::stateCount() after each assembly
        {
            auto db = Database::open(path);
            QVERIFY(db);
            ExperienceStore store(**db);
            ExperienceBase base;
            // Run 1: 20 learned assemblies (one failure at 3); run 2: 5 fixed; run 3: learned again
            // from 0; run 4: learned, continuing the ordinals, but on the plain part.
            for (int i = 0; i < 20; ++i) {
                auto a = assembly(i, QStringLiteral("learned"), i != 3, (20 - i) / 4, 1 + i % 3);
                QVERIFY(store.persistAssembly(a, &base));
                baseStates.push_back(std::int64_t(base.stateCount()));
            }
            for (int i = 0; i < 5; ++i) {
                auto a = assembly(i, QStringLiteral("fixed"), true, 6, 2);
                QVERIFY(store.persistAssembly(a, nullptr));
                baseStates.push_back(std::int64_t(base.stateCount()));
            }
            for (int i = 0; i < 3; ++i) {
                auto a = assembly(i, QStringLiteral("learned"), true, 0, 4);
                QVERIFY(store.persistAssembly(a, &base));
                baseStates.push_back(std::int64_t(base.stateCount()));
            }
            for (int i = 3; i < 5; ++i) {
                auto a = assembly(i, QStringLiteral("learned"), true, 1, 3, QStringLiteral("plain"));
                const auto persisted = store.persistAssembly(a, &base);
                QVERIFY2(persisted, qPrintable(persisted ? QString() : persisted.error().toString()));
                baseStates.push_back(std::int64_t(base.stateCount()));
            }
        }
        // A connection of its own, as a worker or the CLI would read it.
        Database::Options options;
        options.create = false;
        auto db = Database::open(path, options);
        QVERIFY(db);
        const auto runs = StoredRunReader::load(**db, 15);
        QVERIFY2(runs, qPrintable(runs ? QString() : runs.error().toString()));
        QCOMPARE(runs->size(), std::size_t {4});
        const StoredRun &a = (*runs)[0];
        QCOMPARE(a.strategy, QStringLiteral("learned"));
        QCOMPARE(a.part, QStringLiteral("spline"));
        QCOMPARE(a.seed.value(), std::uint64_t {7});
        QCOMPARE(a.firstAssemblyId, 1);
        QVERIFY(!a.startedAt.isEmpty());
        QCOMPARE(a.points.size(), std::size_t {20});
        QCOMPARE((*runs)[1].strategy, QStringLiteral("fixed"));
        QCOMPARE((*runs)[1].firstAssemblyId, 21);
        QCOMPARE((*runs)[1].points.size(), std::size_t {5});
        QCOMPARE((*runs)[2].firstAssemblyId, 26);
        QCOMPARE((*runs)[2].points.size(), std::size_t {3});
        QCOMPARE((*runs)[3].part, QStringLiteral("plain"));
        QCOMPARE((*runs)[3].firstAssemblyId, 29);
        QCOMPARE((*runs)[3].points.front().index, 3);
        QCOMPARE((*runs)[3].points.size(), std::size_t {2});

        for (std::size_t i = 0; i < a.points.size(); ++i)
            QCOMPARE(a.points[i].index, int(i));
        // Assembly 0: 5 failed tries → 8 moves, 3 carried the task; no GI_S before ordinal 15.
        QCOMPARE(a.points[0].moves, 8);
        QCOMPARE(a.points[0].taskMoves, 3);
        QCOMPARE(a.points[3].taskMoves, 2); // failed: the insertion stalled
        QVERIFY(!a.points[0].giS);
        QVERIFY(!a.points[14].giS);
        // Ordinal 15: (20 − 15) / 4 = 1 failed try → 4 moves, 3 carried the task.
        QCOMPARE(a.points[15].moves, 4);
        QCOMPARE(a.points[15].giS.value(), 0.75);
        QCOMPARE(a.points[19].giS.value(), 1.0);
        QCOMPARE(a.points[0].giL.value(), 1.0);
        QCOMPARE(a.points[1].giL.value(), 1.0 / 4.0);
        QCOMPARE(a.points[1].visitedStates, 4);
        QCOMPARE(a.points[1].newStates, 1);
        QVERIFY(!a.points[3].success);
        QVERIFY(a.points[4].success);
        QCOMPARE(a.points[3].abortReason, QStringLiteral("second jam"));
        QCOMPARE(a.points[0].cycleTimeS, 7.5);
        // The experience size read back equals the in-memory base after every assembly.
        std::size_t k = 0;
        for (const auto &run : *runs)
            for (const auto &p : run.points)
                QCOMPARE(p.experienceStates, baseStates[k++]);
        QCOMPARE(k, baseStates.size());
        QVERIFY(baseStates.back() > baseStates.front());
    }

    void gradingExclusionFollowsTheArgument_data()
    {
        QTest::addColumn<int>("excludeFirst");
        QTest::addColumn<bool>("graded");
        QTest::newRow("none excluded") << 0 << true;
        QTest::newRow("first excluded") << 1 << false;
    }

    void gradingExclusionFollowsTheArgument()
    {
        QFETCH(int, excludeFirst);
        QFETCH(bool, graded);
        auto db = Database::open(m_dir.filePath(QStringLiteral("one-%1.db").arg(excludeFirst)));
        QVERIFY(db);
        auto a = assembly(0, QStringLiteral("fixed"), true, 1, 2);
        QVERIFY(ExperienceStore(**db).persistAssembly(a, nullptr));
        const auto runs = StoredRunReader::load(**db, excludeFirst);
        QVERIFY(runs);
        QCOMPARE(runs->size(), std::size_t {1});
        QCOMPARE(runs->front().points.front().giS.has_value(), graded);
        if (graded)
            QCOMPARE(*runs->front().points.front().giS, 0.75);
        QCOMPARE(runs->front().points.front().experienceStates, 0); // fixed: no examples stored
    }

    void emptyDatabaseHasNoRuns()
    {
        auto db = Database::open(m_dir.filePath(QStringLiteral("empty.db")));
        QVERIFY(db);
        const auto runs = StoredRunReader::load(**db, 15);
        QVERIFY(runs);
        QVERIFY(runs->empty());
    }

    void sqlErrorNamesTheFile()
    {
        const QString path = m_dir.filePath(QStringLiteral("broken.db"));
        auto db = Database::open(path);
        QVERIFY(db);
        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("ALTER TABLE assemblies RENAME TO assemblies_gone")));
        const auto runs = StoredRunReader::load(**db, 15);
        QVERIFY(!runs);
        QCOMPARE(runs.error().file, path);
        QVERIFY2(runs.error().message.contains(QStringLiteral("cannot read the assembly history")),
                 qPrintable(runs.error().message));
    }
};

QTEST_MAIN(TestStoredRunReader)
#include "tst_storedrunreader.moc"
