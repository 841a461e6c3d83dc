#include "ui/ProductionPanel.h"

#include "core/access/AccessControl.h"
#include "core/access/Permission.h"
#include "core/assembly/AssemblyController.h"
#include "core/session/CellSession.h"
#include "ui/ProductionBatchRunner.h"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <limits>

namespace sc::ui {

using core::access::Permission;
using core::session::CellSession;
using core::session::CellState;

namespace {

constexpr int kButtonHeight = 64; ///< px: comfortably above a fingertip (touch screen)
constexpr int kFieldHeight = 44; ///< px: fields, steppers and check boxes, still a fingertip
constexpr int kIndicatorPx = 28; ///< the check box's square (the style's is 13 px)
constexpr int kComboMinChars = 14;
constexpr int kButtonFontPt = 20;
constexpr int kMaxBatch = 100000;
constexpr int kAlarmRowsShown = 5; ///< at least: the alarm list is what the operator reads first

QString dash()
{
    return QStringLiteral("—");
}

QString seconds(const std::optional<double> &s)
{
    return s ? QStringLiteral("%1 s").arg(*s, 0, 'f', 2) : dash();
}

QString percent(const std::optional<double> &r)
{
    return r ? QStringLiteral("%1 %").arg(100.0 * *r, 0, 'f', 1) : dash();
}

/// @p box between − and + buttons a finger can hit: the style's own arrows are 12 px high. The
/// box keeps its keyboard and wheel; the container is what is enabled and disabled.
QWidget *stepper(QSpinBox *box, QWidget *parent)
{
    auto *w = new QWidget(parent);
    w->setObjectName(box->objectName() + QStringLiteral("Stepper"));
    auto *layout = new QHBoxLayout(w);
    layout->setContentsMargins(0, 0, 0, 0);
    box->setParent(w);
    box->setButtonSymbols(QAbstractSpinBox::NoButtons);
    box->setMinimumHeight(kFieldHeight);
    const auto button = [&](const QString &text, const char *suffix, int steps) {
        auto *b = new QPushButton(text, w);
        b->setObjectName(box->objectName() + QString::fromLatin1(suffix));
        b->setFixedSize(kFieldHeight, kFieldHeight);
        b->setAutoRepeat(true);
        b->setFocusPolicy(Qt::NoFocus); // the box keeps the focus and the typed digits
        QObject::connect(b, &QPushButton::clicked, box, [box, steps] { box->stepBy(steps); });
        return b;
    };
    layout->addWidget(button(QStringLiteral("−"), "Down", -1));
    layout->addWidget(box, 1);
    layout->addWidget(button(QStringLiteral("+"), "Up", 1));
    return w;
}

QLabel *figure(const QString &objectName, QWidget *parent)
{
    auto *label = new QLabel(dash(), parent);
    label->setObjectName(objectName);
    QFont f = label->font();
    f.setPointSize(18);
    f.setBold(true);
    label->setFont(f);
    return label;
}

} // namespace

ProductionPanel::ProductionPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
    , m_session(context.access ? context.access->session() : core::access::Session::accessControlDisabled())
{
    setObjectName(panelId());
    buildUi();
    if (CellSession *cell = m_context.cell) {
        m_state = cell->state();
        connect(cell, &CellSession::stateChanged, this, &ProductionPanel::onStateChanged);
        connect(cell, &CellSession::phaseChanged, this, &ProductionPanel::onPhaseChanged);
        connect(cell, &CellSession::moveRecorded, this, &ProductionPanel::onMoveRecorded);
        connect(cell, &CellSession::assemblyFinished, this, &ProductionPanel::onAssemblyFinished);
        connect(cell, &CellSession::batchFinished, this, &ProductionPanel::onBatchFinished);
        connect(cell, &CellSession::errorOccurred, this,
                [this](const QString &message) { addAlarm(AlarmKind::Error, message); });
    }
    onStateChanged(m_state, QString());
    showCounters();
}

ProductionPanel::~ProductionPanel() = default;

void ProductionPanel::buildUi()
{
    m_banner
        = new QLabel(tr("<b>No cell.</b> The cell worker is not running, so no batch can be started."), this);
    m_banner->setObjectName(QStringLiteral("productionBanner"));
    m_banner->setWordWrap(true);
    m_banner->setStyleSheet(QStringLiteral("background: #fff3cd; padding: 8px;"));

    // State and phase, big enough to read from the cell.
    m_stateLabel = figure(QStringLiteral("productionState"), this);
    m_phaseLabel = figure(QStringLiteral("productionPhase"), this);
    m_batchLabel = figure(QStringLiteral("productionBatch"), this);
    // Wrapped: "ended (completed): 20 assemblies, 20 successful" and the phases of a running batch
    // are long in 18 pt, and a label that does not wrap widens the whole window while they show.
    for (QLabel *label : {m_stateLabel, m_phaseLabel, m_batchLabel})
        label->setWordWrap(true);
    auto *statusBox = new QGroupBox(tr("Cell"), this);
    auto *status = new QFormLayout(statusBox);
    status->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    status->addRow(tr("State"), m_stateLabel);
    status->addRow(tr("Phase"), m_phaseLabel);
    status->addRow(tr("Batch"), m_batchLabel);

    // The four commands: large, one row, E-STOP red.
    const auto bigButton = [this](const QString &text, const QString &name) {
        auto *b = new QPushButton(text, this);
        b->setObjectName(name);
        b->setMinimumHeight(kButtonHeight);
        b->setMinimumWidth(2 * kButtonHeight);
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        QFont f = b->font();
        f.setPointSize(kButtonFontPt);
        f.setBold(true);
        b->setFont(f);
        return b;
    };
    m_start = bigButton(tr("Start"), QStringLiteral("productionStart"));
    m_stop = bigButton(tr("Stop"), QStringLiteral("productionStop"));
    m_eStop = bigButton(tr("E-STOP"), QStringLiteral("productionEStop"));
    m_reset = bigButton(tr("Reset"), QStringLiteral("productionReset"));
    m_start->setToolTip(tr("Start the batch described below"));
    m_stop->setToolTip(tr("Finish the current move, retract the shaft and end the batch"));
    m_eStop->setToolTip(tr("Emergency stop: halt at once; a reset is needed before the next start"));
    m_reset->setToolTip(tr("Clear an e-stop or a fault once the cell is safe"));
    m_eStop->setStyleSheet(QStringLiteral(
        "QPushButton { background: #c62828; color: white; border: 3px solid #7f0000; border-radius: 10px; }"
        "QPushButton:pressed { background: #8e0000; }"
        "QPushButton:disabled { background: #d9a3a3; color: #f5f5f5; border-color: #b08080; }"));
    m_start->setStyleSheet(QStringLiteral("QPushButton:enabled { background: #2e7d32; color: white; }"));
    connect(m_start, &QPushButton::clicked, this, &ProductionPanel::start);
    connect(m_stop, &QPushButton::clicked, this, [this] {
        if (m_context.cell)
            m_context.cell->stop();
    });
    connect(m_eStop, &QPushButton::clicked, this, [this] {
        if (m_context.cell)
            m_context.cell->emergencyStop();
    });
    connect(m_reset, &QPushButton::clicked, this, [this] {
        if (m_context.cell)
            m_context.cell->reset();
    });
    auto *commands = new QHBoxLayout;
    commands->addWidget(m_start);
    commands->addWidget(m_stop);
    commands->addWidget(m_eStop);
    commands->addWidget(m_reset);

    // The batch: two fields a row, so that the alarms below keep room in 800 px.
    auto *batchBox = new QGroupBox(tr("Batch"), this);
    auto *batch = new QGridLayout(batchBox);
    m_batchSizeBox = new QSpinBox(batchBox);
    m_batchSizeBox->setObjectName(QStringLiteral("productionBatchSize"));
    m_batchSizeBox->setRange(0, kMaxBatch);
    m_batchSizeBox->setValue(core::session::BatchRequest {}.assemblies);
    m_batchSizeBox->setSpecialValueText(tr("until stopped"));

    m_seedBox = new QSpinBox(batchBox);
    m_seedBox->setObjectName(QStringLiteral("productionSeed"));
    m_seedBox->setRange(0, std::numeric_limits<int>::max());
    m_seedBox->setValue(static_cast<int>(core::session::BatchRequest {}.seed));

    m_strategy = new QComboBox(batchBox);
    m_strategy->setObjectName(QStringLiteral("productionStrategy"));
    // Short entries, the long names in their tooltips: "learned (experience database)" was cut
    // in the half of the batch box the combo gets.
    m_strategy->addItem(tr("learned"), QStringLiteral("learned"));
    m_strategy->setItemData(0, tr("learned: from the experience database"), Qt::ToolTipRole);
    m_strategy->addItem(tr("fixed rule"), QStringLiteral("fixed"));
    m_strategy->setItemData(1, tr("fixed rule (Fig. 5.9)"), Qt::ToolTipRole);
    m_strategy->setMinimumHeight(kFieldHeight);
    // Not as wide as its longest entry: beside the part it would push the panel past 1280 px.
    m_strategy->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_strategy->setMinimumContentsLength(kComboMinChars);
    m_part = new QComboBox(batchBox);
    m_part->setObjectName(QStringLiteral("productionPart"));
    m_part->addItem(tr("splined shaft"), QStringLiteral("spline"));
    m_part->addItem(tr("plain shaft"), QStringLiteral("plain"));
    m_part->setMinimumHeight(kFieldHeight);
    m_part->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_part->setMinimumContentsLength(kComboMinChars);
    m_fresh = new QCheckBox(tr("Start from an empty experience database"), batchBox);
    m_fresh->setObjectName(QStringLiteral("productionFresh"));
    m_fresh->setMinimumHeight(kFieldHeight);
    m_fresh->setStyleSheet(
        QStringLiteral("QCheckBox::indicator { width: %1px; height: %1px; }").arg(kIndicatorPx));
    m_freshReason = new QLabel(batchBox);
    m_freshReason->setObjectName(QStringLiteral("productionFreshReason"));
    m_freshReason->setWordWrap(true);
    m_freshReason->setStyleSheet(QStringLiteral("color: #666;"));
    const auto field = [&](const QString &label, QWidget *w, int row, int column) {
        batch->addWidget(new QLabel(label, batchBox), row, column, Qt::AlignLeft | Qt::AlignVCenter);
        batch->addWidget(w, row, column + 1);
    };
    field(tr("Assemblies"), stepper(m_batchSizeBox, batchBox), 0, 0);
    field(tr("Part seed"), stepper(m_seedBox, batchBox), 0, 2);
    field(tr("Strategy"), m_strategy, 1, 0);
    field(tr("Part"), m_part, 1, 2);
    batch->addWidget(m_fresh, 2, 0, 1, 4);
    batch->addWidget(m_freshReason, 3, 0, 1, 4);
    // The strategy's entries are longer than the part's.
    batch->setColumnStretch(1, 3);
    batch->setColumnStretch(3, 2);
    batch->setRowStretch(4, 1);

    // The figures.
    auto *figuresBox = new QGroupBox(tr("Production"), this);
    auto *figures = new QGridLayout(figuresBox);
    m_cycles = figure(QStringLiteral("productionCycles"), figuresBox);
    m_successes = figure(QStringLiteral("productionSuccesses"), figuresBox);
    m_aborts = figure(QStringLiteral("productionAborts"), figuresBox);
    m_lastCycle = figure(QStringLiteral("productionLastCycle"), figuresBox);
    m_meanCycle = figure(QStringLiteral("productionMeanCycle"), figuresBox);
    m_mean3Sigma = figure(QStringLiteral("productionMean3Sigma"), figuresBox);
    m_ftt = figure(QStringLiteral("productionFirstTimeThrough"), figuresBox);
    m_ftt->setToolTip(tr("Successes without a jam restart, of all cycles"));
    // Two figures a row: counts on the left, times on the right.
    const auto addFigure = [&](const QString &label, QLabel *value, int row, int column) {
        figures->addWidget(new QLabel(label, figuresBox), row, column, Qt::AlignLeft | Qt::AlignVCenter);
        figures->addWidget(value, row, column + 1);
    };
    addFigure(tr("Cycles"), m_cycles, 0, 0);
    addFigure(tr("Successes"), m_successes, 1, 0);
    addFigure(tr("Aborts"), m_aborts, 2, 0);
    addFigure(tr("First time through"), m_ftt, 3, 0);
    addFigure(tr("Last cycle time"), m_lastCycle, 0, 2);
    addFigure(tr("Mean cycle time"), m_meanCycle, 1, 2);
    addFigure(tr("Mean + 3σ"), m_mean3Sigma, 2, 2);
    m_clear = new QPushButton(tr("Clear counters"), figuresBox);
    m_clear->setObjectName(QStringLiteral("productionClearCounters"));
    m_clear->setMinimumHeight(kFieldHeight);
    connect(m_clear, &QPushButton::clicked, this, &ProductionPanel::clearCounters);
    figures->addWidget(m_clear, 3, 2, 1, 2);
    figures->setColumnStretch(1, 1);
    figures->setColumnStretch(3, 1);

    m_reasons = new QTableWidget(0, 2, this);
    m_reasons->setObjectName(QStringLiteral("productionAbortReasons"));
    m_reasons->setHorizontalHeaderLabels({tr("Abort reason"), tr("Count")});
    m_reasons->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_reasons->verticalHeader()->hide();
    m_reasons->setEditTriggers(QAbstractItemView::NoEditTriggers);

    m_alarms = new QTableWidget(0, 3, this);
    m_alarms->setObjectName(QStringLiteral("productionAlarms"));
    m_alarms->setHorizontalHeaderLabels({tr("Time (UTC)"), tr("Alarm"), tr("Message")});
    m_alarms->horizontalHeader()->setStretchLastSection(true);
    m_alarms->verticalHeader()->hide();
    m_alarms->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_alarms->setSelectionBehavior(QAbstractItemView::SelectRows);

    auto *reasonsBox = new QGroupBox(tr("Aborts by reason"), this);
    (new QVBoxLayout(reasonsBox))->addWidget(m_reasons);
    auto *alarmsBox = new QGroupBox(tr("Alarms (newest first)"), this);
    (new QVBoxLayout(alarmsBox))->addWidget(m_alarms);

    auto *grid = new QGridLayout;
    grid->addWidget(statusBox, 0, 0);
    grid->addWidget(batchBox, 0, 1);
    grid->addWidget(figuresBox, 1, 0);
    grid->addWidget(reasonsBox, 1, 1);
    grid->setColumnStretch(0, 1);
    grid->setColumnStretch(1, 1);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_banner);
    layout->addLayout(commands);
    layout->addLayout(grid);
    layout->addWidget(alarmsBox, 1);
    m_alarms->setMinimumHeight(kAlarmRowsShown * m_alarms->verticalHeader()->defaultSectionSize()
                               + m_alarms->horizontalHeader()->sizeHint().height()
                               + 2 * m_alarms->frameWidth());
}

core::session::BatchRequest ProductionPanel::request() const
{
    core::session::BatchRequest r;
    r.assemblies = m_batchSizeBox->value();
    r.seed = static_cast<std::uint64_t>(m_seedBox->value());
    r.strategy = m_strategy->currentData().toString();
    r.part = m_part->currentData().toString();
    r.fresh = m_fresh->isEnabled() && m_fresh->isChecked();
    return r;
}

void ProductionPanel::start()
{
    if (!m_context.cell)
        return;
    const auto r = request();
    m_batchSize = r.assemblies;
    m_batchDone = 0;
    m_stats.discardCurrent();
    m_context.cell->startBatch(r, m_session); // core checks the level again (fresh: engineer)
    m_fresh->setChecked(false); // a fresh start is a one-off, never the default of the next batch
    m_batchLabel->setText(tr("starting…"));
}

void ProductionPanel::setSession(const core::access::Session &session)
{
    m_session = session;
    updateControls();
}

void ProductionPanel::prepareScreenshot()
{
    if (!m_context.cell)
        return;
    core::session::BatchRequest r;
    r.assemblies = kScreenshotAssemblies;
    m_batchSizeBox->setValue(r.assemblies);
    m_batchSize = r.assemblies;
    m_batchDone = 0;
    const auto outcome
        = ProductionBatchRunner::runAndWait(*m_context.cell, r, m_session, kScreenshotTimeoutMs);
    if (!outcome.finished)
        Q_EMIT statusMessage(tr("Screenshot batch did not finish: %1").arg(outcome.reason));
}

int ProductionPanel::alarmCount() const
{
    return m_alarms->rowCount();
}

void ProductionPanel::clearCounters()
{
    m_stats.clear();
    showCounters();
    Q_EMIT countersChanged();
}

void ProductionPanel::onStateChanged(CellState state, const QString &detail)
{
    const CellState previous = m_state;
    m_state = state;
    if (!m_context.cell) {
        m_stateLabel->setText(tr("no cell"));
    } else {
        QString text = core::session::cellStateName(state);
        if (!detail.isEmpty())
            text += QStringLiteral(" — ") + detail;
        m_stateLabel->setText(text);
    }
    const char *colour = state == CellState::EStopped || state == CellState::Faulted ? "#c62828"
        : state == CellState::Running                                                ? "#2e7d32"
                                                                                     : "#333";
    m_stateLabel->setStyleSheet(QStringLiteral("color: %1;").arg(QLatin1String(colour)));
    if (state != CellState::Running)
        m_phaseLabel->setText(dash());
    if (state != previous) {
        if (state == CellState::EStopped)
            addAlarm(AlarmKind::EStop, detail.isEmpty() ? tr("emergency stop") : detail);
        else if (state == CellState::Faulted)
            addAlarm(AlarmKind::Fault, detail.isEmpty() ? tr("the cell faulted") : detail);
    }
    if (state == CellState::EStopped || state == CellState::Faulted || state == CellState::Idle)
        m_stats.discardCurrent(); // the assembly in progress (if any) will not finish
    updateControls();
}

void ProductionPanel::onPhaseChanged(core::learning::TaskPhase phase)
{
    m_phaseLabel->setText(core::learning::taskPhaseName(phase));
}

void ProductionPanel::onMoveRecorded(const core::learning::MoveRecord &record)
{
    m_stats.noteMove(record);
}

void ProductionPanel::onAssemblyFinished(const core::assembly::AssemblyResult &result)
{
    m_stats.add(result);
    ++m_batchDone;
    if (!result.success)
        addAlarm(AlarmKind::Abort,
                 tr("assembly %1 aborted: %2")
                     .arg(result.index + 1)
                     .arg(result.abortReason.isEmpty() ? core::assembly::ProductionStatistics::unknownReason()
                                                       : result.abortReason));
    m_batchLabel->setText(m_batchSize > 0 ? tr("%1 / %2").arg(m_batchDone).arg(m_batchSize)
                                          : tr("%1 (until stopped)").arg(m_batchDone));
    showCounters();
    Q_EMIT countersChanged();
}

void ProductionPanel::onBatchFinished(int assemblies, int successes, const QString &reason)
{
    m_batchLabel->setText(
        tr("ended (%1): %2 assemblies, %3 successful").arg(reason).arg(assemblies).arg(successes));
    if (reason == core::assembly::AssemblyController::abortStopped())
        addAlarm(AlarmKind::Stop, tr("batch stopped after %1 assemblies").arg(assemblies));
    updateControls();
}

void ProductionPanel::addAlarm(AlarmKind kind, const QString &message)
{
    QString name;
    switch (kind) {
    case AlarmKind::Error:
        name = tr("error");
        break;
    case AlarmKind::Abort:
        name = tr("abort");
        break;
    case AlarmKind::EStop:
        name = tr("E-STOP");
        break;
    case AlarmKind::Fault:
        name = tr("fault");
        break;
    case AlarmKind::Stop:
        name = tr("stop");
        break;
    }
    m_alarms->insertRow(0);
    const QStringList cells {QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd hh:mm:ss")),
                             name, message};
    for (int c = 0; c < cells.size(); ++c) {
        auto *item = new QTableWidgetItem(cells[c]);
        if (kind == AlarmKind::EStop || kind == AlarmKind::Fault || kind == AlarmKind::Error)
            item->setForeground(QColor(0xc6, 0x28, 0x28));
        m_alarms->setItem(0, c, item);
    }
    while (m_alarms->rowCount() > kAlarmLimit)
        m_alarms->removeRow(m_alarms->rowCount() - 1);
}

void ProductionPanel::updateControls()
{
    const bool haveCell = m_context.cell != nullptr;
    const CellState s = haveCell ? m_state : CellState::Disconnected;
    const bool connected = haveCell && s != CellState::Disconnected;
    const bool idle = haveCell && s == CellState::Idle;
    const bool busy = s == CellState::Running || s == CellState::Stopping;
    m_banner->setVisible(!haveCell);
    m_start->setEnabled(idle && m_session.allows(Permission::RunProduction));
    m_stop->setEnabled(haveCell && s == CellState::Running);
    m_eStop->setEnabled(connected); // always available while a cell is connected
    m_reset->setEnabled(haveCell && (s == CellState::EStopped || s == CellState::Faulted));
    const bool editable = haveCell && !busy;
    // The steppers' containers: their − and + buttons go with the boxes.
    m_batchSizeBox->parentWidget()->setEnabled(editable);
    m_seedBox->parentWidget()->setEnabled(editable);
    m_strategy->setEnabled(editable);
    m_part->setEnabled(editable);
    const bool mayFresh = m_session.allows(Permission::ManageExperience);
    m_fresh->setEnabled(editable && mayFresh);
    if (!mayFresh) {
        m_fresh->setChecked(false);
        m_freshReason->setText(
            tr("An empty experience database needs the %1 level; this session is %2.")
                .arg(core::access::toString(core::access::requiredLevel(Permission::ManageExperience)))
                .arg(m_session.describe()));
    } else {
        m_freshReason->setText(tr("Forgets what the cell has learned (engineer)."));
    }
    if (!haveCell)
        m_batchLabel->setText(dash());
}

void ProductionPanel::showCounters()
{
    m_cycles->setText(QString::number(m_stats.cycles()));
    m_successes->setText(
        QStringLiteral("%1  (%2)").arg(m_stats.successes()).arg(percent(m_stats.successRate())));
    m_aborts->setText(QString::number(m_stats.aborts()));
    m_lastCycle->setText(seconds(m_stats.lastCycleTimeS()));
    m_meanCycle->setText(seconds(m_stats.meanCycleTimeS()));
    m_mean3Sigma->setText(seconds(m_stats.meanPlus3SigmaS()));
    m_ftt->setText(percent(m_stats.firstTimeThroughRate()));
    const auto &reasons = m_stats.abortReasons();
    m_reasons->setRowCount(int(reasons.size()));
    int row = 0;
    for (auto it = reasons.cbegin(); it != reasons.cend(); ++it, ++row) {
        m_reasons->setItem(row, 0, new QTableWidgetItem(it.key()));
        auto *count = new QTableWidgetItem(QString::number(it.value()));
        count->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_reasons->setItem(row, 1, count);
    }
}

} // namespace sc::ui
