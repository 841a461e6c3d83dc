#include "core/access/Session.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"
#include "ui/AppContext.h"
#include "ui/LearningCurvesPanel.h"
#include "ui/ProductionPanel.h"
#include "ui/plots/PlotWidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStyleOptionButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using sc::core::access::AccessLevel;
using sc::core::access::Session;
using sc::core::session::CellSession;
using sc::core::session::CellState;
using sc::core::storage::Database;
using sc::ui::AppContext;
using sc::ui::LearningCurvesPanel;
using sc::ui::ProductionPanel;

namespace {
constexpr int kWaitMs = 60000; ///< a bound, not a duration: the checks poll (QTRY)
} // namespace

/// The operator's production page: without a cell, and driving the simulated cell's worker.
class TestProductionPanel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<CellSession> m_cell;
    std::unique_ptr<ProductionPanel> m_panel;
    std::unique_ptr<LearningCurvesPanel> m_curves;
    int m_assembliesSeen = 0;
    int m_batchesFinished = 0;
    int m_lastBatchAssemblies = -1;
    QString m_lastBatchReason;

    template<typename T> T *find(QWidget *w, const char *name)
    {
        T *child = w->findChild<T *>(QString::fromLatin1(name));
        if (!child)
            qWarning("no %s", name);
        return child;
    }
    QPushButton *button(const char *name) { return find<QPushButton>(m_panel.get(), name); }
    QString text(const char *name) { return find<QLabel>(m_panel.get(), name)->text(); }
    /// The alarm list as text, for failure messages.
    QString alarms()
    {
        QStringList out;
        auto *t = find<QTableWidget>(m_panel.get(), "productionAlarms");
        for (int r = 0; r < t->rowCount(); ++r)
            out << t->item(r, 1)->text() + QStringLiteral(": ") + t->item(r, 2)->text();
        return out.join(QStringLiteral(" | "));
    }
    void click(const char *name) { QTest::mouseClick(button(name), Qt::LeftButton); }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
    }

    void cleanupTestCase()
    {
        m_curves.reset();
        m_panel.reset();
        m_cell.reset(); // stops any batch and joins the worker
        m_db.reset();
    }

    void withoutCellSaysSoAndDisablesTheControls()
    {
        ProductionPanel panel {AppContext {}};
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QCOMPARE(panel.objectName(), QStringLiteral("production"));
        QCOMPARE(find<QLabel>(&panel, "productionState")->text(), QStringLiteral("no cell"));
        QVERIFY(find<QLabel>(&panel, "productionBanner")->isVisible());
        for (const char *name : {"productionStart", "productionStop", "productionEStop", "productionReset"})
            QVERIFY2(!find<QPushButton>(&panel, name)->isEnabled(), name);
        QVERIFY(!find<QSpinBox>(&panel, "productionBatchSize")->isEnabled());
        QVERIFY(!find<QCheckBox>(&panel, "productionFresh")->isEnabled());
        QCOMPARE(find<QLabel>(&panel, "productionCycles")->text(), QStringLiteral("0"));
        QCOMPARE(find<QLabel>(&panel, "productionMean3Sigma")->text(), QStringLiteral("—"));
        panel.prepareScreenshot(); // no cell: returns at once
        QTest::mouseClick(find<QPushButton>(&panel, "productionStart"), Qt::LeftButton); // disabled: no-op
        QCOMPARE(panel.statistics().cycles(), 0);
    }

    void operatorControlsAreTouchSized()
    {
        // The room the panel has in a 1280 × 800 main window, less the navigation and status bar.
        ProductionPanel panel {AppContext {}};
        panel.resize(1060, 720);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        for (const char *name :
             {"productionBatchSizeDown", "productionBatchSizeUp", "productionSeedDown", "productionSeedUp"}) {
            auto *b = find<QPushButton>(&panel, name);
            QVERIFY2(b->width() >= 40 && b->height() >= 40, name);
        }
        auto *spin = find<QSpinBox>(&panel, "productionBatchSize");
        find<QPushButton>(&panel, "productionBatchSizeUp")->parentWidget()->setEnabled(true);
        const int before = spin->value();
        QTest::mouseClick(find<QPushButton>(&panel, "productionBatchSizeUp"), Qt::LeftButton);
        QCOMPARE(spin->value(), before + 1);
        auto *fresh = find<QCheckBox>(&panel, "productionFresh");
        QVERIFY(fresh->height() >= 40);
        QStyleOptionButton option;
        option.initFrom(fresh);
        QVERIFY(fresh->style()->subElementRect(QStyle::SE_CheckBoxIndicator, &option, fresh).height() >= 24);
        // Labels sit level with their fields, not at their top.
        for (QLabel *label : panel.findChildren<QLabel *>()) {
            if (label->text() != QStringLiteral("Assemblies"))
                continue;
            const int labelMid = label->mapTo(&panel, label->rect().center()).y();
            const int fieldMid = spin->mapTo(&panel, spin->rect().center()).y();
            QVERIFY2(std::abs(labelMid - fieldMid) <= 3,
                     qPrintable(QStringLiteral("%1 vs %2").arg(labelMid).arg(fieldMid)));
        }
        // The alarm list shows a handful of rows.
        auto *alarms = find<QTableWidget>(&panel, "productionAlarms");
        QVERIFY2(alarms->viewport()->height() >= 5 * alarms->verticalHeader()->defaultSectionSize(),
                 qPrintable(QString::number(alarms->viewport()->height())));
    }

    void freshNeedsTheEngineerLevel()
    {
        ProductionPanel panel {AppContext {}};
        panel.setSession(Session::anonymousOperator());
        QVERIFY(!find<QCheckBox>(&panel, "productionFresh")->isEnabled());
        const QString reason = find<QLabel>(&panel, "productionFreshReason")->text();
        QVERIFY2(reason.contains(QStringLiteral("engineer level")), qPrintable(reason));
        QVERIFY(reason.contains(QStringLiteral("Operator (not logged in)")));
        QVERIFY(!panel.request().fresh);
        // The operator may still choose learned or fixed, and the part.
        auto *strategy = find<QComboBox>(&panel, "productionStrategy");
        QCOMPARE(strategy->count(), 2);
        strategy->setCurrentIndex(strategy->findData(QStringLiteral("fixed")));
        QCOMPARE(panel.request().strategy, QStringLiteral("fixed"));
        auto *part = find<QComboBox>(&panel, "productionPart");
        part->setCurrentIndex(part->findData(QStringLiteral("plain")));
        QCOMPARE(panel.request().part, QStringLiteral("plain"));
    }

    void startsTheSimulatedCell()
    {
        auto db = Database::open(m_dir.filePath(QStringLiteral("production.db")));
        QVERIFY(db);
        m_db = std::move(db).value();
        CellSession::Options options;
        options.databasePath = m_db->path();
        m_cell = std::make_unique<CellSession>(options);
        connect(m_cell.get(), &CellSession::assemblyFinished, this, [this] { ++m_assembliesSeen; });
        connect(m_cell.get(), &CellSession::batchFinished, this,
                [this](int assemblies, int, const QString &reason) {
                    ++m_batchesFinished;
                    m_lastBatchAssemblies = assemblies;
                    m_lastBatchReason = reason;
                });
        AppContext context;
        context.database = m_db.get();
        context.databasePath = m_db->path();
        context.cell = m_cell.get();
        m_panel = std::make_unique<ProductionPanel>(context);
        m_curves = std::make_unique<LearningCurvesPanel>(context);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
        QTRY_COMPARE_WITH_TIMEOUT(m_panel->cellState(), CellState::Idle, kWaitMs);
        QVERIFY(!find<QLabel>(m_panel.get(), "productionBanner")->isVisible());
        QVERIFY(button("productionStart")->isEnabled());
        QVERIFY(button("productionEStop")->isEnabled()); // always, while connected
        QVERIFY(!button("productionStop")->isEnabled());
        QVERIFY(!button("productionReset")->isEnabled());
        QVERIFY(text("productionState").startsWith(QStringLiteral("idle")));
        m_panel->setSession(Session::loggedIn(QStringLiteral("eve"), AccessLevel::Engineer, {}));
        QVERIFY(find<QCheckBox>(m_panel.get(), "productionFresh")->isEnabled());
    }

    void shortBatchUpdatesTheCountersAndTheCurves()
    {
        QVERIFY(m_cell);
        find<QSpinBox>(m_panel.get(), "productionBatchSize")->setValue(5);
        find<QCheckBox>(m_panel.get(), "productionFresh")->setChecked(true);
        const int batches = m_batchesFinished;
        click("productionStart");
        QTRY_VERIFY_WITH_TIMEOUT(m_batchesFinished > batches, kWaitMs);
        QVERIFY2(m_lastBatchAssemblies == 5,
                 qPrintable(QStringLiteral("%1 assemblies, ended: %2; alarms: %3")
                                .arg(m_lastBatchAssemblies)
                                .arg(m_lastBatchReason, alarms())));
        QTRY_COMPARE_WITH_TIMEOUT(m_panel->cellState(), CellState::Idle, kWaitMs);
        const auto &s = m_panel->statistics();
        QCOMPARE(s.cycles(), 5);
        QCOMPARE(s.successes() + s.aborts(), s.cycles());
        QCOMPARE(text("productionCycles"), QStringLiteral("5"));
        QVERIFY(s.meanCycleTimeS().value() > 0.0);
        QVERIFY(text("productionMeanCycle").endsWith(QStringLiteral(" s")));
        QVERIFY(text("productionMean3Sigma").endsWith(QStringLiteral(" s")));
        QVERIFY(text("productionFirstTimeThrough").endsWith(QStringLiteral(" %")));
        QCOMPARE(find<QTableWidget>(m_panel.get(), "productionAbortReasons")->rowCount(),
                 int(s.abortReasons().size()));
        QVERIFY(!find<QCheckBox>(m_panel.get(), "productionFresh")->isChecked()); // one-off

        // The learning curves followed live, then read the stored run back.
        QVERIFY(m_curves->primaryRun());
        QCOMPARE(m_curves->primaryRun()->points.size(), std::size_t {5});
        auto *moves = m_curves->findChild<sc::ui::plots::PlotWidget *>(QStringLiteral("learningMovesPlot"));
        QTRY_COMPARE_WITH_TIMEOUT(moves->seriesData(m_curves->primaryRun()->shortName()).size(), 5, kWaitMs);
        QTRY_COMPARE_WITH_TIMEOUT(m_curves->storedRuns().size(), std::size_t {1}, kWaitMs);
        QCOMPARE(m_curves->storedRuns()[0].points.size(), std::size_t {5});
    }

    void stopMidBatchLeavesTheCellIdleAndTheCountersRight()
    {
        QVERIFY(m_cell);
        m_panel->clearCounters();
        find<QSpinBox>(m_panel.get(), "productionBatchSize")->setValue(0); // until stopped
        const int batches = m_batchesFinished;
        click("productionStart");
        QTRY_COMPARE_WITH_TIMEOUT(m_panel->cellState(), CellState::Running, kWaitMs);
        QVERIFY(button("productionStop")->isEnabled());
        QVERIFY(!button("productionStart")->isEnabled());
        QVERIFY(!find<QSpinBox>(m_panel.get(), "productionBatchSize")->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(m_panel->statistics().cycles() >= 2, kWaitMs);
        click("productionStop");
        QTRY_VERIFY_WITH_TIMEOUT(m_batchesFinished > batches, kWaitMs);
        QTRY_COMPARE_WITH_TIMEOUT(m_panel->cellState(), CellState::Idle, kWaitMs);
        const auto &s = m_panel->statistics();
        QCOMPARE(s.successes() + s.aborts(), s.cycles());
        QCOMPARE(s.cycles(), m_lastBatchAssemblies);
        QVERIFY(button("productionStart")->isEnabled());
    }

    void eStopHaltsAndResetReturnsToIdle()
    {
        QVERIFY(m_cell);
        find<QSpinBox>(m_panel.get(), "productionBatchSize")->setValue(0);
        int seenAtEStop = -1;
        QObject guard; // disconnects the lambda when the test function returns, even on failure
        connect(m_cell.get(), &CellSession::stateChanged, &guard, [&](CellState state) {
            if (state == CellState::EStopped && seenAtEStop < 0)
                seenAtEStop = m_assembliesSeen;
        });
        const int batches = m_batchesFinished;
        const int alarms = m_panel->alarmCount();
        click("productionStart");
        QTRY_VERIFY_WITH_TIMEOUT(
            m_panel->statistics().cycles() >= 1 && m_panel->cellState() == CellState::Running, kWaitMs);
        click("productionEStop");
        QTRY_COMPARE_WITH_TIMEOUT(m_panel->cellState(), CellState::EStopped, kWaitMs);
        QVERIFY(seenAtEStop >= 0);
        QVERIFY(!button("productionStart")->isEnabled());
        QVERIFY(button("productionReset")->isEnabled());
        QVERIFY(button("productionEStop")->isEnabled());
        QVERIFY(m_panel->alarmCount() > alarms);
        auto *alarmTable = find<QTableWidget>(m_panel.get(), "productionAlarms");
        bool eStopListed = false;
        for (int r = 0; r < alarmTable->rowCount(); ++r)
            eStopListed = eStopListed || alarmTable->item(r, 1)->text() == QStringLiteral("E-STOP");
        QVERIFY(eStopListed);
        QTRY_VERIFY_WITH_TIMEOUT(m_batchesFinished > batches, kWaitMs);
        // Reset is queued behind anything the worker sent before: once Idle is back, every
        // signal of the halted batch has arrived, and no assembly finished after the e-stop.
        click("productionReset");
        QTRY_COMPARE_WITH_TIMEOUT(m_panel->cellState(), CellState::Idle, kWaitMs);
        QCOMPARE(m_assembliesSeen, seenAtEStop);
        const auto &s = m_panel->statistics();
        QCOMPARE(s.successes() + s.aborts(), s.cycles());
        QVERIFY(button("productionStart")->isEnabled());
    }

    void screenshotRunsAShortBatch()
    {
        QVERIFY(m_cell);
        const int cycles = m_panel->statistics().cycles();
        m_panel->prepareScreenshot();
        QCOMPARE(m_panel->statistics().cycles(), cycles + ProductionPanel::kScreenshotAssemblies);
        QTRY_COMPARE_WITH_TIMEOUT(m_panel->cellState(), CellState::Idle, kWaitMs);
    }
};

QTEST_MAIN(TestProductionPanel)
#include "tst_productionpanel.moc"
