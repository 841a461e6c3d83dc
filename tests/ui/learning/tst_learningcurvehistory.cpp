#include "core/learning/ExperienceBase.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"
#include "tests/support/RecordedAssemblies.h"
#include "ui/LearningCurveCsv.h"
#include "ui/LearningCurveHistory.h"

#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core::learning;
using sc::core::storage::Database;
using sc::core::storage::ExperienceStore;
using sc::ui::LearningCurveCsv;
using sc::ui::LearningCurveHistory;
using sc::ui::LearningCurveRun;

using sc::tests::recorded::assembly;
using sc::tests::recorded::rec;
using sc::tests::recorded::st;

/// Learning curves read back from the assembly history, and their CSV form.
class TestLearningCurveHistory : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::vector<std::int64_t> m_baseStates; ///< ExperienceBase::stateCount() after each assembly

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void runsFromTheDatabase()
    {
        auto db = Database::open(m_dir.filePath(QStringLiteral("history.db")));
        QVERIFY(db);
        {
            ExperienceStore store(**db);
            ExperienceBase base;
            // Run 1: 20 learned assemblies (one failure at 3); run 2: 5 fixed; run 3: learned again from 0.
            for (int i = 0; i < 20; ++i) {
                auto a = assembly(i, QStringLiteral("learned"), i != 3, (20 - i) / 4, 1 + i % 3);
                QVERIFY(store.persistAssembly(a, &base));
                m_baseStates.push_back(std::int64_t(base.stateCount()));
            }
            for (int i = 0; i < 5; ++i) {
                auto a = assembly(i, QStringLiteral("fixed"), true, 6, 2);
                QVERIFY(store.persistAssembly(a, nullptr));
                m_baseStates.push_back(std::int64_t(base.stateCount()));
            }
            for (int i = 0; i < 3; ++i) {
                auto a = assembly(i, QStringLiteral("learned"), true, 0, 4);
                QVERIFY(store.persistAssembly(a, &base));
                m_baseStates.push_back(std::int64_t(base.stateCount()));
            }
        }
        const auto runs = LearningCurveHistory::load(**db, 15);
        QVERIFY2(runs, qPrintable(runs ? QString() : runs.error().toString()));
        QCOMPARE(runs->size(), std::size_t {3});
        const LearningCurveRun &a = (*runs)[0];
        QCOMPARE(a.strategy, QStringLiteral("learned"));
        QCOMPARE(a.part, QStringLiteral("spline"));
        QCOMPARE(a.seed.value(), std::uint64_t {7});
        QCOMPARE(a.firstAssemblyId, 1);
        QCOMPARE(a.points.size(), std::size_t {20});
        QCOMPARE((*runs)[1].strategy, QStringLiteral("fixed"));
        QCOMPARE((*runs)[1].firstAssemblyId, 21);
        QCOMPARE((*runs)[1].points.size(), std::size_t {5});
        QCOMPARE((*runs)[2].firstAssemblyId, 26);
        QCOMPARE((*runs)[2].points.size(), std::size_t {3});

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
        QVERIFY(!a.points[3].success);
        QCOMPARE(a.points[3].abortReason, QStringLiteral("second jam"));
        QCOMPARE(a.points[0].cycleTimeS, 7.5);
        // The experience size read back equals the in-memory base after every assembly.
        std::size_t k = 0;
        for (const auto &run : *runs)
            for (const auto &p : run.points)
                QCOMPARE(p.experienceStates, m_baseStates[k++]);
        QVERIFY(m_baseStates.back() > m_baseStates.front());

        const auto totals = a.totals();
        QCOMPARE(totals.assemblies, 20);
        QCOMPARE(totals.successes, 19);
        QCOMPARE(totals.successRate.value(), 0.95);
        // GI_S over ordinals 15…19: failed tries 1,1,0,0,0 → moves 4,4,3,3,3, task 3 each.
        QCOMPARE(totals.giS.value(), 15.0 / 17.0);
        const std::vector<double> rate = a.cumulativeSuccessRate();
        QCOMPARE(rate[2], 1.0);
        QCOMPARE(rate[3], 0.75);
        QCOMPARE(rate[19], 0.95);
    }

    void emptyDatabaseHasNoRuns()
    {
        auto db = Database::open(m_dir.filePath(QStringLiteral("empty.db")));
        QVERIFY(db);
        const auto runs = LearningCurveHistory::load(**db, 15);
        QVERIFY(runs);
        QVERIFY(runs->empty());
    }

    void csvRoundTrip()
    {
        LearningCurveRun run;
        run.strategy = QStringLiteral("learned");
        run.part = QStringLiteral("plain");
        run.seed = 42;
        for (int i = 0; i < 3; ++i) {
            LearningCurveRun::Point p;
            p.index = i;
            p.success = i != 1;
            p.abortReason = i == 1 ? QStringLiteral("force limit, Fz") : QString();
            p.moves = 10 - i;
            p.taskMoves = 5;
            p.visitedStates = 6;
            p.newStates = 3 - i;
            p.cycleTimeS = 12.25 - i / 3.0;
            if (i > 0)
                p.giS = 0.5 + i / 7.0;
            p.giL = 0.5;
            p.experienceStates = 4 * i;
            run.points.push_back(p);
        }
        LearningCurveRun other = run;
        other.strategy = QStringLiteral("fixed");
        other.seed.reset();
        const QString path = m_dir.filePath(QStringLiteral("curves.csv"));
        const std::vector<LearningCurveRun> both {run, other};
        QVERIFY(LearningCurveCsv::write(path, both));
        const auto back = LearningCurveCsv::read(path);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QCOMPARE(back->size(), std::size_t {2});
        const LearningCurveRun &r = (*back)[0];
        QCOMPARE(r.source, LearningCurveRun::Source::Csv);
        QCOMPARE(r.origin, QStringLiteral("curves.csv"));
        QCOMPARE(r.strategy, QStringLiteral("learned"));
        QCOMPARE(r.part, QStringLiteral("plain"));
        QCOMPARE(r.seed.value(), std::uint64_t {42});
        QVERIFY(!(*back)[1].seed);
        QCOMPARE((*back)[1].strategy, QStringLiteral("fixed"));
        QCOMPARE(r.points.size(), std::size_t {3});
        for (std::size_t i = 0; i < 3; ++i) {
            const auto &p = r.points[i];
            const auto &q = run.points[i];
            QCOMPARE(p.index, q.index);
            QCOMPARE(p.success, q.success);
            QCOMPARE(p.moves, q.moves);
            QCOMPARE(p.taskMoves, q.taskMoves);
            QCOMPARE(p.visitedStates, q.visitedStates);
            QCOMPARE(p.newStates, q.newStates);
            QCOMPARE(p.cycleTimeS, q.cycleTimeS); // 17 digits: exact
            QCOMPARE(p.giS.has_value(), q.giS.has_value());
            if (q.giS)
                QCOMPARE(*p.giS, *q.giS);
            QCOMPARE(p.giL.value(), 0.5);
            QCOMPARE(p.experienceStates, q.experienceStates);
        }
        QCOMPARE(r.points[1].abortReason, QStringLiteral("force limit; Fz")); // no quoting in the table
    }

    void badCsvNamesLineAndField_data()
    {
        QTest::addColumn<QString>("row");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");
        // columns: run,strategy,part,seed,index,success,abort_reason,moves,task_moves,visited_states,
        //          new_states,cycle_time_s,gi_s,gi_l,experience_states
        QTest::newRow("run") << "0,learned,spline,1,0,1,,5,3,4,2,1.5,,0.5,3"
                             << "run"
                             << "below the least allowed value 1";
        QTest::newRow("strategy") << "1,,spline,1,0,1,,5,3,4,2,1.5,,0.5,3"
                                  << "strategy"
                                  << "missing value";
        QTest::newRow("seed") << "1,learned,spline,-4,0,1,,5,3,4,2,1.5,,0.5,3"
                              << "seed"
                              << "is not a seed";
        QTest::newRow("success") << "1,learned,spline,1,0,yes,,5,3,4,2,1.5,,0.5,3"
                                 << "success"
                                 << "is not a truth value";
        QTest::newRow("moves") << "1,learned,spline,1,0,1,,five,3,4,2,1.5,,0.5,3"
                               << "moves"
                               << "is not an integer";
        QTest::newRow("task moves") << "1,learned,spline,1,0,1,,5,6,4,2,1.5,,0.5,3"
                                    << "task_moves"
                                    << "exceed the 5 moves";
        QTest::newRow("new states") << "1,learned,spline,1,0,1,,5,3,4,5,1.5,,0.5,3"
                                    << "new_states"
                                    << "exceed the 4 visited";
        QTest::newRow("cycle time") << "1,learned,spline,1,0,1,,5,3,4,2,nan,,0.5,3"
                                    << "cycle_time_s"
                                    << "not a finite number";
        QTest::newRow("negative cycle") << "1,learned,spline,1,0,1,,5,3,4,2,-1,,0.5,3"
                                        << "cycle_time_s"
                                        << "outside";
        QTest::newRow("gi_s") << "1,learned,spline,1,0,1,,5,3,4,2,1.5,1.5,0.5,3"
                              << "gi_s"
                              << "outside [0, 1]";
        QTest::newRow("gi_l") << "1,learned,spline,1,0,1,,5,3,4,2,1.5,,x,3"
                              << "gi_l"
                              << "is not a number";
        QTest::newRow("experience") << "1,learned,spline,1,0,1,,5,3,4,2,1.5,,0.5,-3"
                                    << "experience_states"
                                    << "below the least";
        QTest::newRow("index order") << "1,learned,spline,1,0,1,,5,3,4,2,1.5,,0.5,3\n"
                                        "1,learned,spline,1,0,1,,5,3,4,2,1.5,,0.5,3"
                                     << "index"
                                     << "does not follow";
        QTest::newRow("strategy change") << "1,learned,spline,1,0,1,,5,3,4,2,1.5,,0.5,3\n"
                                            "1,fixed,spline,1,1,1,,5,3,4,2,1.5,,0.5,3"
                                         << "strategy"
                                         << "changes strategy";
        QTest::newRow("short row") << "1,learned,spline,1,0,1,,5,3,4,2,1.5,,0.5"
                                   << "experience_states"
                                   << "missing columns";
    }

    void badCsvNamesLineAndField()
    {
        QFETCH(QString, row);
        QFETCH(QString, field);
        QFETCH(QString, message);
        const QString text = QStringLiteral("# comment\n")
            + LearningCurveCsv::columns().join(QLatin1Char(',')) + QLatin1Char('\n') + row
            + QLatin1Char('\n');
        const auto r = LearningCurveCsv::parse(text, QStringLiteral("bad.csv"), QStringLiteral("bad.csv"));
        QVERIFY(!r);
        QCOMPARE(r.error().file, QStringLiteral("bad.csv"));
        QCOMPARE(r.error().field, field);
        QVERIFY(r.error().line >= 3);
        QVERIFY2(r.error().message.contains(message), qPrintable(r.error().message));
    }

    void badCsvFiles()
    {
        const auto noColumn = LearningCurveCsv::parse(QStringLiteral("run,strategy\n1,learned\n"),
                                                      QStringLiteral("x.csv"), QStringLiteral("x.csv"));
        QVERIFY(!noColumn);
        QCOMPARE(noColumn.error().field, QStringLiteral("part"));
        QCOMPARE(noColumn.error().line, 1);
        const auto noRows = LearningCurveCsv::parse(LearningCurveCsv::columns().join(QLatin1Char(',')),
                                                    QStringLiteral("y.csv"), QStringLiteral("y.csv"));
        QVERIFY(!noRows);
        QVERIFY(noRows.error().message.contains(QStringLiteral("no assemblies")));
        const auto missing = LearningCurveCsv::read(m_dir.filePath(QStringLiteral("absent.csv")));
        QVERIFY(!missing);
        QVERIFY(missing.error().message.contains(QStringLiteral("cannot read")));
        const auto unwritable
            = LearningCurveCsv::write(m_dir.filePath(QStringLiteral("no/such/dir/a.csv")), {});
        QVERIFY(!unwritable);
    }
};

QTEST_MAIN(TestLearningCurveHistory)
#include "tst_learningcurvehistory.moc"
