#include "core/access/Session.h"
#include "core/profiles/ProfileStore.h"
#include "core/profiles/RecordedAssemblies.h"
#include "core/storage/Database.h"
#include "ui/AppContext.h"
#include "ui/BackgroundJob.h"
#include "ui/TuningHistograms.h"
#include "ui/TuningPanel.h"
#include "ui/TuningProfileForm.h"
#include "ui/TuningSampleRecorder.h"
#include "ui/plots/PlotWidget.h"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;
using sc::ui::TuningPanel;

namespace {

QString cell(QTableWidget *t, const QString &rowName, int column)
{
    for (int r = 0; r < t->rowCount(); ++r) {
        if (t->item(r, 0) && t->item(r, 0)->text() == rowName)
            return t->item(r, column) ? t->item(r, column)->text() : QString();
    }
    return QStringLiteral("<no row %1>").arg(rowName);
}

} // namespace

/// @brief The tuning panel offscreen: editing with live validation, replay, proposal, diff,
/// save and activation, and the access rule.
class TestTuningPanel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<core::storage::Database> m_db;
    ui::AppContext m_context;
    int m_recordedMoves = 0;

    std::unique_ptr<TuningPanel> makePanel()
    {
        auto p = std::make_unique<TuningPanel>(m_context);
        p->resize(1400, 900);
        return p;
    }
    template<typename T> static T *child(QObject *parent, const QString &name)
    {
        T *w = parent->findChild<T *>(name);
        if (!w)
            qWarning("no child %s", qPrintable(name));
        return w;
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void init()
    {
        static int n = 0;
        auto db = core::storage::Database::open(m_dir.filePath(QStringLiteral("t%1.db").arg(++n)));
        QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
        m_db = std::move(db).value();
        auto recorded = ui::TuningSampleRecorder::record(*m_db, 6, 11);
        QVERIFY2(recorded, qPrintable(recorded ? QString() : recorded.error().toString()));
        m_recordedMoves = 0;
        // Held in a variable: a range-for over *load() would read a destroyed temporary.
        const auto assemblies = core::profiles::RecordedAssemblies::load(*m_db);
        QVERIFY(assemblies);
        for (const auto &a : *assemblies)
            m_recordedMoves += static_cast<int>(a.moves.size());
        QVERIFY(m_recordedMoves > 0);
        m_context = {};
        m_context.database = m_db.get();
        m_context.databasePath = m_db->path();
    }
    void cleanup() { m_db.reset(); }

    void editingValidatesLiveNamingTheField()
    {
        auto panel = makePanel();
        panel->show();
        auto *edge = child<QDoubleSpinBox>(panel.get(), QStringLiteral("edges.Fz.negative[2]"));
        auto *save = child<QPushButton>(panel.get(), QStringLiteral("saveVersionButton"));
        auto *list = child<QListWidget>(panel.get(), QStringLiteral("validationList"));
        QVERIFY(edge && save && list);
        QVERIFY(save->isEnabled()); // access control off: a fresh database has no accounts
        QCOMPARE(list->count(), 0);

        edge->setValue(9.0); // below edge 1 (10 N)
        QCOMPARE(list->count(), 1);
        QVERIFY2(
            list->item(0)->text().startsWith(QStringLiteral("edges.Fz.negative[2]: edges must be strictly")),
            qPrintable(list->item(0)->text()));
        QVERIFY(panel->form()->markedFields().contains(QStringLiteral("edges.Fz.negative[2]")));
        QVERIFY(!save->isEnabled());
        // The histogram draws the edge where it was typed.
        auto *fz = panel->histograms()->plot(2);
        QVERIFY(fz->hasReferenceLine(QStringLiteral("edge_Fz_neg_2")));

        auto *weight = child<QDoubleSpinBox>(panel.get(), QStringLiteral("weights[0]"));
        weight->setValue(1.3);
        QCOMPARE(list->count(), 2);
        QVERIFY(panel->validationMessages()
                    .join(QLatin1Char('\n'))
                    .contains(QStringLiteral("weights[0]: 1.3 is outside")));

        edge->setValue(15.0);
        weight->setValue(1.0);
        QCOMPARE(list->count(), 0);
        QVERIFY(panel->form()->markedFields().isEmpty());
        QVERIFY(save->isEnabled());
    }

    void replayShowsCountsAndHistograms()
    {
        auto panel = makePanel();
        QSignalSpy done(panel.get(), &TuningPanel::replayFinished);
        panel->show(); // the first show replays
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
        QCOMPARE(done.first().first().toBool(), true);
        auto *table = child<QTableWidget>(panel.get(), QStringLiteral("replayTable"));
        QCOMPARE(cell(table, QStringLiteral("Assemblies"), 1), QStringLiteral("6"));
        QCOMPARE(cell(table, QStringLiteral("Moves"), 1), QString::number(m_recordedMoves));
        QCOMPARE(panel->histograms()->readingCount(2), std::size_t(m_recordedMoves));
        QVERIFY(!panel->histograms()->plot(2)->seriesData(QStringLiteral("Readings")).isEmpty());

        // Coarser Fz edges: fewer distinct states than under the active (thesis) profile.
        const int before = panel->lastReplay()->distinctStates;
        for (int k = 0; k < 5; ++k)
            child<QDoubleSpinBox>(panel.get(), QStringLiteral("edges.Fz.negative[%1]").arg(k))
                ->setValue(100.0 * (k + 1));
        child<QPushButton>(panel.get(), QStringLiteral("replayButton"))->click();
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 2, 60000);
        QVERIFY(panel->lastReplay()->distinctStates < before);
        QCOMPARE(cell(table, QStringLiteral("Distinct states visited"), 2), QString::number(before));
        // Says that nothing ran on the cell, not that nothing moved in the data.
        QVERIFY(child<QLabel>(panel.get(), QStringLiteral("replaySummary"))
                    ->text()
                    .contains(QStringLiteral("the robot was not moved")));
    }

    void histogramsAreReadableOnTheSmallestScreen()
    {
        // Less than the room the panel has in a 1280 × 800 main window (less the navigation and
        // status bar): the plots still get their minimum width and, above the results, most of
        // the height (they were 160 px high at 1280 × 800).
        constexpr int kMinPlotWidth = 160;
        constexpr int kMinPlotHeight = 180;
        constexpr double kMinLabelGapPx = 6.0;
        TuningPanel panel(m_context);
        panel.resize(1060, 720);
        QSignalSpy done(&panel, &TuningPanel::replayFinished);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
        auto *caption = child<QLabel>(&panel, QStringLiteral("histogramCaption"));
        QVERIFY(caption && caption->isVisible());
        QVERIFY(caption->text().contains(QStringLiteral("moves"), Qt::CaseInsensitive));
        const auto defaults = core::learning::TuningProfile {}.edges;
        for (int a = 0; a < core::learning::kAxes; ++a) {
            auto *plot = panel.histograms()->plot(a);
            const QString name = plot->objectName();
            QVERIFY2(
                plot->width() >= kMinPlotWidth && plot->height() >= kMinPlotHeight,
                qPrintable(QStringLiteral("%1: %2×%3").arg(name).arg(plot->width()).arg(plot->height())));
            QVERIFY(plot->yAxisTitle().isEmpty()); // the caption says what the bars count
            // The edges stay where the profile puts them, painted under the bars.
            const QStringList order = plot->paintOrder();
            for (int k = 0; k < core::learning::kMaxLevel; ++k) {
                for (const char *side : {"neg", "pos"}) {
                    const QString edge = QStringLiteral("edge_%1_%2_%3")
                                             .arg(name.mid(QStringLiteral("histogram_").size()))
                                             .arg(QString::fromLatin1(side))
                                             .arg(k);
                    QVERIFY2(plot->hasReferenceLine(edge), qPrintable(edge));
                    QVERIFY2(order.indexOf(edge) < order.indexOf(QStringLiteral("Readings")),
                             qPrintable(edge));
                }
            }
            QCOMPARE(plot->xMax(), -plot->xMin());
            QVERIFY(plot->xMax() > defaults[std::size_t(a)].positive.back());
            // Round ticks whose labels do not run together.
            auto gapOk = [plot, kMinLabelGapPx] {
                const auto labels = plot->drawnTickLabels(Qt::Horizontal);
                if (labels.size() < 2)
                    return false;
                for (qsizetype i = 1; i < labels.size(); ++i)
                    if (labels[i].rect.left() - labels[i - 1].rect.right() < kMinLabelGapPx)
                        return false;
                return true;
            };
            QTRY_VERIFY2_WITH_TIMEOUT(gapOk(), qPrintable(name), 5000);
        }
    }

    void proposalFillsEdgesAndShowsReasoning()
    {
        auto panel = makePanel();
        QSignalSpy done(panel.get(), &TuningPanel::proposalFinished);
        child<QDoubleSpinBox>(panel.get(), QStringLiteral("proposeK"))->setValue(10.0);
        child<QPushButton>(panel.get(), QStringLiteral("proposeButton"))->click();
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
        QCOMPARE(done.first().first().toBool(), true);
        const QString reasoning
            = child<QPlainTextEdit>(panel.get(), QStringLiteral("reasoningText"))->toPlainText();
        QVERIFY2(reasoning.contains(QStringLiteral("noise σ")), qPrintable(reasoning));
        QVERIFY(reasoning.contains(QStringLiteral("edges.Fz.negative proposed")));
        QVERIFY(reasoning.contains(QStringLiteral("closer than 10·σ")));
        QVERIFY(panel->validationMessages().isEmpty());
        const auto edges = panel->form()->profile().edges;
        QVERIFY(edges[2].negative != core::learning::TuningProfile {}.edges[2].negative);
    }

    void diffAgainstTheActiveProfile()
    {
        auto panel = makePanel();
        child<QDoubleSpinBox>(panel.get(), QStringLiteral("increments.z_mm"))->setValue(0.5);
        child<QPushButton>(panel.get(), QStringLiteral("diffButton"))->click();
        auto *table = child<QTableWidget>(panel.get(), QStringLiteral("diffTable"));
        QCOMPARE(table->rowCount(), 1);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("increments.z_mm"));
        QCOMPARE(table->item(0, 1)->text(), QStringLiteral("0.4"));
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("0.5"));
        QVERIFY(child<QLabel>(panel.get(), QStringLiteral("diffSummary"))
                    ->text()
                    .contains(QStringLiteral("1 field")));
    }

    void saveAndActivate()
    {
        auto panel = makePanel();
        QSignalSpy activated(panel.get(), &TuningPanel::profileActivated);
        panel->form()->findChild<QLineEdit *>(QStringLiteral("name"))->setText(QStringLiteral("line-7"));
        child<QDoubleSpinBox>(panel.get(), QStringLiteral("thresholds_N.Fz.lower"))->setValue(-25.0);
        child<QPushButton>(panel.get(), QStringLiteral("saveVersionButton"))->click();
        core::profiles::ProfileStore store(*m_db);
        QCOMPARE(store.list()->size(), std::size_t(1));
        QCOMPARE(store.get(QStringLiteral("line-7"))->profile.fz.lower, -25.0);
        auto *activate = child<QPushButton>(panel.get(), QStringLiteral("activateButton"));
        QVERIFY(activate->isEnabled());
        activate->click();
        QCOMPARE(store.active()->info.name, QStringLiteral("line-7"));
        QCOMPARE(activated.count(), 1);
        QVERIFY(child<QLabel>(panel.get(), QStringLiteral("activeLabel"))
                    ->text()
                    .contains(QStringLiteral("line-7")));
    }

    void activateSaysWhyItIsOff()
    {
        auto panel = makePanel();
        auto *activate = child<QPushButton>(panel.get(), QStringLiteral("activateButton"));
        auto *access = child<QLabel>(panel.get(), QStringLiteral("accessLabel"));
        QVERIFY(!activate->isEnabled());
        QVERIFY2(activate->toolTip().contains(QStringLiteral("built-in")), qPrintable(activate->toolTip()));
        QVERIFY(access->text().contains(QStringLiteral("built-in")));
        panel->form()->findChild<QLineEdit *>(QStringLiteral("name"))->setText(QStringLiteral("line-8"));
        child<QPushButton>(panel.get(), QStringLiteral("saveVersionButton"))->click();
        QVERIFY(activate->isEnabled());
        activate->click();
        QVERIFY(!activate->isEnabled());
        QVERIFY(activate->toolTip().contains(QStringLiteral("active one already")));
        // An edit: Activate would make the stored version active, not what the form shows.
        child<QDoubleSpinBox>(panel.get(), QStringLiteral("thresholds_N.Fz.lower"))->setValue(-27.0);
        QVERIFY(!activate->isEnabled());
        QVERIFY(activate->toolTip().contains(QStringLiteral("unsaved")));
        QVERIFY(access->text().contains(QStringLiteral("unsaved")));
    }

    void anglesInDegreesSign()
    {
        auto panel = makePanel();
        for (const char *name :
             {"increments.theta_deg", "rotation_search.step_deg", "rotation_search.limit_deg"})
            QCOMPARE(child<QDoubleSpinBox>(panel.get(), QString::fromLatin1(name))->suffix(),
                     QStringLiteral("°"));
    }

    void operatorIsLockedOut()
    {
        auto panel = makePanel();
        panel->setSession(core::access::Session::loggedIn(
            QStringLiteral("otto"), core::access::AccessLevel::Operator, QDateTime::currentDateTimeUtc()));
        QVERIFY(!child<QPushButton>(panel.get(), QStringLiteral("saveVersionButton"))->isEnabled());
        QVERIFY(!child<QPushButton>(panel.get(), QStringLiteral("activateButton"))->isEnabled());
        QVERIFY(child<QLabel>(panel.get(), QStringLiteral("accessLabel"))
                    ->text()
                    .contains(QStringLiteral("engineer")));
        // Core refuses anyway.
        auto saved = panel->saveNewVersion();
        QVERIFY(!saved);
        QVERIFY(saved.error().message.contains(QStringLiteral("engineer")));
        QVERIFY(core::profiles::ProfileStore(*m_db).list()->empty());
    }

    void whatIfDrawsBothCurves()
    {
        auto panel = makePanel();
        QSignalSpy done(panel.get(), &TuningPanel::whatIfFinished);
        child<QSpinBox>(panel.get(), QStringLiteral("whatIfAssemblies"))->setValue(4);
        child<QDoubleSpinBox>(panel.get(), QStringLiteral("increments.xy_mm"))->setValue(0.4);
        child<QPushButton>(panel.get(), QStringLiteral("whatIfButton"))->click();
        QVERIFY(panel->busy()); // on a worker: the GUI thread returns at once
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 300000);
        QCOMPARE(done.first().first().toBool(), true);
        auto *plot = child<ui::plots::PlotWidget>(panel.get(), QStringLiteral("whatIfPlot"));
        QCOMPARE(plot->seriesData(QStringLiteral("Edited profile")).size(), 4);
        QCOMPARE(plot->seriesData(QStringLiteral("Active profile")).size(), 4);
        QCOMPARE(panel->lastWhatIf()->candidate.moves.size(), std::size_t(4));
        QVERIFY(child<QLabel>(panel.get(), QStringLiteral("whatIfSummary"))
                    ->text()
                    .contains(QStringLiteral("seed 1")));
    }

    void destroyedWhileWhatIfRuns()
    {
        auto panel = makePanel();
        auto *job = child<ui::BackgroundJob>(panel.get(), QStringLiteral("tuning-job"));
        QVERIFY(job);
        QSignalSpy done(panel.get(), &TuningPanel::whatIfFinished);
        // The most the panel offers, 2 × 1000 simulated assemblies: the panel is gone long before.
        child<QSpinBox>(panel.get(), QStringLiteral("whatIfAssemblies"))->setValue(1000);
        child<QPushButton>(panel.get(), QStringLiteral("whatIfButton"))->click();
        QVERIFY(panel->busy());
        const std::shared_ptr<const ui::BackgroundJob::Run> run = job->current();
        QVERIFY(run);
        QVERIFY(!run->cancel.isCancelled());
        QTRY_VERIFY_WITH_TIMEOUT(run->started.load(), 60000); // the worker is simulating
        panel.reset();
        // The destructor cancelled and waited (bounded) for the what-if, which ended after the
        // cancel: it saw the token between two assemblies and stopped.
        QVERIFY(run->cancel.isCancelled());
        QVERIFY(run->ended.load());
        QVERIFY(run->cancelledWhenEnded.load());
        QCoreApplication::processEvents();
        QCOMPARE(done.count(), 0); // no result reached the destroyed panel
    }

    void screenshotRecordsWhenEmpty()
    {
        auto db = core::storage::Database::open(m_dir.filePath(QStringLiteral("empty.db")));
        QVERIFY(db);
        ui::AppContext context;
        context.database = db->get();
        context.databasePath = (*db)->path();
        TuningPanel panel(context);
        panel.resize(1400, 900);
        panel.prepareScreenshot();
        QCOMPARE(*core::profiles::RecordedAssemblies::count(**db), qint64(20));
        QVERIFY(panel.lastReplay().has_value());
        QVERIFY(panel.lastReplay()->moves > 0);
        QVERIFY(!panel.histograms()->plot(0)->seriesData(QStringLiteral("Readings")).isEmpty());
    }

    void noDatabaseDoesNotCrash()
    {
        ui::AppContext context;
        TuningPanel panel(context);
        panel.show();
        panel.prepareScreenshot();
        QVERIFY(!child<QPushButton>(&panel, QStringLiteral("replayButton"))->isEnabled());
        QVERIFY(child<QLabel>(&panel, QStringLiteral("accessLabel"))
                    ->text()
                    .contains(QStringLiteral("No database")));
    }
};

QTEST_MAIN(TestTuningPanel)
#include "tst_tuningpanel.moc"
