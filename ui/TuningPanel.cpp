#include "ui/TuningPanel.h"

#include "calibration/Wrench.h"
#include "core/access/AccessControl.h"
#include "core/access/AccountStore.h"
#include "core/access/Permission.h"
#include "core/assembly/Campaign.h"
#include "core/learning/TuningProfileJson.h"
#include "core/learning/TuningProfileValidator.h"
#include "core/profiles/EdgeProposer.h"
#include "core/profiles/NoiseFloor.h"
#include "core/profiles/ProfileDiff.h"
#include "core/profiles/RecordedAssemblies.h"
#include "core/profiles/Replay.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"
#include "ui/LockedReasonLabel.h"
#include "ui/TuningHistograms.h"
#include "ui/TuningProfileForm.h"
#include "ui/TuningSampleRecorder.h"
#include "ui/plots/PlotWidget.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

namespace sc::ui {

namespace {

using calibration::Expected;
using calibration::makeError;
using core::learning::TuningProfile;
using core::profiles::ReplayResult;
namespace profiles = core::profiles;

constexpr double kMinFontPoints = 10.0;
constexpr int kFormSlackPx = 4; ///< the style may draw the form a little wider once shown
// Of the height beside the form: the histograms, the result tabs below them.
constexpr int kHistogramShare = 7;
constexpr int kResultsShare = 3;
// The tab frame is margin enough round a tab's contents; the height goes to the histograms.
constexpr QMargins kTabMargins(4, 4, 4, 4);

QString optional(const std::optional<double> &v)
{
    return v ? QString::number(*v, 'f', 3) : QStringLiteral("—");
}

calibration::Error cancelledError()
{
    return makeError(QString::fromLatin1(core::assembly::Campaign::kCancelledMessage));
}

/// A connection of the worker's own: the GUI thread's connection must not cross threads.
Expected<std::unique_ptr<core::storage::Database>> openForWorker(const QString &path)
{
    core::storage::Database::Options o;
    o.create = false;
    return core::storage::Database::open(path, o);
}

} // namespace

TuningPanel::TuningPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
{
    setObjectName(panelId());
    m_job = new BackgroundJob(this);
    m_job->setObjectName(QStringLiteral("tuning-job"));
    QFont f = font();
    if (f.pointSizeF() < kMinFontPoints) {
        f.setPointSizeF(kMinFontPoints);
        setFont(f);
    }
    if (m_context.access) {
        m_session = m_context.access->session();
    } else if (m_context.database) {
        auto startup = core::access::AccountStore(*m_context.database).startupSession();
        m_session = startup ? startup.value() : core::access::Session::anonymousOperator();
    } else {
        m_session = core::access::Session::accessControlDisabled();
    }
    buildUi();
    refreshStored();
    loadProfile(m_active.profile);
    updateAccess();
}

TuningPanel::~TuningPanel()
{
    // Cancels a replay, proposal or what-if and waits for it with a bound; its result is dropped.
    m_job->stop();
}

bool TuningPanel::busy() const
{
    return m_job->busy();
}

void TuningPanel::buildUi()
{
    m_selector = new QComboBox(this);
    m_selector->setObjectName(QStringLiteral("profileSelector"));
    m_selector->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_selector->setMinimumContentsLength(24);
    connect(m_selector, &QComboBox::activated, this, &TuningPanel::selectStored);

    auto button = [this](const QString &name, const QString &text, const QString &tip) {
        auto *b = new QPushButton(text, this);
        b->setObjectName(name);
        b->setToolTip(tip);
        return b;
    };
    auto *loadFile
        = button(QStringLiteral("loadFileButton"), tr("Open file…"), tr("Read a profile JSON file"));
    auto *saveFile = button(QStringLiteral("saveFileButton"), tr("Export…"),
                            tr("Write the edited profile to a JSON file"));
    m_saveVersion = button(QStringLiteral("saveVersionButton"), tr("Save as new version"),
                           tr("Store the edited profile as the next version of its name (engineer)"));
    m_activate
        = button(QStringLiteral("activateButton"), tr("Activate"),
                 tr("Make the stored version chosen on the left the cell's active profile (engineer)"));
    m_diffButton = button(QStringLiteral("diffButton"), tr("Diff vs active"),
                          tr("Show the fields the edited profile changes against the active one"));
    m_replayButton = button(
        QStringLiteral("replayButton"), tr("Replay"),
        tr("Re-discretise the recorded assemblies with the edited profile (the robot does not move)"));
    m_proposeButton
        = button(QStringLiteral("proposeButton"), tr("Propose edges"),
                 tr("Propose region edges from the recorded readings and the sensor's noise floor"));
    m_proposeK = new QDoubleSpinBox(this);
    m_proposeK->setObjectName(QStringLiteral("proposeK"));
    m_proposeK->setRange(1.0, 100.0);
    m_proposeK->setDecimals(1);
    m_proposeK->setValue(3.0);
    m_proposeK->setPrefix(tr("k = "));
    m_proposeK->setSuffix(tr(" σ"));
    m_proposeK->setToolTip(tr("No two proposed edges closer than k noise standard deviations"));
    connect(loadFile, &QPushButton::clicked, this, &TuningPanel::chooseFileToLoad);
    connect(saveFile, &QPushButton::clicked, this, &TuningPanel::chooseFileToSave);
    connect(m_saveVersion, &QPushButton::clicked, this, [this] {
        if (auto ok = saveNewVersion(); !ok)
            showError(ok.error().toString());
    });
    connect(m_activate, &QPushButton::clicked, this, [this] {
        if (auto ok = activateSelected(); !ok)
            showError(ok.error().toString());
    });
    connect(m_diffButton, &QPushButton::clicked, this, &TuningPanel::showDiff);
    connect(m_replayButton, &QPushButton::clicked, this, &TuningPanel::startReplay);
    connect(m_proposeButton, &QPushButton::clicked, this, &TuningPanel::startProposal);

    // Two rows of commands: the profile and what is stored of it, then what is computed from it
    // (one row was wider than a 1280 px window).
    auto *top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Profile:"), this));
    top->addWidget(m_selector);
    top->addWidget(loadFile);
    top->addWidget(saveFile);
    top->addSpacing(12);
    top->addWidget(m_saveVersion);
    top->addWidget(m_activate);
    top->addStretch(1);
    auto *tools = new QHBoxLayout;
    tools->addWidget(m_replayButton);
    tools->addWidget(m_proposeButton);
    tools->addWidget(m_proposeK);
    tools->addWidget(m_diffButton);
    tools->addSpacing(12);

    m_activeLabel = new QLabel(this);
    m_activeLabel->setObjectName(QStringLiteral("activeLabel"));
    m_accessLabel = new QLabel(this);
    m_accessLabel->setObjectName(QStringLiteral("accessLabel"));
    m_accessLabel->setWordWrap(true);
    m_errorLabel = new QLabel(this);
    m_errorLabel->setObjectName(QStringLiteral("tuningErrorLabel"));
    m_errorLabel->setWordWrap(true);
    m_errorLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_errorLabel->setStyleSheet(QStringLiteral("QLabel { color: #b00000; font-weight: bold; }"));
    m_errorLabel->hide();
    // What the session may do goes beside the tools, where the row has room for it in two lines:
    // in a third of the width it took three lines of height from the histograms.
    tools->addWidget(m_accessLabel, 1);
    auto *status = new QHBoxLayout;
    status->addWidget(m_activeLabel);
    status->addStretch(1);

    m_form = new TuningProfileForm(this);
    connect(m_form, &TuningProfileForm::edited, this, &TuningPanel::onEdited);
    auto *scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("formScroll"));
    scroll->setWidget(m_form);
    scroll->setWidgetResizable(true);
    // As wide as the form: the edge grid's level 5 column is not to hide behind a horizontal
    // scroll bar. Only the height scrolls.
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    const int formWidth = m_form->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width()
        + 2 * scroll->frameWidth() + kFormSlackPx;
    scroll->setMinimumWidth(formWidth);

    m_histograms = new TuningHistograms(this);

    m_validationSummary = new QLabel(this);
    m_validationSummary->setObjectName(QStringLiteral("validationSummary"));
    m_validationList = new QListWidget(this);
    m_validationList->setObjectName(QStringLiteral("validationList"));
    auto *validation = new QWidget(this);
    auto *vl = new QVBoxLayout(validation);
    vl->setContentsMargins(kTabMargins);
    vl->addWidget(m_validationSummary);
    vl->addWidget(m_validationList);

    m_replaySummary = new QLabel(tr("Press Replay to re-discretise the recorded assemblies."), this);
    m_replaySummary->setObjectName(QStringLiteral("replaySummary"));
    m_replaySummary->setWordWrap(true);
    m_replayTable = new QTableWidget(0, 3, this);
    m_replayTable->setObjectName(QStringLiteral("replayTable"));
    m_replayTable->setHorizontalHeaderLabels({tr("Figure"), tr("Edited"), tr("Active")});
    m_replayTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_replayTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto *replay = new QWidget(this);
    auto *rl = new QVBoxLayout(replay);
    rl->setContentsMargins(kTabMargins);
    rl->addWidget(m_replaySummary);
    rl->addWidget(m_replayTable);

    m_reasoning = new QPlainTextEdit(this);
    m_reasoning->setObjectName(QStringLiteral("reasoningText"));
    m_reasoning->setReadOnly(true);
    m_reasoning->setPlaceholderText(tr("Propose edges to see how they were chosen."));

    m_diffSummary = new QLabel(this);
    m_diffSummary->setObjectName(QStringLiteral("diffSummary"));
    m_diffTable = new QTableWidget(0, 3, this);
    m_diffTable->setObjectName(QStringLiteral("diffTable"));
    m_diffTable->setHorizontalHeaderLabels({tr("Field"), tr("Active"), tr("Edited")});
    m_diffTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_diffTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto *diff = new QWidget(this);
    auto *dl = new QVBoxLayout(diff);
    dl->setContentsMargins(kTabMargins);
    dl->addWidget(m_diffSummary);
    dl->addWidget(m_diffTable);

    m_whatIfButton
        = button(QStringLiteral("whatIfButton"), tr("Run what-if"),
                 tr("Simulate learning with the edited and with the active profile on the same parts"));
    connect(m_whatIfButton, &QPushButton::clicked, this, &TuningPanel::startWhatIf);
    m_whatIfAssemblies = new QSpinBox(this);
    m_whatIfAssemblies->setObjectName(QStringLiteral("whatIfAssemblies"));
    m_whatIfAssemblies->setRange(1, 1000);
    m_whatIfAssemblies->setValue(20);
    m_whatIfAssemblies->setSuffix(tr(" assemblies"));
    m_whatIfSeed = new QSpinBox(this);
    m_whatIfSeed->setObjectName(QStringLiteral("whatIfSeed"));
    m_whatIfSeed->setRange(0, 1000000);
    m_whatIfSeed->setValue(1);
    m_whatIfSeed->setPrefix(tr("seed "));
    m_whatIfSummary
        = new QLabel(tr("Compare learning curves on the same simulated parts (nothing is stored)."), this);
    m_whatIfSummary->setObjectName(QStringLiteral("whatIfSummary"));
    m_whatIfSummary->setWordWrap(true);
    m_whatIfPlot = new plots::PlotWidget(QStringLiteral("whatIfPlot"), this);
    m_whatIfPlot->setTitle(tr("Learning curves (§7.3.10)"));
    m_whatIfPlot->setAxisTitles(plots::PlotWidget::axisTitle(tr("assembly"), QStringLiteral("#")),
                                plots::PlotWidget::axisTitle(tr("moves"), QStringLiteral("count")));
    m_whatIfPlot->addSeries(tr("Edited profile"), plots::SeriesStyle::Line);
    m_whatIfPlot->addSeries(tr("Active profile"), plots::SeriesStyle::Line);
    auto *whatIf = new QWidget(this);
    auto *wl = new QVBoxLayout(whatIf);
    wl->setContentsMargins(kTabMargins);
    auto *wr = new QHBoxLayout;
    wr->addWidget(m_whatIfButton);
    wr->addWidget(m_whatIfAssemblies);
    wr->addWidget(m_whatIfSeed);
    wr->addStretch(1);
    wl->addLayout(wr);
    wl->addWidget(m_whatIfSummary);
    wl->addWidget(m_whatIfPlot, 1);

    m_results = new QTabWidget(this);
    m_results->setObjectName(QStringLiteral("resultTabs"));
    m_results->addTab(validation, tr("Validation"));
    m_results->addTab(replay, tr("Replay"));
    m_results->addTab(m_reasoning, tr("Proposal"));
    m_results->addTab(diff, tr("Diff"));
    m_results->addTab(whatIf, tr("What-if"));

    // The histograms are what the edges are tuned against: most of the height is theirs. The
    // results show their summary and first rows, and scroll.
    auto *right = new QSplitter(Qt::Vertical, this);
    right->setObjectName(QStringLiteral("histogramSplitter"));
    right->addWidget(m_histograms);
    right->addWidget(m_results);
    right->setStretchFactor(0, kHistogramShare);
    right->setStretchFactor(1, kResultsShare);
    right->setSizes({kHistogramShare * 100, kResultsShare * 100});
    auto *split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(scroll);
    split->addWidget(right);
    // The form keeps its width; the histograms take what is left.
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({formWidth, 3 * formWidth});

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(tools);
    layout->addLayout(status);
    layout->addWidget(m_errorLabel);
    layout->addWidget(split, 1);
}

void TuningPanel::showEvent(QShowEvent *event)
{
    Panel::showEvent(event);
    // The readings are drawn as soon as the panel is first seen.
    if (!m_shownOnce && m_context.database) {
        m_shownOnce = true;
        startReplay();
    }
}

void TuningPanel::refreshStored()
{
    m_selector->clear();
    m_selector->addItem(tr("thesis-default (built in)"));
    if (!m_context.database) {
        m_activeLabel->setText(tr("No database: profiles cannot be stored"));
        m_active = profiles::StoredProfile {};
        m_active.info.builtIn = true;
        m_active.info.name = m_active.profile.name;
        return;
    }
    profiles::ProfileStore store(*m_context.database);
    auto list = store.list();
    auto active = store.active();
    if (!list || !active) {
        showError((!list ? list.error() : active.error()).toString());
        return;
    }
    m_active = std::move(active).value();
    int current = 0;
    for (const auto &i : *list) {
        m_selector->addItem(
            QStringLiteral("%1 v%2%3").arg(i.name).arg(i.version).arg(i.active ? tr(" (active)") : QString()),
            QVariantList {i.name, i.version});
        if (i.active)
            current = m_selector->count() - 1;
    }
    m_selector->setCurrentIndex(current);
    m_activeLabel->setText(
        m_active.info.builtIn
            ? tr("Active: %1 (built in; no stored profile is active)").arg(m_active.info.name)
            : tr("Active: %1 version %2").arg(m_active.info.name).arg(m_active.info.version));
}

void TuningPanel::selectStored(int index)
{
    const QVariantList stored = m_selector->itemData(index).toList();
    if (stored.size() != 2) {
        loadProfile(TuningProfile {});
        return;
    }
    profiles::ProfileStore store(*m_context.database);
    auto profile = store.get(stored[0].toString(), stored[1].toInt());
    if (!profile) {
        showError(profile.error().toString());
        return;
    }
    loadProfile(profile->profile);
}

void TuningPanel::loadProfile(const TuningProfile &profile)
{
    m_loaded = profile;
    m_form->setProfile(profile);
    m_histograms->setEdges(profile.edges);
    onEdited();
}

QStringList TuningPanel::validationMessages() const
{
    QStringList out;
    for (const auto &e : core::learning::TuningProfileValidator::validate(m_form->profile()))
        out << QStringLiteral("%1: %2").arg(e.field, e.message);
    return out;
}

void TuningPanel::onEdited()
{
    const TuningProfile p = m_form->profile();
    const auto problems = core::learning::TuningProfileValidator::validate(p);
    m_form->markProblems(problems);
    m_validationList->clear();
    for (const auto &e : problems)
        m_validationList->addItem(QStringLiteral("%1: %2").arg(e.field, e.message));
    m_validationSummary->setText(problems.empty()
                                     ? tr("The profile is valid.")
                                     : tr("%n problem(s): the profile cannot be saved until they are fixed.",
                                          "", static_cast<int>(problems.size())));
    m_validationSummary->setStyleSheet(problems.empty() ? QString()
                                                        : QStringLiteral("QLabel { color: #b00000; }"));
    if (!problems.empty())
        m_results->setCurrentIndex(0);
    m_histograms->setEdges(p.edges);
    updateAccess();
}

void TuningPanel::setSession(const core::access::Session &session)
{
    m_session = session;
    updateAccess();
}

void TuningPanel::updateAccess()
{
    const bool db = m_context.database != nullptr;
    const bool canEdit = m_session.allows(core::access::Permission::EditProfile);
    const bool canActivate = m_session.allows(core::access::Permission::ActivateProfile);
    const bool valid = core::learning::TuningProfileValidator::validate(m_form->profile()).empty();
    const QVariantList selected = m_selector->itemData(m_selector->currentIndex()).toList();
    const bool stored = selected.size() == 2;
    const bool isActive = stored && !m_active.info.builtIn && selected[0].toString() == m_active.info.name
        && selected[1].toInt() == m_active.info.version;
    // Activate makes the stored version active, not what the form shows: with edits it would
    // activate something else than what is on screen.
    const bool edited = !profiles::ProfileDiff::compute(m_loaded, m_form->profile()).empty();
    QString notActivatable;
    if (!stored)
        notActivatable = tr("Activate: the built-in profile is shown; save it as a version first.");
    else if (edited)
        notActivatable = tr("Activate: the form has unsaved changes; save them as a new version first.");
    else if (isActive)
        notActivatable = tr("Activate: the version shown is the active one already.");
    m_saveVersion->setEnabled(db && canEdit && valid);
    m_activate->setEnabled(db && canActivate && notActivatable.isEmpty());
    m_activate->setToolTip(notActivatable.isEmpty() || !canActivate
                               ? tr("Make the stored version chosen on the left the cell's active profile "
                                    "(engineer)")
                               : notActivatable);
    m_replayButton->setEnabled(db);
    m_proposeButton->setEnabled(db);
    if (!db)
        m_accessLabel->setText(tr("No database: replay, saving and activation are off."));
    else if (!canEdit || !canActivate)
        // The wording every panel uses for a locked control (LockedReasonLabel).
        m_accessLabel->setText(LockedReasonLabel::reason(canEdit ? core::access::Permission::ActivateProfile
                                                                 : core::access::Permission::EditProfile,
                                                         m_session));
    else
        m_accessLabel->setText(tr("%1: may save and activate profiles.").arg(m_session.describe())
                               + (notActivatable.isEmpty() ? QString() : QLatin1Char(' ') + notActivatable));
}

void TuningPanel::showError(const QString &message)
{
    m_errorLabel->setText(message);
    m_errorLabel->setVisible(!message.isEmpty());
    if (!message.isEmpty())
        Q_EMIT statusMessage(message);
}

Expected<profiles::StoredProfileInfo> TuningPanel::saveNewVersion()
{
    if (!m_context.database)
        return makeError(tr("no database is open"));
    profiles::ProfileStore store(*m_context.database);
    auto info = store.save(m_form->profile(), m_session);
    if (!info)
        return info.error();
    showError({});
    refreshStored();
    for (int i = 0; i < m_selector->count(); ++i) {
        const QVariantList d = m_selector->itemData(i).toList();
        if (d.size() == 2 && d[0].toString() == info->name && d[1].toInt() == info->version)
            m_selector->setCurrentIndex(i);
    }
    TuningProfile saved = m_form->profile();
    saved.version = info->version;
    m_loaded = saved;
    m_form->setProfile(saved);
    updateAccess();
    Q_EMIT statusMessage(tr("Stored profile %1 version %2").arg(info->name).arg(info->version));
    return info;
}

Expected<profiles::StoredProfileInfo> TuningPanel::activateSelected()
{
    if (!m_context.database)
        return makeError(tr("no database is open"));
    const QVariantList d = m_selector->itemData(m_selector->currentIndex()).toList();
    if (d.size() != 2)
        return makeError(tr("choose a stored profile version to activate (save the edited one first)"));
    profiles::ProfileStore store(*m_context.database);
    auto info = store.activate(d[0].toString(), d[1].toInt(), m_session);
    if (!info)
        return info.error();
    showError({});
    refreshStored();
    updateAccess();
    // The cell runs with it from its next batch (the worker refuses a change while one runs).
    if (m_context.cell)
        m_context.cell->setProfile(m_active.profile);
    Q_EMIT profileActivated(m_active.profile);
    Q_EMIT statusMessage(tr("Active profile: %1 version %2").arg(info->name).arg(info->version));
    return info;
}

void TuningPanel::showDiff()
{
    const auto changes = profiles::ProfileDiff::compute(m_active.profile, m_form->profile());
    m_diffTable->setRowCount(static_cast<int>(changes.size()));
    for (int r = 0; r < static_cast<int>(changes.size()); ++r) {
        const auto &c = changes[static_cast<std::size_t>(r)];
        m_diffTable->setItem(r, 0, new QTableWidgetItem(c.field));
        m_diffTable->setItem(r, 1, new QTableWidgetItem(profiles::FieldChange::text(c.before)));
        m_diffTable->setItem(r, 2, new QTableWidgetItem(profiles::FieldChange::text(c.after)));
    }
    m_diffSummary->setText(
        changes.empty()
            ? tr("No differences from the active profile (%1 v%2).")
                  .arg(m_active.info.name)
                  .arg(m_active.info.version)
            : tr("%n field(s) differ from the active profile", "", static_cast<int>(changes.size()))
                + QStringLiteral(" (%1 v%2).").arg(m_active.info.name).arg(m_active.info.version));
    m_results->setCurrentIndex(3);
}

template<typename Result>
void TuningPanel::runInBackground(std::function<Result(const core::device::CancelToken &)> work,
                                  std::function<void(const Result &)> done)
{
    const bool started = m_job->start<Result>(std::move(work), [this, done = std::move(done)](Result result) {
        done(result);
        m_replayButton->setEnabled(m_context.database != nullptr);
        m_proposeButton->setEnabled(m_context.database != nullptr);
        m_whatIfButton->setEnabled(true);
    });
    if (!started)
        return;
    m_replayButton->setEnabled(false);
    m_proposeButton->setEnabled(false);
    m_whatIfButton->setEnabled(false);
}

void TuningPanel::startReplay()
{
    if (!m_context.database || busy())
        return;
    const QString path = m_context.database->path();
    const TuningProfile candidate = m_form->profile();
    const TuningProfile active = m_active.profile;
    m_replaySummary->setText(tr("Replaying the recorded assemblies…"));
    runInBackground<Expected<ReplayPair>>(
        [path, candidate, active](const core::device::CancelToken &cancel) -> Expected<ReplayPair> {
            auto db = openForWorker(path);
            if (!db)
                return db.error();
            auto assemblies = profiles::RecordedAssemblies::load(**db);
            if (!assemblies)
                return assemblies.error();
            // Between the steps: each is one pass over the recording, with no stop of its own.
            if (cancel.isCancelled())
                return cancelledError();
            ReplayResult c = profiles::Replay::run(*assemblies, candidate);
            if (cancel.isCancelled())
                return cancelledError();
            return ReplayPair {std::move(c), profiles::Replay::run(*assemblies, active)};
        },
        [this](const Expected<ReplayPair> &result) {
            if (!result) {
                showError(result.error().toString());
                Q_EMIT replayFinished(false);
                return;
            }
            applyReplay(*result);
            Q_EMIT replayFinished(true);
        });
}

void TuningPanel::applyReplay(const ReplayPair &pair)
{
    const ReplayResult &c = pair.candidate;
    const ReplayResult &a = pair.active;
    m_replay = c;
    m_histograms->setReadings(c.readings);
    QList<std::tuple<QString, QString, QString>> rows {
        {tr("Assemblies"), QString::number(c.assemblies), QString::number(a.assemblies)},
        {tr("Moves"), QString::number(c.moves), QString::number(a.moves)},
        {tr("Distinct states visited"), QString::number(c.distinctStates), QString::number(a.distinctStates)},
        {tr("GI_L (best 0, §7.3.2)"), optional(c.giL), optional(a.giL)},
        {tr("Moves beyond a threshold"), QString::number(c.thresholdCrossings),
         QString::number(a.thresholdCrossings)},
        {tr("… Fx / Fy / Fz"),
         QStringLiteral("%1 / %2 / %3")
             .arg(c.thresholdCrossingsPerAxis[0])
             .arg(c.thresholdCrossingsPerAxis[1])
             .arg(c.thresholdCrossingsPerAxis[2]),
         QStringLiteral("%1 / %2 / %3")
             .arg(a.thresholdCrossingsPerAxis[0])
             .arg(a.thresholdCrossingsPerAxis[1])
             .arg(a.thresholdCrossingsPerAxis[2])},
        {tr("States differing from the record"), QString::number(c.statesChanged),
         QString::number(a.statesChanged)},
    };
    // Per-axis level histograms: moves per signed level −5 … +5 (§7.3.4).
    const auto levels = [](const ReplayResult &r, std::size_t axis) {
        QStringList counts;
        for (int n : r.levelHistogram[axis])
            counts << QString::number(n);
        return counts.join(QLatin1Char(' '));
    };
    for (std::size_t axis = 0; axis < core::learning::kAxes; ++axis)
        rows.append({tr("%1 levels −5 … +5").arg(QString::fromLatin1(calibration::Wrench::kAxisNames[axis])),
                     levels(c, axis), levels(a, axis)});
    m_replayTable->setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const auto &[what, cand, act] = rows[r];
        m_replayTable->setItem(r, 0, new QTableWidgetItem(what));
        m_replayTable->setItem(r, 1, new QTableWidgetItem(cand));
        m_replayTable->setItem(r, 2, new QTableWidgetItem(act));
    }
    m_replaySummary->setText(
        c.moves == 0 ? tr("No recorded assemblies yet: run assemblies (or `splinecell-cli learn`) first.")
                     : tr("%1 moves of %2 assemblies replayed with the edited profile: %3 distinct states "
                          "visited (active profile: %4, as recorded: %5). Replay only: the robot was not "
                          "moved.")
                           .arg(c.moves)
                           .arg(c.assemblies)
                           .arg(c.distinctStates)
                           .arg(a.distinctStates)
                           .arg(c.recordedDistinctStates));
    m_results->setCurrentIndex(1);
}

void TuningPanel::startProposal()
{
    if (!m_context.database || busy())
        return;
    const QString path = m_context.database->path();
    const TuningProfile base = m_form->profile();
    profiles::EdgeProposer::Options options;
    options.k = m_proposeK->value();
    m_reasoning->setPlainText(tr("Proposing edges from the recorded readings…"));
    using Proposal = Expected<profiles::EdgeProposal>;
    runInBackground<Proposal>(
        [path, base, options](const core::device::CancelToken &cancel) -> Proposal {
            auto db = openForWorker(path);
            if (!db)
                return db.error();
            auto recorded = profiles::Replay::run(**db, base);
            if (!recorded)
                return recorded.error();
            if (cancel.isCancelled())
                return cancelledError();
            if (recorded->moves == 0)
                return makeError(QStringLiteral("has no recorded moves to propose edges from"), path);
            auto sigma = profiles::NoiseFloor::thesisSensor();
            if (!sigma)
                return sigma.error();
            return profiles::EdgeProposer::propose(recorded->readings, *sigma, base, options);
        },
        [this](const Proposal &result) {
            if (!result) {
                const QString why = result.error().toString();
                m_reasoning->setPlainText(why);
                showError(why);
                Q_EMIT proposalFinished(false);
                return;
            }
            applyProposal(*result);
            Q_EMIT proposalFinished(true);
        });
}

void TuningPanel::applyProposal(const profiles::EdgeProposal &proposal)
{
    QStringList lines;
    lines << tr("Proposed region edges (k = %1 σ). They are now in the editor: accept them by saving, or "
                "edit them.")
                 .arg(proposal.k);
    for (const QStringList &axis : proposal.reasoning) {
        lines << QString();
        lines << axis;
    }
    m_form->setEdges(proposal.profile.edges);
    m_reasoning->setPlainText(lines.join(QLatin1Char('\n')));
    m_results->setCurrentIndex(2);
}

void TuningPanel::startWhatIf()
{
    if (busy())
        return;
    const TuningProfile candidate = m_form->profile();
    if (const auto problems = core::learning::TuningProfileValidator::validate(candidate);
        !problems.empty()) {
        m_whatIfSummary->setText(
            tr("Fix the profile first: %1: %2").arg(problems.front().field, problems.front().message));
        m_results->setCurrentIndex(4);
        Q_EMIT whatIfFinished(false);
        return;
    }
    const TuningProfile active = m_active.profile;
    const int n = m_whatIfAssemblies->value();
    const auto seed = static_cast<std::uint64_t>(m_whatIfSeed->value());
    m_whatIfSummary->setText(tr("Simulating %1 assemblies with each profile…").arg(n));
    m_results->setCurrentIndex(4);
    using Outcome = Expected<profiles::WhatIfResult>;
    runInBackground<Outcome>(
        [candidate, active, n, seed](const core::device::CancelToken &cancel) {
            return profiles::WhatIf::run(candidate, active, n, seed, {}, &cancel);
        },
        [this](const Outcome &result) {
            if (!result) {
                m_whatIfSummary->setText(result.error().toString());
                Q_EMIT whatIfFinished(false);
                return;
            }
            applyWhatIf(*result);
            Q_EMIT whatIfFinished(true);
        });
}

void TuningPanel::applyWhatIf(const profiles::WhatIfResult &result)
{
    m_whatIf = result;
    const auto points = [](const profiles::WhatIfCurve &c) {
        QList<QPointF> out;
        for (std::size_t i = 0; i < c.moves.size(); ++i)
            out << QPointF(static_cast<double>(i + 1), c.moves[i]);
        return out;
    };
    m_whatIfPlot->setSeriesData(tr("Edited profile"), points(result.candidate));
    m_whatIfPlot->setSeriesData(tr("Active profile"), points(result.active));
    m_whatIfPlot->fitRangesToData();
    const auto describe = [](const profiles::WhatIfCurve &c) {
        return tr("%1 v%2: %3 % succeeded, %4 moves (first 10) → %5 (last 20)")
            .arg(c.profileName)
            .arg(c.profileVersion)
            .arg(100.0 * c.summary.successRate, 0, 'f', 0)
            .arg(c.summary.meanMovesFirst10, 0, 'f', 1)
            .arg(c.summary.meanMovesLast20, 0, 'f', 1);
    };
    m_whatIfSummary->setText(tr("%1 assemblies each, seed %2. Edited: %3. Active: %4.")
                                 .arg(result.assemblies)
                                 .arg(result.seed)
                                 .arg(describe(result.candidate), describe(result.active)));
    m_results->setCurrentIndex(4);
}

void TuningPanel::chooseFileToLoad()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open tuning profile"), QString(),
                                                      tr("Tuning profiles (*.json)"));
    if (path.isEmpty())
        return;
    auto p = core::learning::TuningProfileJson::read(path);
    if (!p) {
        showError(p.error().toString());
        return;
    }
    showError({});
    loadProfile(*p);
}

void TuningPanel::chooseFileToSave()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export tuning profile"),
                                                      m_form->profile().name + QStringLiteral(".json"),
                                                      tr("Tuning profiles (*.json)"));
    if (path.isEmpty())
        return;
    if (auto ok = core::learning::TuningProfileJson::write(path, m_form->profile()); !ok)
        showError(ok.error().toString());
}

void TuningPanel::prepareScreenshot()
{
    if (!m_context.database)
        return;
    auto count = profiles::RecordedAssemblies::count(*m_context.database);
    constexpr int kScreenshotAssemblies = 20;
    if (count && *count < kScreenshotAssemblies) {
        // Real data: simulated assemblies with the active profile, stored as `learn` stores them.
        core::assembly::CampaignOptions options;
        options.assemblies = kScreenshotAssemblies - static_cast<int>(*count);
        options.seed = 1;
        options.profile = m_active.profile;
        if (auto run = core::assembly::Campaign::run(options, m_context.database); !run) {
            // Should the simulation refuse, plausible synthetic records still show the panel working.
            if (auto ok = TuningSampleRecorder::record(*m_context.database, options.assemblies, 7); !ok) {
                showError(ok.error().toString());
                return;
            }
        }
    }
    // Synchronously on the GUI connection: the screenshot waits for the result anyway.
    m_shownOnce = true;
    auto assemblies = profiles::RecordedAssemblies::load(*m_context.database);
    if (!assemblies) {
        showError(assemblies.error().toString());
        return;
    }
    applyReplay({profiles::Replay::run(*assemblies, m_form->profile()),
                 profiles::Replay::run(*assemblies, m_active.profile)});
}

} // namespace sc::ui
