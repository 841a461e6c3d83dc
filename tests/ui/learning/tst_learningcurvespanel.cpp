#include "core/learning/ExperienceBase.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"
#include "tests/support/RecordedAssemblies.h"
#include "ui/AppContext.h"
#include "ui/LearningCurveCsv.h"
#include "ui/LearningCurvesPanel.h"
#include "ui/plots/PlotWidget.h"

#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace sc::core::learning;
using sc::core::storage::Database;
using sc::core::storage::ExperienceStore;
using sc::ui::AppContext;
using sc::ui::LearningCurveCsv;
using sc::ui::LearningCurveRun;
using sc::ui::LearningCurvesPanel;
using sc::ui::plots::PlotWidget;

using sc::tests::recorded::assembly;
using sc::tests::recorded::rec;
using sc::tests::recorded::st;

/// The learning curves panel on a database the test filled through ExperienceStore (no cell).
class TestLearningCurvesPanel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<LearningCurvesPanel> m_panel;

    PlotWidget *plot(const char *name) { return m_panel->findChild<PlotWidget *>(QString::fromLatin1(name)); }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        auto db = Database::open(m_dir.filePath(QStringLiteral("curves.db")));
        QVERIFY(db);
        m_db = std::move(db).value();
        ExperienceStore store(*m_db);
        ExperienceBase base;
        for (int i = 0; i < 20; ++i) {
            auto a = assembly(i, QStringLiteral("learned"), i != 3, (20 - i) / 4, 1 + i % 3);
            QVERIFY(store.persistAssembly(a, &base));
        }
        for (int i = 0; i < 5; ++i) {
            auto a = assembly(i, QStringLiteral("fixed"), true, 6, 2);
            QVERIFY(store.persistAssembly(a, nullptr));
        }
        AppContext context;
        context.database = m_db.get();
        context.databasePath = m_db->path();
        m_panel = std::make_unique<LearningCurvesPanel>(context);
        m_panel->resize(1200, 800);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
    }

    void cleanupTestCase()
    {
        m_panel.reset();
        m_db.reset();
    }

    void loadsTheStoredRunsAtStart()
    {
        QCOMPARE(m_panel->objectName(), QStringLiteral("learning-curves"));
        QCOMPARE(m_panel->storedRuns().size(), std::size_t {2});
        QCOMPARE(m_panel->runKeys(), (QStringList {"db:21", "db:1"})); // newest first
        QVERIFY(m_panel->primaryRun());
        QCOMPARE(m_panel->primaryRun()->strategy, QStringLiteral("fixed"));
        QVERIFY(!m_panel->comparisonRun());
        QVERIFY(m_panel->findChild<QLabel *>(QStringLiteral("learningStatus"))
                    ->text()
                    .contains(QStringLiteral("25 assemblies")));
    }

    void drawsTheRunAndTheComparison()
    {
        QVERIFY(m_panel->selectPrimary(QStringLiteral("db:1")));
        QVERIFY(m_panel->selectComparison(QStringLiteral("db:21")));
        QCOMPARE(m_panel->primaryRun()->strategy, QStringLiteral("learned"));
        QCOMPARE(m_panel->comparisonRun()->strategy, QStringLiteral("fixed"));

        PlotWidget *moves = plot("learningMovesPlot");
        QVERIFY(moves);
        QCOMPARE(moves->seriesNames(), (QStringList {"run 1: learned/spline", "run 2: fixed/spline"}));
        const QList<QPointF> learned = moves->seriesData(QStringLiteral("run 1: learned/spline"));
        QCOMPARE(learned.size(), 20);
        QCOMPARE(learned[0], QPointF(1, 8)); // 5 failed tries + approach, correction, insertion
        QCOMPARE(learned[19], QPointF(20, 3));
        QCOMPARE(moves->seriesData(QStringLiteral("run 2: fixed/spline")).size(), 5);

        PlotWidget *indices = plot("learningIndicesPlot");
        const QList<QPointF> giS = indices->seriesData(QStringLiteral("GI_S run 1"));
        QCOMPARE(giS.size(), 5); // the first 15 have none (§7.3.2)
        QCOMPARE(giS[0], QPointF(16, 0.75));
        QCOMPARE(indices->seriesData(QStringLiteral("GI_L run 1")).size(), 20);
        // The whole 0…1 scale, with a little room so that a curve at 1 is not drawn on the edge.
        QVERIFY(indices->yMin() < 0.0 && indices->yMin() > -0.1);
        QVERIFY(indices->yMax() > 1.0 && indices->yMax() < 1.1);

        const QList<QPointF> rate
            = plot("learningSuccessPlot")->seriesData(QStringLiteral("run 1: learned/spline"));
        QCOMPARE(rate[3], QPointF(4, 75.0)); // per cent, as on the Production page
        QCOMPARE(rate[19], QPointF(20, 95.0));
        QCOMPARE(plot("learningCycleTimePlot")->seriesData(QStringLiteral("run 1: learned/spline"))[0],
                 QPointF(1, 7.5));
        const QList<QPointF> experience
            = plot("learningExperiencePlot")->seriesData(QStringLiteral("run 1: learned/spline"));
        QCOMPARE(experience.size(), 20);
        QVERIFY(experience.back().y() >= experience.front().y());
        QVERIFY(experience.front().y() > 0);

        const QString summary = m_panel->findChild<QLabel *>(QStringLiteral("learningSummary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("success 95.0 %")), qPrintable(summary));
        QVERIFY(summary.contains(QStringLiteral("GI_S 0.882"))); // 15 / 17
    }

    void eachRunLooksTheSameOnEveryPlot()
    {
        QVERIFY(m_panel->selectPrimary(QStringLiteral("db:1")));
        QVERIFY(m_panel->selectComparison(QString()));
        QVERIFY(m_panel->selectComparison(QStringLiteral("db:21"))); // series removed and added again
        QVERIFY(m_panel->selectComparison(QString()));
        QVERIFY(m_panel->selectComparison(QStringLiteral("db:21")));
        const QColor first = plot("learningMovesPlot")->seriesColour(QStringLiteral("run 1: learned/spline"));
        const QColor second = plot("learningMovesPlot")->seriesColour(QStringLiteral("run 2: fixed/spline"));
        QVERIFY(first.isValid() && second.isValid() && first != second);
        for (const char *name : {"learningCycleTimePlot", "learningSuccessPlot", "learningExperiencePlot"}) {
            QCOMPARE(plot(name)->seriesColour(QStringLiteral("run 1: learned/spline")), first);
            QCOMPARE(plot(name)->seriesColour(QStringLiteral("run 2: fixed/spline")), second);
        }
        PlotWidget *indices = plot("learningIndicesPlot");
        QCOMPARE(indices->seriesColour(QStringLiteral("GI_S run 1")), first);
        QCOMPARE(indices->seriesColour(QStringLiteral("GI_L run 1")), first);
        QCOMPARE(indices->seriesColour(QStringLiteral("GI_S run 2")), second);
        // The success rate of 100 % is drawn over the reference line at 100 %.
        const QStringList order = plot("learningSuccessPlot")->paintOrder();
        QVERIFY2(order.indexOf(QStringLiteral("run 1: learned/spline"))
                     > order.indexOf(QStringLiteral("one")),
                 qPrintable(order.join(QStringLiteral(", "))));
        // Runs are numbered in the order they were stored, not by their first assembly's id.
        auto *selector = m_panel->findChild<QComboBox *>(QStringLiteral("learningRun"));
        QVERIFY(selector->itemText(selector->findData(QStringLiteral("db:21")))
                    .startsWith(QStringLiteral("Run 2 (")));
        const QString summary = m_panel->findChild<QLabel *>(QStringLiteral("learningSummary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("assemblies 1–10")), qPrintable(summary));
        QVERIFY(summary.contains(QStringLiteral("states with a stored example")));
    }

    void oneAssemblyAxisWithWholeNumbers()
    {
        QVERIFY(m_panel->selectPrimary(QStringLiteral("db:1")));
        QVERIFY(m_panel->selectComparison(QStringLiteral("db:21")));
        for (const char *name : {"learningMovesPlot", "learningCycleTimePlot", "learningIndicesPlot",
                                 "learningSuccessPlot", "learningExperiencePlot"}) {
            QCOMPARE(plot(name)->xMin(), 0.0);
            QCOMPARE(plot(name)->xMax(), 20.0); // the longest run: 20 assemblies
            QCOMPARE(plot(name)->labelFormat(Qt::Horizontal), QStringLiteral("%.0f"));
        }
        for (const char *name : {"learningMovesPlot", "learningExperiencePlot"})
            QCOMPARE(plot(name)->labelFormat(Qt::Vertical), QStringLiteral("%.0f"));
        QCOMPARE(plot("learningSuccessPlot")->yAxisTitle(), QStringLiteral("%"));
    }

    void exportsCsvAndComparesWithIt()
    {
        const QString csv = m_dir.filePath(QStringLiteral("export.csv"));
        QVERIFY(m_panel->exportCsv(csv));
        const auto back = LearningCurveCsv::read(csv);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QCOMPARE(back->size(), std::size_t {2});
        QCOMPARE((*back)[0].points.size(), std::size_t {20});
        QCOMPARE((*back)[1].strategy, QStringLiteral("fixed"));

        QVERIFY(m_panel->loadComparisonCsv(csv));
        QVERIFY(m_panel->runKeys().contains(QStringLiteral("csv:0")));
        QVERIFY(m_panel->comparisonRun());
        QCOMPARE(m_panel->comparisonRun()->source, LearningCurveRun::Source::Csv);
        QCOMPARE(plot("learningMovesPlot")->seriesNames(),
                 (QStringList {"run 1: learned/spline", "learned/spline (export.csv)"}));
        QCOMPARE(plot("learningMovesPlot")->seriesData(QStringLiteral("learned/spline (export.csv)")),
                 plot("learningMovesPlot")->seriesData(QStringLiteral("run 1: learned/spline")));

        QFile bad(m_dir.filePath(QStringLiteral("bad.csv")));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("run,strategy\n1,learned\n");
        bad.close();
        const auto refused = m_panel->loadComparisonCsv(bad.fileName());
        QVERIFY(!refused);
        QCOMPARE(refused.error().field, QStringLiteral("part"));
        QVERIFY(m_panel->findChild<QLabel *>(QStringLiteral("learningStatus"))
                    ->text()
                    .contains(QStringLiteral("Cannot load bad.csv")));
        QCOMPARE(m_panel->comparisonRun()->source, LearningCurveRun::Source::Csv); // kept
    }

    void exportsEveryPlotAsPngAndSvg()
    {
        for (const char *suffix : {"png", "svg"}) {
            const auto files = m_panel->exportImages(
                m_dir.filePath(QStringLiteral("curves.%1").arg(QLatin1String(suffix))));
            QVERIFY2(files, qPrintable(files ? QString() : files.error().toString()));
            QCOMPARE(files->size(), 5);
            for (const QString &f : *files) {
                QVERIFY2(QFileInfo(f).size() > 0, qPrintable(f));
                QVERIFY(f.endsWith(QLatin1String(suffix)));
            }
        }
        QVERIFY(QFileInfo::exists(m_dir.filePath(QStringLiteral("curves-grading-indices.svg"))));
        const auto wrong = m_panel->exportImages(m_dir.filePath(QStringLiteral("curves.jpg")));
        QVERIFY(!wrong);
        QVERIFY(wrong.error().message.contains(QStringLiteral(".png or .svg")));
    }

    void refreshKeepsTheSelection()
    {
        QVERIFY(m_panel->selectComparison(QStringLiteral("db:21")));
        {
            ExperienceStore store(*m_db);
            auto a = assembly(5, QStringLiteral("fixed"), false, 6, 2); // continues the fixed run
            QVERIFY(store.persistAssembly(a, nullptr));
        }
        QVERIFY(m_panel->refresh());
        QCOMPARE(m_panel->primaryRun()->firstAssemblyId, 1);
        QCOMPARE(m_panel->comparisonRun()->points.size(), std::size_t {6});
        QCOMPARE(plot("learningMovesPlot")->seriesData(QStringLiteral("run 2: fixed/spline")).size(), 6);
    }

    void withoutDatabaseOrCell()
    {
        LearningCurvesPanel bare {AppContext {}};
        QVERIFY(bare.storedRuns().empty());
        QVERIFY(!bare.primaryRun());
        QVERIFY(bare.findChild<QLabel *>(QStringLiteral("learningStatus"))
                    ->text()
                    .contains(QStringLiteral("No database")));
        QVERIFY(!bare.exportCsv(m_dir.filePath(QStringLiteral("none.csv"))));
        bare.prepareScreenshot(); // no cell: nothing to run, must not hang
        QVERIFY(bare.findChild<QLabel *>(QStringLiteral("learningSummary"))
                    ->text()
                    .contains(QStringLiteral("No run")));
    }
};

QTEST_MAIN(TestLearningCurvesPanel)
#include "tst_learningcurvespanel.moc"
