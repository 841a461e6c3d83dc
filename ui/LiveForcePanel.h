#pragma once

#include "calibration/Expected.h"
#include "calibration/Wrench.h"
#include "core/learning/TuningProfile.h"
#include "core/live/CsvRecorder.h"
#include "core/live/GaugeHealth.h"
#include "core/live/LowPassFilter.h"
#include "core/live/TareStore.h"
#include "core/live/WrenchBuffer.h"
#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <QDateTime>

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;

namespace sc::ui {

class LockedReasonLabel;
namespace plots {
class PlotWidget;
}

/**
 * @brief The six axes live (issue 6): Fx, Fy, Fz, Mx, My, Mz over a rolling window of 1–60 s,
 * the profile's force thresholds, pause, tare (with its date, kept across restarts), the payload
 * taken off the readings (gripper and shaft mass and centre of mass; engineer level), a low-pass
 * filter, per-gauge health with the raw element voltages on demand, the sample rate and the
 * lost-sample counters, and recording to CSV.
 *
 * A 30 Hz display timer pulls from the WrenchBuffer (the cell's, or one given for tests) with
 * readFrom(); the panel never receives samples by signal, so a slow GUI can never hold the
 * sensor back. New samples are filtered once and folded into min/max buckets of window/300
 * seconds, so a tick costs the new samples plus 600 points per plot, whatever the window and
 * the rate (7 kHz × 60 s would otherwise be 420 000 points per plot per frame).
 */
class LiveForcePanel : public Panel
{
    Q_OBJECT
public:
    explicit LiveForcePanel(const AppContext &context, QWidget *parent = nullptr);
    ~LiveForcePanel() override;

    QString panelId() const override { return QStringLiteral("liveForces"); }
    QString title() const override { return tr("Live forces"); }
    /// Fills the buffer from the simulated cell's approach and contact when it is empty.
    void prepareScreenshot() override;

    /// @brief Reads @p buffer instead of the cell's (tests, benchmarks); null: none.
    void setBuffer(std::shared_ptr<core::live::WrenchBuffer> buffer);
    std::shared_ptr<core::live::WrenchBuffer> buffer() const { return m_buffer; }
    /// @brief Locks the payload group unless @p session may change the payload.
    void setSession(const core::access::Session &session) override;
    /// @brief Sends the payload in the group's fields (kg, mm) to the cell as the session's.
    void savePayload();

    /// @brief Threshold lines from the profile (Fx, Fy, Fz; moments have none).
    void setThresholds(const core::learning::TuningProfile &profile);

    void setWindowSeconds(int seconds);
    int windowSeconds() const { return m_windowS; }
    void setPaused(bool paused);
    bool isPaused() const { return m_paused; }
    /// @brief Kind and cutoff of the display filter; the sample rate is the measured one.
    calibration::Expected<void> setFilter(core::live::LowPassFilter::Kind kind, double cutoffHz);
    calibration::Expected<void> startRecording(const QString &path);
    void stopRecording();
    bool isRecording() const;

    /// @brief One display update now (the timer calls it at 30 Hz).
    void tick();

    /// Counters as shown.
    std::uint64_t samplesReceived() const { return m_received; }
    std::uint64_t linkLost() const { return m_linkLost; }
    std::uint64_t displaySkipped() const { return m_skipped; }
    double sampleRateHz() const { return m_rateHz; }
    /// Display updates run so far.
    int ticks() const { return m_tickCount; }
    /// The wrench last shown (filtered).
    calibration::Wrench latestWrench() const { return m_latest; }
    std::array<core::live::GaugeStatus, 6> gaugeStatus() const;

    static constexpr int kDisplayHz = 30;
    static constexpr int kBucketsPerWindow = 300;

protected:
    void showEvent(QShowEvent *event) override;

private:
    struct Bucket
    {
        qint64 key = 0;
        std::array<double, 6> min {};
        std::array<double, 6> max {};
    };

    void build();
    void connectCell();
    void rebuild();
    void fold(double timeS, const calibration::Wrench &w);
    void trim();
    void refreshPlots();
    void refreshValues(const core::live::WrenchSample &raw);
    void refreshRaw(const core::live::WrenchSample &raw);
    void refreshCounters();
    void refreshHealth();
    void refreshRecording();
    void refreshTare();
    void refreshAvailability();
    void applyFilterControls();
    void ensureFilterRate();
    void showTare(const calibration::Wrench &bias, const QDateTime &when, const QString &by);
    QGroupBox *buildPayloadGroup();
    void refreshPayload();
    void showPayload(const core::live::PayloadRecord &record);
    void updatePayloadButton();
    void toggleRecording();

    AppContext m_context;
    std::shared_ptr<core::live::WrenchBuffer> m_buffer;
    core::learning::TuningProfile m_profile;

    // Stream position and counters.
    std::uint64_t m_next = 0;
    std::uint64_t m_received = 0;
    std::uint64_t m_linkLost = 0;
    std::uint64_t m_skipped = 0;
    bool m_haveSequence = false;
    std::uint32_t m_lastSequence = 0;
    double m_rateHz = 0.0;
    double m_rateStartS = 0.0;
    std::uint64_t m_rateCount = 0;
    bool m_rateStarted = false;

    // Display state.
    int m_windowS = 10;
    bool m_paused = false;
    double m_bucketS = 10.0 / kBucketsPerWindow;
    std::deque<Bucket> m_buckets;
    double m_newestS = 0.0;
    calibration::Wrench m_latest;
    std::optional<core::live::WrenchSample> m_latestRaw;
    std::array<std::pair<double, double>, 6> m_yRange {};

    core::live::LowPassFilter::Kind m_filterKind = core::live::LowPassFilter::Kind::None;
    double m_filterCutoffHz = 20.0;
    double m_filterRateHz = 0.0;
    core::live::LowPassFilter m_filter;

    core::live::GaugeHealth m_health;
    std::vector<core::live::WrenchSample> m_healthRing;
    std::size_t m_healthPos = 0;
    std::array<core::live::GaugeElementHealth, 6> m_gauges {};
    std::array<bool, 6> m_drift {};
    int m_tickCount = 0;
    bool m_plotsStale = false; ///< data came in while the panel was hidden: draw at the next show
    bool m_lostHighlighted = false;
    std::array<std::optional<core::live::GaugeStatus>, 6> m_gaugeShown {}; ///< style sheets set last

    std::unique_ptr<core::live::CsvRecorder> m_recorder;
    QString m_recordError;

    // Widgets.
    std::array<plots::PlotWidget *, 6> m_plots {};
    std::array<QLabel *, 6> m_values {};
    std::array<QLabel *, 6> m_gaugeLabels {};
    std::array<QLabel *, 6> m_rawLabels {};
    QLabel *m_cellStatus = nullptr;
    QLabel *m_rate = nullptr;
    QLabel *m_lost = nullptr;
    QLabel *m_tareLabel = nullptr;
    QLabel *m_filterStatus = nullptr;
    QLabel *m_recordStatus = nullptr;
    QSpinBox *m_window = nullptr;
    QPushButton *m_pause = nullptr;
    QPushButton *m_tare = nullptr;
    QPushButton *m_rawToggle = nullptr;
    QPushButton *m_record = nullptr;
    QComboBox *m_filterKindBox = nullptr;
    QDoubleSpinBox *m_cutoff = nullptr;
    QGroupBox *m_rawGroup = nullptr;
    QGroupBox *m_payloadGroup = nullptr;
    QDoubleSpinBox *m_payloadMass = nullptr;
    std::array<QDoubleSpinBox *, 3> m_payloadCom {};
    QPushButton *m_payloadSave = nullptr;
    QLabel *m_payloadLabel = nullptr;
    LockedReasonLabel *m_payloadLock = nullptr;
    std::optional<core::access::Session> m_session; ///< the main window's; none: the database's startup
    QTimer *m_timer = nullptr;
};

} // namespace sc::ui
