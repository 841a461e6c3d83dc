#include "ui/LiveForcePanel.h"

#include "calibration/SensorChain.h"
#include "calibration/Units.h"
#include "core/access/AccountStore.h"
#include "core/live/SimulatedApproachFeed.h"
#include "core/live/TareStore.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"
#include "ui/LockedReasonLabel.h"
#include "ui/plots/PlotWidget.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sc::ui {

using calibration::Expected;
using calibration::makeError;
using calibration::Wrench;
using core::live::GaugeStatus;
using core::live::LowPassFilter;
using core::live::WrenchSample;

namespace {

constexpr int kHealthSamples = 256; ///< about a quarter of a second at 1 kHz
constexpr int kHealthEveryTicks = 5; ///< six times a second
constexpr std::array<const char *, 6> kUnits {"N", "N", "N", "N·m", "N·m", "N·m"};
constexpr std::array<double, 6> kMinSpan {2.0,  2.0,  2.0,
                                          0.05, 0.05, 0.05}; ///< smallest y span: noise stays small
const QColor kThresholdColor(0xD0, 0x10, 0x10);
// A stream that pauses (the simulated cell samples only while the controller reads, a link that
// stalls) must not be drawn as a straight ramp across the pause: the trace breaks where two
// samples are further apart than a few display buckets, and never closer than this, so that a
// slow sensor (100 Hz in a 1 s window: 3 buckets a sample) still draws a line.
constexpr int kGapBuckets = 4;
constexpr double kMinGapS = 0.2;

QString statusStyle(GaugeStatus status)
{
    switch (status) {
    case GaugeStatus::Ok:
        return QStringLiteral("background:#1b7f3a;color:white;");
    case GaugeStatus::NoData:
        return QStringLiteral("background:#888888;color:white;");
    case GaugeStatus::Drift:
        return QStringLiteral("background:#e69f00;color:black;");
    default:
        return QStringLiteral("background:#c01010;color:white;");
    }
}

/// [y0, y1] ⊇ [lo, hi] spanning four 1-2-2.5-5 steps: the axis' five default ticks then fall on
/// round numbers.
void niceRange(double lo, double hi, double &y0, double &y1)
{
    const double raw = (hi - lo) / 4.0;
    double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (int attempt = 0; attempt < 8; ++attempt) {
        for (double m : {1.0, 2.0, 2.5, 5.0}) {
            const double step = m * magnitude;
            if (step < raw * (1.0 - 1e-9))
                continue;
            y0 = std::floor(lo / step + 1e-9) * step;
            y1 = y0 + 4.0 * step;
            if (y1 >= hi - 1e-9 * step)
                return;
        }
        magnitude *= 10.0;
    }
    y0 = lo;
    y1 = hi;
}

QString formatDuration(double seconds)
{
    const auto s = static_cast<qint64>(std::floor(std::max(0.0, seconds)));
    return QStringLiteral("%1:%2:%3")
        .arg(s / 3600)
        .arg((s / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(s % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

LiveForcePanel::LiveForcePanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
    , m_health(*core::live::GaugeHealth::create({}))
{
    setObjectName(panelId());
    m_healthRing.reserve(kHealthSamples);
    build();
    if (m_context.cell) {
        m_buffer = m_context.cell->wrenchBuffer();
        connectCell();
    }
    refreshTare();
    refreshPayload();
    // Until the main window gives a session, lock as the database implies (no accounts: access
    // control is off; accounts: nobody is logged in, an operator).
    if (m_context.database) {
        auto startup = core::access::AccountStore(*m_context.database).startupSession();
        m_payloadLock->setSession(startup ? startup.value() : core::access::Session::anonymousOperator());
    }
    refreshAvailability();
    m_timer = new QTimer(this);
    m_timer->setObjectName(QStringLiteral("displayTimer"));
    m_timer->setInterval(1000 / kDisplayHz);
    connect(m_timer, &QTimer::timeout, this, &LiveForcePanel::tick);
    m_timer->start();
}

LiveForcePanel::~LiveForcePanel()
{
    if (m_recorder)
        m_recorder->stop();
}

void LiveForcePanel::build()
{
    auto *controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Window:"), this));
    m_window = new QSpinBox(this);
    m_window->setObjectName(QStringLiteral("windowSeconds"));
    m_window->setRange(1, 60);
    m_window->setSuffix(tr(" s"));
    m_window->setValue(m_windowS);
    connect(m_window, &QSpinBox::valueChanged, this, [this](int s) { setWindowSeconds(s); });
    controls->addWidget(m_window);

    m_pause = new QPushButton(tr("Pause"), this);
    m_pause->setObjectName(QStringLiteral("pauseButton"));
    m_pause->setCheckable(true);
    connect(m_pause, &QPushButton::toggled, this, [this](bool on) { setPaused(on); });
    controls->addWidget(m_pause);

    controls->addSpacing(12);
    controls->addWidget(new QLabel(tr("Filter:"), this));
    m_filterKindBox = new QComboBox(this);
    m_filterKindBox->setObjectName(QStringLiteral("filterKind"));
    m_filterKindBox->addItem(tr("none"), int(LowPassFilter::Kind::None));
    m_filterKindBox->addItem(tr("1st order"), int(LowPassFilter::Kind::FirstOrder));
    m_filterKindBox->addItem(tr("Butterworth 2nd order"), int(LowPassFilter::Kind::Butterworth2));
    controls->addWidget(m_filterKindBox);
    m_cutoff = new QDoubleSpinBox(this);
    m_cutoff->setObjectName(QStringLiteral("filterCutoff"));
    m_cutoff->setRange(0.1, 3000.0);
    m_cutoff->setDecimals(1);
    m_cutoff->setSuffix(tr(" Hz"));
    m_cutoff->setValue(m_filterCutoffHz);
    m_cutoff->setToolTip(tr("Cutoff frequency; must be below half the sample rate"));
    controls->addWidget(m_cutoff);
    connect(m_filterKindBox, &QComboBox::currentIndexChanged, this, [this] { applyFilterControls(); });
    connect(m_cutoff, &QDoubleSpinBox::editingFinished, this, [this] { applyFilterControls(); });
    m_filterStatus = new QLabel(this);
    m_filterStatus->setObjectName(QStringLiteral("filterStatus"));
    controls->addWidget(m_filterStatus);
    // "none" needs neither a cutoff nor a status repeating the choice.
    m_cutoff->setEnabled(m_filterKind != LowPassFilter::Kind::None);
    m_filterStatus->setVisible(m_filterKind != LowPassFilter::Kind::None);

    controls->addStretch(1);
    m_tare = new QPushButton(tr("Tare"), this);
    m_tare->setObjectName(QStringLiteral("tareButton"));
    connect(m_tare, &QPushButton::clicked, this, [this] {
        if (m_context.cell)
            m_context.cell->tare();
    });
    controls->addWidget(m_tare);
    m_tareLabel = new QLabel(this);
    m_tareLabel->setObjectName(QStringLiteral("tareLabel"));
    controls->addWidget(m_tareLabel);
    m_record = new QPushButton(tr("Record…"), this);
    m_record->setObjectName(QStringLiteral("recordButton"));
    connect(m_record, &QPushButton::clicked, this, &LiveForcePanel::toggleRecording);
    controls->addWidget(m_record);

    auto *status = new QHBoxLayout;
    m_cellStatus = new QLabel(this);
    m_cellStatus->setObjectName(QStringLiteral("cellStatus"));
    // A line of its own (laid out below): in the counters' row it widened the window past 1280 px.
    m_cellStatus->setWordWrap(true);
    m_rate = new QLabel(tr("samples read: — /s"), this);
    m_rate->setObjectName(QStringLiteral("sampleRate"));
    m_rate->setToolTip(tr("Samples this panel read from the stream per second. A cell that samples "
                          "only while the controller reads shows fewer than the sensor's rate."));
    status->addWidget(m_rate);
    m_lost = new QLabel(this);
    m_lost->setObjectName(QStringLiteral("lostSamples"));
    status->addWidget(m_lost);
    m_recordStatus = new QLabel(this);
    m_recordStatus->setObjectName(QStringLiteral("recordStatus"));
    status->addWidget(m_recordStatus);
    status->addStretch(1);
    status->addWidget(new QLabel(tr("Gauges:"), this));
    for (int e = 0; e < 6; ++e) {
        auto *g = new QLabel(QStringLiteral("e%1").arg(e + 1), this);
        g->setObjectName(QStringLiteral("gauge%1").arg(e + 1));
        g->setAlignment(Qt::AlignCenter);
        g->setMinimumWidth(36);
        g->setStyleSheet(statusStyle(GaugeStatus::NoData));
        m_gaugeLabels[static_cast<std::size_t>(e)] = g;
        status->addWidget(g);
    }
    m_rawToggle = new QPushButton(tr("Raw voltages"), this);
    m_rawToggle->setObjectName(QStringLiteral("rawToggle"));
    m_rawToggle->setCheckable(true);
    status->addWidget(m_rawToggle);

    m_rawGroup
        = new QGroupBox(tr("Element voltages (ADC ±%1 V)").arg(calibration::AdcSpan {}.fullScaleV), this);
    m_rawGroup->setObjectName(QStringLiteral("rawGroup"));
    auto *rawLayout = new QHBoxLayout(m_rawGroup);
    for (int e = 0; e < 6; ++e) {
        auto *l = new QLabel(QStringLiteral("e%1 —").arg(e + 1), m_rawGroup);
        l->setObjectName(QStringLiteral("rawE%1").arg(e + 1));
        m_rawLabels[static_cast<std::size_t>(e)] = l;
        rawLayout->addWidget(l);
    }
    m_rawGroup->setVisible(false);
    connect(m_rawToggle, &QPushButton::toggled, this, [this](bool on) {
        m_rawGroup->setVisible(on);
        if (on && m_latestRaw) // not kept up to date while hidden
            refreshRaw(*m_latestRaw);
    });

    auto *grid = new QGridLayout;
    for (int a = 0; a < 6; ++a) {
        const auto i = static_cast<std::size_t>(a);
        const QString axis = QString::fromLatin1(Wrench::kAxisNames[i]);
        auto *plot = new plots::PlotWidget(QStringLiteral("plot") + axis, this);
        plot->setTitle(axis);
        plot->setAxisTitles(plots::PlotWidget::axisTitle(tr("time"), tr("s")),
                            plots::PlotWidget::axisTitle(axis, QString::fromUtf8(kUnits[i])));
        plot->addSeries(QStringLiteral("value"), plots::SeriesStyle::Line);
        plot->setLegendVisible(false);
        // Aliased lines: a min/max envelope redrawn 30 times a second gains nothing from
        // antialiasing, which was most of the GUI thread's time (tests/bench/ui).
        plot->setAntialiased(false);
        plot->setLineWidth(1.0);
        plot->setXRange(-m_windowS, 0.0);
        plot->setYRange(-kMinSpan[i], kMinSpan[i]);
        plot->setMinimumSize(200, 140);
        m_yRange[i] = {-kMinSpan[i], kMinSpan[i]};
        m_plots[i] = plot;
        auto *value = new QLabel(QStringLiteral("%1 —").arg(axis), this);
        value->setObjectName(QStringLiteral("value") + axis);
        value->setAlignment(Qt::AlignRight);
        m_values[i] = value;
        auto *cell = new QVBoxLayout;
        cell->addWidget(plot, 1);
        cell->addWidget(value);
        grid->addLayout(cell, a / 3, a % 3);
    }

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_cellStatus);
    layout->addLayout(controls);
    layout->addLayout(status);
    layout->addWidget(m_rawGroup);
    layout->addWidget(buildPayloadGroup());
    layout->addLayout(grid, 1);
    setThresholds(m_profile);
}

QGroupBox *LiveForcePanel::buildPayloadGroup()
{
    m_payloadGroup = new QGroupBox(tr("Payload (gripper and shaft, taken off every reading)"), this);
    m_payloadGroup->setObjectName(QStringLiteral("payloadGroup"));
    auto *row = new QHBoxLayout(m_payloadGroup);
    auto *form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
    m_payloadMass = new QDoubleSpinBox(m_payloadGroup);
    m_payloadMass->setObjectName(QStringLiteral("payloadMass"));
    m_payloadMass->setDecimals(3);
    // The store refuses 20 kg and more: the field cannot even hold it.
    m_payloadMass->setRange(0.0, core::live::PayloadCompensation::kMaxMassKg - 0.001);
    m_payloadMass->setSingleStep(0.05);
    m_payloadMass->setSuffix(tr(" kg"));
    form->addRow(tr("Mass:"), m_payloadMass);
    auto *com = new QHBoxLayout;
    const double maxMm = calibration::units::toMm(core::live::PayloadCompensation::kMaxComDistanceM);
    for (std::size_t i = 0; i < 3; ++i) {
        const QString axis = QString(QLatin1Char("XYZ"[i]));
        auto *box = new QDoubleSpinBox(m_payloadGroup);
        box->setObjectName(QStringLiteral("payloadCom") + axis);
        box->setDecimals(1);
        box->setRange(-maxMm, maxMm);
        box->setPrefix(axis.toLower() + QStringLiteral(" "));
        box->setSuffix(tr(" mm"));
        box->setToolTip(tr("Centre of mass in the sensor frame; z negative: below the sensor"));
        m_payloadCom[i] = box;
        com->addWidget(box);
    }
    form->addRow(tr("Centre of mass:"), com);
    row->addLayout(form);
    auto *side = new QVBoxLayout;
    m_payloadSave = new QPushButton(tr("Save payload"), m_payloadGroup);
    m_payloadSave->setObjectName(QStringLiteral("payloadSave"));
    connect(m_payloadSave, &QPushButton::clicked, this, &LiveForcePanel::savePayload);
    side->addWidget(m_payloadSave, 0, Qt::AlignLeft);
    m_payloadLabel = new QLabel(m_payloadGroup);
    m_payloadLabel->setObjectName(QStringLiteral("payloadLabel"));
    m_payloadLabel->setWordWrap(true);
    side->addWidget(m_payloadLabel);
    m_payloadLock = new LockedReasonLabel(core::access::Permission::EditPayload, m_payloadGroup);
    m_payloadLock->setObjectName(QStringLiteral("payloadLockedReason"));
    m_payloadLock->addControl(m_payloadMass);
    for (auto *box : m_payloadCom)
        m_payloadLock->addControl(box);
    m_payloadLock->addControl(m_payloadSave);
    side->addWidget(m_payloadLock);
    row->addLayout(side, 1);
    return m_payloadGroup;
}

void LiveForcePanel::setSession(const core::access::Session &session)
{
    m_session = session;
    m_payloadLock->setSession(session);
    updatePayloadButton();
}

void LiveForcePanel::updatePayloadButton()
{
    // The lock enables the controls for the level; a cell must also be there to take the payload.
    const bool canSave = m_payloadLock->allowed() && m_context.cell != nullptr;
    m_payloadSave->setEnabled(canSave);
    if (!m_payloadLock->allowed())
        m_payloadSave->setToolTip(m_payloadLock->text());
    else if (!m_context.cell)
        m_payloadSave->setToolTip(tr("Saving the payload needs a cell"));
    else
        m_payloadSave->setToolTip(tr("Store the payload (audited) and take its weight off every reading; "
                                     "tare again afterwards"));
}

void LiveForcePanel::savePayload()
{
    if (!m_context.cell)
        return;
    core::live::Payload p;
    p.massKg = m_payloadMass->value();
    p.comX = calibration::units::mm(m_payloadCom[0]->value());
    p.comY = calibration::units::mm(m_payloadCom[1]->value());
    p.comZ = calibration::units::mm(m_payloadCom[2]->value());
    core::access::Session by = core::access::Session::anonymousOperator();
    if (m_session) {
        by = *m_session;
    } else if (m_context.database) {
        if (auto startup = core::access::AccountStore(*m_context.database).startupSession())
            by = *startup;
    }
    // The worker checks the level again, stores and answers with payloadChanged or an error.
    m_context.cell->setPayload(p, by);
    m_payloadLabel->setText(tr("saving…"));
}

void LiveForcePanel::showPayload(const core::live::PayloadRecord &record)
{
    const core::live::Payload &p = record.payload;
    m_payloadMass->setValue(p.massKg);
    m_payloadCom[0]->setValue(calibration::units::toMm(p.comX));
    m_payloadCom[1]->setValue(calibration::units::toMm(p.comY));
    m_payloadCom[2]->setValue(calibration::units::toMm(p.comZ));
    QString text = tr("saved %1").arg(QLocale().toString(record.savedAt.toLocalTime(), QLocale::ShortFormat));
    if (!record.savedBy.isEmpty())
        text += tr(" by %1").arg(record.savedBy);
    m_payloadLabel->setText(text);
    m_payloadLabel->setToolTip(core::live::TareStore::describePayload(p));
}

void LiveForcePanel::refreshPayload()
{
    m_payloadLabel->setText(tr("no payload saved: readings include the tool's weight"));
    if (!m_context.database)
        return;
    auto latest = core::live::TareStore(*m_context.database).latestPayload();
    if (!latest) {
        m_payloadLabel->setText(tr("payload unknown: %1").arg(latest.error().toString()));
        return;
    }
    if (latest->has_value())
        showPayload(**latest);
}

void LiveForcePanel::connectCell()
{
    auto *cell = m_context.cell;
    connect(cell, &core::session::CellSession::payloadChanged, this,
            [this](const core::live::PayloadRecord &record) { showPayload(record); });
    connect(cell, &core::session::CellSession::errorOccurred, this, [this](const QString &message) {
        if (message.startsWith(QStringLiteral("payload refused")))
            m_payloadLabel->setText(message);
    });
    connect(cell, &core::session::CellSession::tareChanged, this,
            [this](const Wrench &bias, const QDateTime &when) {
                showTare(bias, when, {});
                // The sensor is unloaded at a tare: judge the drift of its zero now.
                const auto verdict = m_health.assess(m_healthRing, core::live::GaugeHealth::Reference {});
                for (std::size_t e = 0; e < 6; ++e)
                    m_drift[e] = verdict[e].status == GaugeStatus::Drift;
            });
    connect(cell, &core::session::CellSession::linkChanged, this, [this] { refreshAvailability(); });
    connect(cell, &core::session::CellSession::stateChanged, this, [this] { refreshAvailability(); });
}

void LiveForcePanel::setBuffer(std::shared_ptr<core::live::WrenchBuffer> buffer)
{
    m_buffer = std::move(buffer);
    m_next = 0;
    m_haveSequence = false;
    m_rateStarted = false;
    m_buckets.clear();
    refreshAvailability();
}

void LiveForcePanel::setThresholds(const core::learning::TuningProfile &profile)
{
    m_profile = profile;
    for (int a = 0; a < 3; ++a) {
        const auto &t = profile.threshold(a);
        auto *plot = m_plots[static_cast<std::size_t>(a)];
        plot->setReferenceLine(QStringLiteral("thresholdLower"), Qt::Horizontal, t.lower, kThresholdColor);
        plot->setReferenceLine(QStringLiteral("thresholdUpper"), Qt::Horizontal, t.upper, kThresholdColor);
        plot->setToolTip(tr("Dashed: the profile's thresholds %1 … %2 N (§7.3.1)").arg(t.lower).arg(t.upper));
    }
    m_yRange.fill({0.0, 0.0}); // refit
    refreshPlots();
}

void LiveForcePanel::setWindowSeconds(int seconds)
{
    seconds = std::clamp(seconds, 1, 60);
    if (m_window->value() != seconds) {
        m_window->setValue(seconds); // comes back here through valueChanged
        return;
    }
    m_windowS = seconds;
    for (auto *plot : m_plots)
        plot->setXRange(-seconds, 0.0);
    if (!m_paused)
        rebuild();
}

void LiveForcePanel::setPaused(bool paused)
{
    if (m_pause->isChecked() != paused) {
        m_pause->setChecked(paused); // comes back here through toggled
        return;
    }
    m_paused = paused;
    m_pause->setText(paused ? tr("Resume") : tr("Pause"));
    if (!paused)
        rebuild(); // show what came in meanwhile
}

Expected<void> LiveForcePanel::setFilter(LowPassFilter::Kind kind, double cutoffHz)
{
    m_filterKind = kind;
    m_filterCutoffHz = cutoffHz;
    {
        const QSignalBlocker b1(m_filterKindBox);
        const QSignalBlocker b2(m_cutoff);
        m_filterKindBox->setCurrentIndex(m_filterKindBox->findData(int(kind)));
        m_cutoff->setValue(cutoffHz);
    }
    m_cutoff->setEnabled(kind != LowPassFilter::Kind::None);
    m_filterStatus->setVisible(kind != LowPassFilter::Kind::None);
    const double rate = m_rateHz > 0.0 ? m_rateHz : 1000.0; // before the rate is known: the DAQ's 1 kHz
    auto f = LowPassFilter::create({kind, cutoffHz, rate});
    if (!f) {
        m_filter = LowPassFilter {};
        m_filterRateHz = 0.0;
        m_filterStatus->setText(tr("unfiltered: %1").arg(f.error().toString()));
        rebuild();
        return f.error();
    }
    m_filter = *f;
    m_filterRateHz = rate;
    m_filterStatus->setText(m_filter.describe());
    rebuild();
    return {};
}

void LiveForcePanel::applyFilterControls()
{
    const auto kind = static_cast<LowPassFilter::Kind>(m_filterKindBox->currentData().toInt());
    if (auto ok = setFilter(kind, m_cutoff->value()); !ok)
        Q_EMIT statusMessage(ok.error().toString());
}

void LiveForcePanel::ensureFilterRate()
{
    if (m_filterKind == LowPassFilter::Kind::None || m_rateHz <= 0.0)
        return;
    if (m_filterRateHz > 0.0 && std::abs(m_rateHz - m_filterRateHz) <= 0.1 * m_filterRateHz)
        return;
    // The measured rate moved (another link, another mode): recompute the coefficients.
    auto f = LowPassFilter::create({m_filterKind, m_filterCutoffHz, m_rateHz});
    if (!f) {
        m_filter = LowPassFilter {};
        m_filterRateHz = m_rateHz;
        m_filterStatus->setText(tr("unfiltered: %1").arg(f.error().toString()));
        return;
    }
    m_filter = *f;
    m_filterRateHz = m_rateHz;
    m_filterStatus->setText(m_filter.describe());
}

void LiveForcePanel::tick()
{
    ++m_tickCount;
    if (!m_buffer) {
        refreshRecording();
        return;
    }
    std::uint64_t next = 0;
    std::uint64_t missed = 0;
    const std::vector<WrenchSample> samples = m_buffer->readFrom(m_next, next, &missed);
    m_next = next;
    if (missed > 0) {
        m_skipped += missed;
        m_haveSequence = false; // a gap of our own making is not a loss on the link
    }
    for (const WrenchSample &s : samples) {
        ++m_received;
        if (m_haveSequence) {
            const std::uint32_t gap = s.sequence - m_lastSequence - 1u; // modulo 2^32
            if (gap < (1u << 31))
                m_linkLost += gap; // repeated or older numbers (duplicates) are not losses
        }
        m_haveSequence = true;
        m_lastSequence = s.sequence;
        if (!m_rateStarted || s.timeS < m_rateStartS) {
            m_rateStarted = true;
            m_rateStartS = s.timeS;
            m_rateCount = 0;
        } else {
            ++m_rateCount;
            const double span = s.timeS - m_rateStartS;
            if (span >= 0.5) {
                m_rateHz = static_cast<double>(m_rateCount) / span;
                m_rateStartS = s.timeS;
                m_rateCount = 0;
            }
        }
        if (m_healthRing.size() < static_cast<std::size_t>(kHealthSamples))
            m_healthRing.push_back(s);
        else
            m_healthRing[m_healthPos] = s;
        m_healthPos = (m_healthPos + 1) % static_cast<std::size_t>(kHealthSamples);
    }
    ensureFilterRate();
    if (!m_paused && !samples.empty()) {
        for (const WrenchSample &s : samples)
            fold(s.timeS, s.wrench);
        m_latestRaw = samples.back();
        trim();
        refreshPlots();
        refreshValues(samples.back());
    }
    refreshCounters();
    if (m_tickCount % kHealthEveryTicks == 0 || m_gauges[0].status == GaugeStatus::NoData)
        refreshHealth();
    refreshRecording();
}

void LiveForcePanel::rebuild()
{
    m_buckets.clear();
    m_filter.reset();
    m_bucketS = static_cast<double>(m_windowS) / kBucketsPerWindow;
    if (!m_buffer) {
        refreshPlots();
        return;
    }
    // Samples the next tick has not read yet are shown now and skipped then (fold() ignores
    // what is not newer than the newest shown).
    const std::vector<WrenchSample> window = m_buffer->window(m_windowS);
    for (const WrenchSample &s : window)
        fold(s.timeS, s.wrench);
    if (!window.empty()) {
        m_latestRaw = window.back();
        refreshValues(window.back());
    }
    trim();
    refreshPlots();
}

void LiveForcePanel::fold(double timeS, const Wrench &raw)
{
    if (!m_buckets.empty()) {
        if (timeS < m_newestS - m_windowS) {
            m_buckets.clear(); // the stream restarted (reconnect, new cell): start afresh
            m_filter.reset();
        } else if (timeS <= m_newestS) {
            return; // shown already
        }
    }
    const Wrench w = m_filter.apply(raw);
    m_latest = w;
    m_newestS = timeS;
    const auto key = static_cast<qint64>(std::floor(timeS / m_bucketS));
    if (m_buckets.empty() || m_buckets.back().key != key) {
        Bucket b;
        b.key = key;
        b.min = w.v;
        b.max = w.v;
        m_buckets.push_back(b);
        return;
    }
    Bucket &b = m_buckets.back();
    for (std::size_t i = 0; i < 6; ++i) {
        b.min[i] = std::min(b.min[i], w.v[i]);
        b.max[i] = std::max(b.max[i], w.v[i]);
    }
}

void LiveForcePanel::trim()
{
    while (!m_buckets.empty() && (m_buckets.front().key + 1) * m_bucketS < m_newestS - m_windowS)
        m_buckets.pop_front();
}

void LiveForcePanel::showEvent(QShowEvent *event)
{
    Panel::showEvent(event);
    if (m_plotsStale)
        refreshPlots();
}

void LiveForcePanel::refreshPlots()
{
    // Another panel is in front of this one in a shown window: keep folding the samples, draw
    // when shown again. A panel on its own (tests, screenshots) always draws.
    if (!isVisible() && window() != this && window()->isVisible()) {
        m_plotsStale = true;
        return;
    }
    m_plotsStale = false;
    const auto gapBuckets
        = std::max<qint64>(kGapBuckets, static_cast<qint64>(std::ceil(kMinGapS / m_bucketS)));
    for (std::size_t a = 0; a < 6; ++a) {
        QList<QList<QPointF>> segments;
        double lo = std::numeric_limits<double>::infinity();
        double hi = -lo;
        bool up = true;
        for (std::size_t i = 0; i < m_buckets.size(); ++i) {
            const Bucket &b = m_buckets[i];
            if (i == 0 || b.key - m_buckets[i - 1].key > gapBuckets) {
                segments.append(QList<QPointF> {});
                // Room for the whole window in the usual single piece; the pieces after a gap
                // grow as they go (reserving what is left for each would cost a window per gap).
                if (i == 0)
                    segments.last().reserve(static_cast<qsizetype>(m_buckets.size() * 2));
            }
            QList<QPointF> &points = segments.last();
            const double x = (static_cast<double>(b.key) + 0.5) * m_bucketS - m_newestS;
            // Alternate min→max and max→min, so that consecutive buckets join at the near end:
            // half the stroke length of always starting at the minimum (painting dominates a tick).
            points.append(QPointF(x, up ? b.min[a] : b.max[a]));
            if (b.max[a] != b.min[a])
                points.append(QPointF(x, up ? b.max[a] : b.min[a]));
            up = !up;
            lo = std::min(lo, b.min[a]);
            hi = std::max(hi, b.max[a]);
        }
        // A lone sample between two gaps is one point, which a line does not draw: a short
        // level stroke, a bucket either side, shows it.
        for (QList<QPointF> &segment : segments)
            if (segment.size() == 1)
                segment = {segment[0] - QPointF(m_bucketS, 0.0), segment[0] + QPointF(m_bucketS, 0.0)};
        m_plots[a]->setSeriesSegments(QStringLiteral("value"), segments);
        if (a < 3) { // the thresholds stay in view
            const auto &t = m_profile.threshold(static_cast<int>(a));
            lo = std::min(lo, t.lower);
            hi = std::max(hi, t.upper);
        }
        if (!std::isfinite(lo) || !std::isfinite(hi)) {
            lo = -kMinSpan[a];
            hi = kMinSpan[a];
        }
        if (hi - lo < 2.0 * kMinSpan[a]) {
            const double mid = 0.5 * (lo + hi);
            lo = mid - kMinSpan[a];
            hi = mid + kMinSpan[a];
        }
        // Hysteresis: keep the range while the data fits and fills at least a third of it, so
        // that the axis does not twitch at 30 Hz.
        auto &[y0, y1] = m_yRange[a];
        const bool fits = lo >= y0 && hi <= y1;
        const bool tooLoose = (y1 - y0) > 3.0 * (hi - lo);
        if (!fits || tooLoose || y1 <= y0) {
            niceRange(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo), y0, y1);
            m_plots[a]->setYRange(y0, y1);
        }
    }
}

void LiveForcePanel::refreshValues(const WrenchSample &raw)
{
    const QLocale locale;
    for (std::size_t a = 0; a < 6; ++a) {
        m_values[a]->setText(QStringLiteral("%1 %2 %3")
                                 .arg(QString::fromLatin1(Wrench::kAxisNames[a]),
                                      locale.toString(m_latest.v[a], 'f', a < 3 ? 2 : 4),
                                      QString::fromUtf8(kUnits[a])));
    }
    if (m_rawGroup->isVisible())
        refreshRaw(raw);
}

void LiveForcePanel::refreshRaw(const WrenchSample &raw)
{
    const QLocale locale;
    const double voltsPerCount = calibration::AdcSpan {}.fullScaleV / 32768.0;
    for (std::size_t e = 0; e < 6; ++e)
        m_rawLabels[e]->setText(QStringLiteral("e%1 %2 V (%3)")
                                    .arg(e + 1)
                                    .arg(locale.toString(raw.counts[e] * voltsPerCount, 'f', 4))
                                    .arg(raw.counts[e]));
}

void LiveForcePanel::refreshCounters()
{
    const QLocale locale;
    m_rate->setText(m_rateHz > 0.0 ? tr("samples read: %1 /s").arg(locale.toString(m_rateHz, 'f', 0))
                                   : tr("samples read: — /s"));
    m_lost->setText(tr("lost: %1 on the link · %2 not shown (display behind) · %3 received")
                        .arg(locale.toString(qulonglong(m_linkLost)), locale.toString(qulonglong(m_skipped)),
                             locale.toString(qulonglong(m_received))));
    // A style sheet re-polishes the label: set it when the highlight changes, not every tick.
    if ((m_linkLost > 0) != m_lostHighlighted) {
        m_lostHighlighted = m_linkLost > 0;
        m_lost->setStyleSheet(m_lostHighlighted ? QStringLiteral("color:#c01010;font-weight:bold;")
                                                : QString());
    }
}

void LiveForcePanel::refreshHealth()
{
    m_gauges = m_health.assess(m_healthRing);
    for (std::size_t e = 0; e < 6; ++e) {
        auto &g = m_gauges[e];
        if (g.status == GaugeStatus::Ok && m_drift[e]) {
            g.status = GaugeStatus::Drift;
            g.message = tr("element %1: the unloaded reading at the last tare was out of range").arg(e + 1);
        }
        auto *label = m_gaugeLabels[e];
        if (m_gaugeShown[e] != g.status) {
            m_gaugeShown[e] = g.status;
            label->setStyleSheet(statusStyle(g.status));
        }
        label->setToolTip(g.message);
        label->setAccessibleDescription(core::live::GaugeHealth::statusName(g.status));
    }
}

std::array<GaugeStatus, 6> LiveForcePanel::gaugeStatus() const
{
    std::array<GaugeStatus, 6> out {};
    for (std::size_t e = 0; e < 6; ++e)
        out[e] = m_gauges[e].status;
    return out;
}

void LiveForcePanel::refreshRecording()
{
    if (!m_recordError.isEmpty()) {
        m_recordStatus->setText(m_recordError);
        m_recordStatus->setStyleSheet(QStringLiteral("color:#c01010;"));
        return;
    }
    if (!m_recorder) {
        m_recordStatus->clear();
        return;
    }
    const core::live::RecorderStats s = m_recorder->stats();
    const QLocale locale;
    QString text
        = (s.recording ? tr("● recording %1: %2, %3, %4 samples") : tr("saved %1: %2, %3, %4 samples"))
              .arg(QFileInfo(s.path).fileName(), locale.formattedDataSize(s.bytesWritten),
                   formatDuration(s.durationS()), locale.toString(qulonglong(s.samples)));
    if (s.overrunSamples > 0)
        text += tr(", %1 LOST (buffer overrun)").arg(locale.toString(qulonglong(s.overrunSamples)));
    if (!s.error.isEmpty())
        text += QStringLiteral(" — ") + s.error;
    m_recordStatus->setText(text);
    m_recordStatus->setToolTip(s.path);
    m_recordStatus->setStyleSheet(
        s.overrunSamples > 0 || !s.error.isEmpty() ? QStringLiteral("color:#c01010;") : QString());
    m_record->setText(s.recording ? tr("Stop recording") : tr("Record…"));
}

Expected<void> LiveForcePanel::startRecording(const QString &path)
{
    if (!m_buffer)
        return makeError(tr("no stream to record: no cell"), path);
    if (m_recorder && m_recorder->isRecording())
        return makeError(tr("a recording is running already"), path);
    m_recordError.clear();
    m_recorder = std::make_unique<core::live::CsvRecorder>(m_buffer);
    if (auto ok = m_recorder->start(path, tr("live force panel")); !ok) {
        m_recorder.reset();
        m_recordError = ok.error().toString();
        refreshRecording();
        return ok.error();
    }
    refreshRecording();
    return {};
}

void LiveForcePanel::stopRecording()
{
    if (!m_recorder)
        return;
    if (auto done = m_recorder->stop(); !done)
        Q_EMIT statusMessage(done.error().toString());
    refreshRecording();
}

bool LiveForcePanel::isRecording() const
{
    return m_recorder && m_recorder->isRecording();
}

void LiveForcePanel::toggleRecording()
{
    if (isRecording()) {
        stopRecording();
        return;
    }
    const QString suggested = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)
        + QStringLiteral("/splinecell-%1.csv")
              .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
    const QString path = QFileDialog::getSaveFileName(this, tr("Record the wrench stream"), suggested,
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (auto ok = startRecording(path); !ok)
        Q_EMIT statusMessage(ok.error().toString());
}

void LiveForcePanel::showTare(const Wrench &bias, const QDateTime &when, const QString &by)
{
    QString text = tr("tare %1").arg(QLocale().toString(when.toLocalTime(), QLocale::ShortFormat));
    if (!by.isEmpty())
        text += tr(" by %1").arg(by);
    m_tareLabel->setText(text);
    m_tareLabel->setToolTip(tr("Bias: Fx %1, Fy %2, Fz %3 N; Mx %4, My %5, Mz %6 N·m")
                                .arg(bias.fx(), 0, 'f', 3)
                                .arg(bias.fy(), 0, 'f', 3)
                                .arg(bias.fz(), 0, 'f', 3)
                                .arg(bias.mx(), 0, 'f', 4)
                                .arg(bias.my(), 0, 'f', 4)
                                .arg(bias.mz(), 0, 'f', 4));
}

void LiveForcePanel::refreshTare()
{
    m_tareLabel->setText(tr("no tare yet"));
    if (!m_context.database)
        return;
    core::live::TareStore store(*m_context.database);
    auto latest = store.latest();
    if (!latest) {
        m_tareLabel->setText(tr("tare unknown: %1").arg(latest.error().toString()));
        return;
    }
    if (latest->has_value())
        showTare((*latest)->bias, (*latest)->takenAt, (*latest)->takenBy);
}

void LiveForcePanel::refreshAvailability()
{
    QString reason;
    if (!m_buffer)
        reason = tr("No cell: this window was started without a cell worker, nothing to show.");
    else if (!m_context.cell)
        reason = tr("Stream given directly (no cell)");
    else if (m_context.cell->state() == core::session::CellState::Disconnected)
        reason = tr("Cell not connected: connect it in the Connection panel.");
    m_cellStatus->setText(reason);
    m_cellStatus->setVisible(!reason.isEmpty());
    const bool canTare = m_context.cell && m_context.cell->state() != core::session::CellState::Disconnected;
    m_tare->setEnabled(canTare);
    m_tare->setToolTip(
        canTare ? tr("Take the current reading as the sensor's bias (averaged); kept across restarts")
                : (m_context.cell ? tr("Tare needs a connected cell") : tr("Tare needs a cell")));
    m_record->setEnabled(m_buffer != nullptr);
    m_record->setToolTip(m_buffer ? tr("Record the stream to a CSV file") : tr("Nothing to record: no cell"));
    updatePayloadButton();
}

void LiveForcePanel::prepareScreenshot()
{
    if (!m_buffer)
        setBuffer(std::make_shared<core::live::WrenchBuffer>());
    if (m_buffer->size() == 0) {
        if (auto filled = core::live::SimulatedApproachFeed::fill(*m_buffer); !filled)
            m_cellStatus->setText(tr("simulation failed: %1").arg(filled.error().toString()));
        else
            m_cellStatus->setText(tr("Simulated approach and contact (screenshot)"));
        m_cellStatus->setVisible(true);
    }
    m_rawToggle->setChecked(true);
    setWindowSeconds(12);
    tick();
    refreshHealth();
}

} // namespace sc::ui
