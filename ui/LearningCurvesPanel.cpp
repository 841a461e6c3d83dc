#include "ui/LearningCurvesPanel.h"

#include "core/access/AccessControl.h"
#include "core/learning/TuningProfile.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"
#include "ui/ExperienceGroup.h"
#include "ui/LearningCurveCsv.h"
#include "ui/LearningCurveHistory.h"
#include "ui/ProductionBatchRunner.h"
#include "ui/plots/PlotWidget.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>
#include <map>

namespace sc::ui {

using calibration::Expected;
using calibration::makeError;
using plots::PlotWidget;
using plots::SeriesStyle;

namespace {

const QString kLiveKey = QStringLiteral("live");
constexpr double kRatioMargin = 0.04; ///< of the full scale, below 0 and above the top

using Extract = std::function<std::optional<double>(const LearningCurveRun &, std::size_t)>;

/// One curve of a run: x = assembly number (1-based), y = @p extract (points without a value are skipped).
QList<QPointF> curve(const LearningCurveRun &run, const Extract &extract)
{
    QList<QPointF> out;
    out.reserve(qsizetype(run.points.size()));
    for (std::size_t i = 0; i < run.points.size(); ++i)
        if (const auto y = extract(run, i))
            out.append(QPointF(run.points[i].index + 1, *y));
    return out;
}

std::optional<double> movesOf(const LearningCurveRun &r, std::size_t i)
{
    return r.points[i].moves;
}
std::optional<double> cycleOf(const LearningCurveRun &r, std::size_t i)
{
    return r.points[i].cycleTimeS;
}
std::optional<double> giSOf(const LearningCurveRun &r, std::size_t i)
{
    return r.points[i].giS;
}
std::optional<double> giLOf(const LearningCurveRun &r, std::size_t i)
{
    return r.points[i].giL;
}
std::optional<double> experienceOf(const LearningCurveRun &r, std::size_t i)
{
    return static_cast<double>(r.points[i].experienceStates);
}

QString number(const std::optional<double> &v, int decimals)
{
    return v ? QString::number(*v, 'f', decimals) : QStringLiteral("—");
}

} // namespace

LearningCurvesPanel::LearningCurvesPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
    , m_session(context.access ? context.access->session() : core::access::Session::accessControlDisabled())
    , m_excludeFirst(core::learning::TuningProfile {}.gradingExcludeFirst)
{
    setObjectName(panelId());
    buildUi();
    m_redrawTimer.setSingleShot(true);
    m_redrawTimer.setInterval(kRedrawMs);
    connect(&m_redrawTimer, &QTimer::timeout, this, &LearningCurvesPanel::redraw);
    if (auto *cell = m_context.cell) {
        connect(cell, &core::session::CellSession::assemblyFinished, this,
                &LearningCurvesPanel::onAssemblyFinished);
        connect(cell, &core::session::CellSession::batchFinished, this, [this] { (void)refresh(); });
    }
    (void)refresh();
}

LearningCurvesPanel::~LearningCurvesPanel() = default;

void LearningCurvesPanel::buildUi()
{
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("learningStatus"));
    m_status->setWordWrap(true);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("learningSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setAlignment(Qt::AlignTop | Qt::AlignLeft);

    m_primary = new QComboBox(this);
    m_primary->setObjectName(QStringLiteral("learningRun"));
    m_primary->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_primary->setMinimumContentsLength(30);
    m_compare = new QComboBox(this);
    m_compare->setObjectName(QStringLiteral("learningCompare"));
    m_compare->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_compare->setMinimumContentsLength(30);
    const auto changed = [this] {
        if (!m_updatingSelectors)
            redraw();
    };
    connect(m_primary, &QComboBox::currentIndexChanged, this, changed);
    connect(m_compare, &QComboBox::currentIndexChanged, this, changed);

    m_refresh = new QPushButton(tr("Refresh"), this);
    m_refresh->setObjectName(QStringLiteral("learningRefresh"));
    connect(m_refresh, &QPushButton::clicked, this, [this] { (void)refresh(); });
    m_loadCsv = new QPushButton(tr("Compare with CSV…"), this);
    m_loadCsv->setObjectName(QStringLiteral("learningLoadCsv"));
    connect(m_loadCsv, &QPushButton::clicked, this, &LearningCurvesPanel::chooseCsvToLoad);
    m_exportCsv = new QPushButton(tr("Export CSV…"), this);
    m_exportCsv->setObjectName(QStringLiteral("learningExportCsv"));
    connect(m_exportCsv, &QPushButton::clicked, this, &LearningCurvesPanel::chooseCsvToExport);
    m_exportImages = new QPushButton(tr("Export plots…"), this);
    m_exportImages->setObjectName(QStringLiteral("learningExportImages"));
    connect(m_exportImages, &QPushButton::clicked, this, &LearningCurvesPanel::chooseImagesToExport);

    auto *selectors = new QHBoxLayout;
    selectors->addWidget(new QLabel(tr("Run"), this));
    selectors->addWidget(m_primary, 1);
    selectors->addWidget(new QLabel(tr("Compare with"), this));
    selectors->addWidget(m_compare, 1);
    selectors->addWidget(m_refresh);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_loadCsv);
    buttons->addWidget(m_exportCsv);
    buttons->addWidget(m_exportImages);
    buttons->addStretch(1);
    m_experienceGroup = new ExperienceGroup(m_context.cell, this);
    m_experienceGroup->setSession(m_session);
    connect(m_experienceGroup, &ExperienceGroup::jobFinished, this,
            [this](bool ok, const QString &message) { setStatus(message, !ok); });
    buttons->addWidget(m_experienceGroup);

    // Every plot counts assemblies: whole numbers on x, and on y for the counts.
    const QString assembly = tr("assembly");
    const auto plot = [&](const char *name, const QString &title, const QString &y) {
        auto *p = new PlotWidget(QString::fromLatin1(name), this);
        p->setTitle(title);
        p->setAxisTitles(assembly, y);
        p->setLegendVisible(true);
        p->setMinimumSize(320, 190); // three rows of them fit in an 800 px window
        p->setIntegerTicks(Qt::Horizontal, true);
        return p;
    };
    // Short axis titles (the plots are short); the plot titles say what is counted.
    m_moves = plot("learningMovesPlot", tr("Moves per assembly"), tr("moves"));
    m_cycle = plot("learningCycleTimePlot", tr("Cycle time"), PlotWidget::axisTitle(tr("time"), tr("s")));
    m_indices = plot("learningIndicesPlot", tr("Grading indices GI_S (solid), GI_L (dashed) (§7.3.2)"),
                     tr("index"));
    // Per cent, as the Production page shows the success rate.
    m_success = plot("learningSuccessPlot", tr("Success rate (cumulative, %)"), QStringLiteral("%"));
    m_experience
        = plot("learningExperiencePlot", tr("Experience: states with a stored example"), tr("states"));
    m_moves->setIntegerTicks(Qt::Vertical, true);
    m_experience->setIntegerTicks(Qt::Vertical, true);

    // Ratios keep their whole scale, a little beyond it so that a curve at 0 or at the top is
    // not drawn on the plot's edge; the data is drawn over the reference lines.
    for (auto [p, top] : {std::pair {m_indices, 1.0}, std::pair {m_success, 100.0}}) {
        p->setReferenceLine(QStringLiteral("zero"), Qt::Horizontal, 0.0);
        p->setReferenceLine(QStringLiteral("one"), Qt::Horizontal, top);
        p->setYRange(-kRatioMargin * top, (1.0 + kRatioMargin) * top);
        p->setTickInterval(Qt::Vertical, 0.2 * top);
    }

    auto *grid = new QGridLayout;
    grid->addWidget(m_moves, 0, 0);
    grid->addWidget(m_cycle, 0, 1);
    grid->addWidget(m_indices, 1, 0);
    grid->addWidget(m_success, 1, 1);
    grid->addWidget(m_experience, 2, 0);
    grid->addWidget(m_summary, 2, 1);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(selectors);
    layout->addLayout(buttons);
    layout->addWidget(m_status);
    layout->addLayout(grid, 1);
}

void LearningCurvesPanel::setSession(const core::access::Session &session)
{
    m_session = session;
    m_experienceGroup->setSession(session);
}

void LearningCurvesPanel::setStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

QString LearningCurvesPanel::keyOf(const LearningCurveRun &run, int csvIndex)
{
    switch (run.source) {
    case LearningCurveRun::Source::Live:
        return kLiveKey;
    case LearningCurveRun::Source::Csv:
        return QStringLiteral("csv:%1").arg(csvIndex);
    case LearningCurveRun::Source::Database:
        break;
    }
    return QStringLiteral("db:%1").arg(run.firstAssemblyId);
}

const LearningCurveRun *LearningCurvesPanel::runFor(const QString &key) const
{
    if (key == kLiveKey)
        return m_live ? &*m_live : nullptr;
    if (key.startsWith(QLatin1String("db:"))) {
        const qint64 id = key.mid(3).toLongLong();
        for (const auto &r : m_stored)
            if (r.firstAssemblyId == id)
                return &r;
    }
    if (key.startsWith(QLatin1String("csv:"))) {
        const int i = key.mid(4).toInt();
        if (i >= 0 && i < int(m_csv.size()))
            return &m_csv[std::size_t(i)];
    }
    return nullptr;
}

const LearningCurveRun *LearningCurvesPanel::primaryRun() const
{
    return runFor(m_primary->currentData().toString());
}

const LearningCurveRun *LearningCurvesPanel::comparisonRun() const
{
    return runFor(m_compare->currentData().toString());
}

QStringList LearningCurvesPanel::runKeys() const
{
    QStringList keys;
    for (int i = 0; i < m_primary->count(); ++i)
        keys << m_primary->itemData(i).toString();
    return keys;
}

bool LearningCurvesPanel::selectPrimary(const QString &key)
{
    const int i = m_primary->findData(key);
    if (i < 0)
        return false;
    m_primary->setCurrentIndex(i);
    redraw();
    return true;
}

bool LearningCurvesPanel::selectComparison(const QString &key)
{
    const int i = m_compare->findData(key.isEmpty() ? QString() : key);
    if (i < 0)
        return false;
    m_compare->setCurrentIndex(i);
    redraw();
    return true;
}

QString LearningCurvesPanel::newestStoredKey(const QString &strategy, bool sameStrategy) const
{
    for (auto it = m_stored.crbegin(); it != m_stored.crend(); ++it)
        if (strategy.isEmpty() || (it->strategy == strategy) == sameStrategy)
            return keyOf(*it);
    return {};
}

void LearningCurvesPanel::rebuildSelectors()
{
    const QString primary = m_primary->currentData().toString();
    const QString compare = m_compare->currentData().toString();
    m_updatingSelectors = true;
    m_primary->clear();
    m_compare->clear();
    m_compare->addItem(tr("(none)"), QString());
    const auto add = [this](const LearningCurveRun &run, const QString &key) {
        m_primary->addItem(run.label(), key);
        m_compare->addItem(run.label(), key);
    };
    if (m_live)
        add(*m_live, kLiveKey);
    for (auto it = m_stored.crbegin(); it != m_stored.crend(); ++it) // newest first
        add(*it, keyOf(*it));
    for (int i = 0; i < int(m_csv.size()); ++i)
        add(m_csv[std::size_t(i)], keyOf(m_csv[std::size_t(i)], i));
    const int p = m_primary->findData(primary);
    m_primary->setCurrentIndex(p >= 0 ? p : 0); // default: the live batch, else the newest run
    const int c = m_compare->findData(compare);
    m_compare->setCurrentIndex(c >= 0 ? c : 0);
    m_updatingSelectors = false;
}

Expected<void> LearningCurvesPanel::refresh()
{
    if (!m_context.database) {
        setStatus(tr("No database: only the live curves of a batch can be shown."));
        rebuildSelectors();
        redraw();
        return {};
    }
    // Synchronous on the GUI connection: the read is linear in the history and short (measured
    // ~15 ms for 2,000 stored assemblies, ~65 ms for 10,000), not worth a worker and a wait state.
    auto runs = LearningCurveHistory::load(*m_context.database, m_excludeFirst);
    if (!runs) {
        setStatus(tr("Cannot read the assembly history: %1").arg(runs.error().toString()), true);
        return runs.error();
    }
    m_stored = std::move(runs).value();
    for (std::size_t i = 0; i < m_stored.size(); ++i) // oldest first
        m_stored[i].number = int(i) + 1;
    std::size_t assemblies = 0;
    for (const auto &r : m_stored)
        assemblies += r.points.size();
    setStatus(m_stored.empty()
                  ? tr("No assemblies stored yet: run a batch on the Production page.")
                  : tr("%n stored run(s), %1 assemblies.", nullptr, int(m_stored.size())).arg(assemblies));
    rebuildSelectors();
    redraw();
    return {};
}

void LearningCurvesPanel::onAssemblyFinished(const core::assembly::AssemblyResult &result)
{
    if (!m_live || !m_live->continuedBy(result)) {
        LearningCurveRun run;
        run.source = LearningCurveRun::Source::Live;
        run.strategy = result.strategy;
        run.part = result.part;
        run.seed = result.seed;
        m_live = std::move(run);
        m_live->points.push_back(LearningCurveRun::pointOf(result));
        rebuildSelectors();
        m_primary->setCurrentIndex(m_primary->findData(kLiveKey)); // follow the new batch
    } else {
        m_live->points.push_back(LearningCurveRun::pointOf(result));
        if (const int i = m_primary->findData(kLiveKey); i >= 0) {
            m_primary->setItemText(i, m_live->label());
            m_compare->setItemText(m_compare->findData(kLiveKey), m_live->label());
        }
    }
    scheduleRedraw();
}

void LearningCurvesPanel::scheduleRedraw()
{
    if (!m_redrawTimer.isActive())
        m_redrawTimer.start();
}

void LearningCurvesPanel::redraw()
{
    m_redrawTimer.stop();
    const LearningCurveRun *primary = primaryRun();
    const LearningCurveRun *compare = comparisonRun();
    if (compare == primary)
        compare = nullptr;

    struct Curve
    {
        PlotWidget *plot;
        QString prefix;
        Extract extract;
        Qt::PenStyle pen = Qt::SolidLine;
    };
    const std::vector<Curve> curves {
        {m_moves, QString(), movesOf},
        {m_cycle, QString(), cycleOf},
        {m_indices, QStringLiteral("GI_S "), giSOf},
        {m_indices, QStringLiteral("GI_L "), giLOf, Qt::DashLine},
        {m_success, QString(), {}}, // cumulative: drawn in one pass below
        {m_experience, QString(), experienceOf},
    };
    // The indices' legend names two curves of each run: the run's tag keeps it short enough
    // to show whole; the other legends say what the run is.
    const auto seriesName = [this](const Curve &c, const LearningCurveRun &run) {
        return c.plot == m_indices ? c.prefix + run.tag() : c.prefix + run.shortName();
    };

    // The series each plot should have, in order; rebuilt only when that changes. A run has the
    // colour of its selector (run, compare with) on every plot, whatever was drawn before.
    struct Wanted
    {
        QStringList names;
        std::vector<std::pair<QColor, Qt::PenStyle>> looks;
    };
    std::map<PlotWidget *, Wanted> wanted;
    for (const Curve &c : curves) {
        int slot = 0;
        for (const LearningCurveRun *run : {primary, compare}) {
            if (run) {
                wanted[c.plot].names << seriesName(c, *run);
                wanted[c.plot].looks.emplace_back(PlotWidget::paletteColour(slot), c.pen);
            }
            ++slot;
        }
        wanted.try_emplace(c.plot);
    }
    for (auto &[plot, w] : wanted) {
        if (plot->seriesNames() == w.names)
            continue;
        for (const QString &n : plot->seriesNames())
            plot->removeSeries(n);
        for (qsizetype i = 0; i < w.names.size(); ++i) {
            plot->addSeries(w.names[i], SeriesStyle::Line, w.looks[std::size_t(i)].first);
            plot->setSeriesPenStyle(w.names[i], w.looks[std::size_t(i)].second);
        }
    }
    int assemblies = 0;
    for (const Curve &c : curves) {
        for (const LearningCurveRun *run : {primary, compare}) {
            if (!run)
                continue;
            assemblies = std::max(assemblies, run->points.empty() ? 0 : run->points.back().index + 1);
            if (c.plot == m_success) {
                // The cumulative rate in one pass.
                const std::vector<double> rate = run->cumulativeSuccessRate();
                QList<QPointF> pts;
                pts.reserve(qsizetype(rate.size()));
                for (std::size_t i = 0; i < rate.size(); ++i)
                    pts.append(QPointF(run->points[i].index + 1, 100.0 * rate[i]));
                c.plot->setSeriesData(seriesName(c, *run), pts);
            } else {
                c.plot->setSeriesData(seriesName(c, *run), curve(*run, c.extract));
            }
        }
    }
    for (PlotWidget *p : {m_moves, m_cycle, m_experience})
        if (!p->seriesNames().isEmpty())
            p->fitRangesToData();
    // One assembly axis on every plot, ending where the longest run does (a margin would make
    // some plots run on to 25 beside others stopping at 20).
    if (assemblies > 0)
        for (PlotWidget *p : {m_moves, m_cycle, m_indices, m_success, m_experience})
            p->setNiceXRange(0.0, assemblies);
    showSummary();
    Q_EMIT curvesUpdated();
}

void LearningCurvesPanel::showSummary()
{
    QString html;
    for (const LearningCurveRun *run : {primaryRun(), comparisonRun()}) {
        if (!run)
            continue;
        const auto t = run->totals();
        html += QStringLiteral("<p><b>%1</b><br>").arg(run->label().toHtmlEscaped());
        html += tr("success %1 % (%2 of %3)")
                    .arg(number(t.successRate ? std::optional<double>(100.0 * *t.successRate) : std::nullopt,
                                1))
                    .arg(t.successes)
                    .arg(t.assemblies);
        html += QStringLiteral("<br>")
            + tr("GI_S %1 (from assembly %2 on) · GI_L %3")
                  .arg(number(t.giS, 3))
                  .arg(m_excludeFirst + 1)
                  .arg(number(t.giL, 3));
        // The ranges the means cover, said outright: on a run of 20 the "last 20" are all of them.
        const int n = t.assemblies;
        const int first = std::min(10, n);
        const int lastFrom = n - std::min(20, n) + 1;
        html += QStringLiteral("<br>")
            + tr("mean moves: assemblies 1–%1: %2 · assemblies %3–%4: %5")
                  .arg(first)
                  .arg(number(t.meanMovesFirst10, 1))
                  .arg(lastFrom)
                  .arg(n)
                  .arg(number(t.meanMovesLast20, 1));
        // ExperienceBase::stateCount(): the states an example continues from, not every state
        // ever visited (the Database page's experience_states rows).
        html += QStringLiteral("<br>")
            + tr("mean cycle time %1 s · %2 states with a stored example")
                  .arg(number(t.meanCycleTimeS, 2))
                  .arg(t.experienceStates);
        html += QStringLiteral("</p>");
    }
    m_summary->setText(html.isEmpty() ? tr("No run to show.") : html);
}

Expected<void> LearningCurvesPanel::loadComparisonCsv(const QString &path)
{
    auto runs = LearningCurveCsv::read(path);
    if (!runs) {
        setStatus(tr("Cannot load %1: %2").arg(QFileInfo(path).fileName(), runs.error().toString()), true);
        return runs.error();
    }
    const int first = int(m_csv.size());
    for (auto &r : *runs)
        m_csv.push_back(std::move(r));
    rebuildSelectors();
    if (!primaryRun())
        m_primary->setCurrentIndex(m_primary->findData(QStringLiteral("csv:%1").arg(first)));
    selectComparison(QStringLiteral("csv:%1").arg(first));
    setStatus(tr("Loaded %n run(s) from %1.", nullptr, int(runs->size())).arg(QFileInfo(path).fileName()));
    return {};
}

Expected<void> LearningCurvesPanel::exportCsv(const QString &path) const
{
    std::vector<LearningCurveRun> runs;
    for (const LearningCurveRun *run : {primaryRun(), comparisonRun()})
        if (run && (runs.empty() || run != primaryRun()))
            runs.push_back(*run);
    if (runs.empty())
        return makeError(QStringLiteral("there is no run to export"), path);
    return LearningCurveCsv::write(path, runs);
}

Expected<QStringList> LearningCurvesPanel::exportImages(const QString &basePath)
{
    const QFileInfo info(basePath);
    const QString suffix = info.suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg"))
        return makeError(QStringLiteral("choose a .png or .svg file name (got '%1')").arg(info.fileName()),
                         basePath);
    const QString stem = info.path() + QLatin1Char('/') + info.completeBaseName();
    const std::pair<PlotWidget *, const char *> targets[] = {{m_moves, "moves"},
                                                             {m_cycle, "cycle-time"},
                                                             {m_indices, "grading-indices"},
                                                             {m_success, "success-rate"},
                                                             {m_experience, "experience"}};
    QStringList written;
    for (const auto &[plot, name] : targets) {
        const QString file = QStringLiteral("%1-%2.%3").arg(stem, QString::fromLatin1(name), suffix);
        const auto ok = suffix == QLatin1String("png") ? plot->exportPng(file) : plot->exportSvg(file);
        if (!ok)
            return ok.error();
        written << file;
    }
    return written;
}

void LearningCurvesPanel::chooseCsvToLoad()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Compare with learning curves"), QString(),
                                                      tr("CSV (*.csv)"));
    if (!path.isEmpty())
        (void)loadComparisonCsv(path);
}

void LearningCurvesPanel::chooseCsvToExport()
{
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export learning curves"), QStringLiteral("learning-curves.csv"), tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    const auto ok = exportCsv(path);
    setStatus(ok ? tr("Wrote %1.").arg(path) : tr("Cannot export: %1").arg(ok.error().toString()), !ok);
}

void LearningCurvesPanel::chooseImagesToExport()
{
    const QString path
        = QFileDialog::getSaveFileName(this, tr("Export the plots"), QStringLiteral("learning-curves.png"),
                                       tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    const auto files = exportImages(path);
    setStatus(files ? tr("Wrote %1.").arg(files->join(QStringLiteral(", ")))
                    : tr("Cannot export: %1").arg(files.error().toString()),
              !files);
}

void LearningCurvesPanel::prepareScreenshot()
{
    (void)refresh();
    auto *cell = m_context.cell;
    const auto run = [&](const QString &strategy) {
        core::session::BatchRequest r;
        r.assemblies = kScreenshotAssemblies;
        r.strategy = strategy;
        const auto outcome = ProductionBatchRunner::runAndWait(*cell, r, m_session, kScreenshotTimeoutMs);
        if (!outcome.finished)
            Q_EMIT statusMessage(tr("Screenshot batch did not finish: %1").arg(outcome.reason));
        (void)refresh();
    };
    if (cell && newestStoredKey(QStringLiteral("learned"), true).isEmpty())
        run(QStringLiteral("learned"));
    if (cell && newestStoredKey(QStringLiteral("learned"), false).isEmpty())
        run(QStringLiteral("fixed"));
    // Learned against the fixed rule, when both are stored.
    if (const QString learned = newestStoredKey(QStringLiteral("learned"), true); !learned.isEmpty())
        selectPrimary(learned);
    if (const QString other = newestStoredKey(QStringLiteral("learned"), false); !other.isEmpty())
        selectComparison(other);
    redraw();
}

} // namespace sc::ui
