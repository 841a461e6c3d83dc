#pragma once

#include "core/access/Session.h"
#include "core/assembly/AssemblyResult.h"
#include "core/assembly/ProductionStatistics.h"
#include "core/learning/MoveRecord.h"
#include "core/learning/TaskPhase.h"
#include "core/session/BatchRequest.h"
#include "core/session/CellState.h"
#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <QDateTime>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace sc::ui {

/**
 * @brief The operator's page (issue 5): large touch-friendly Start / Stop / E-STOP / Reset, the
 * batch (size, seed, strategy, part; a fresh experience database only for engineers), the cell
 * state and task phase, and the production figures — cycles, successes, aborts by reason, last
 * / mean / mean + 3σ cycle time, first-time-through rate — with an alarm list.
 *
 * Every command goes to the CellSession and returns at once; the panel only reflects what the
 * worker reports. Without a cell (AppContext::cell null) it says "no cell" and disables the
 * run controls. The figures accumulate across batches until "Clear counters".
 */
class ProductionPanel : public Panel
{
    Q_OBJECT
public:
    static constexpr int kAlarmLimit = 500; ///< oldest alarms are dropped beyond this
    static constexpr int kScreenshotAssemblies = 20;
    static constexpr int kScreenshotTimeoutMs = 60000;

    explicit ProductionPanel(const AppContext &context, QWidget *parent = nullptr);
    ~ProductionPanel() override;

    QString panelId() const override { return QStringLiteral("production"); }
    QString title() const override { return tr("Production"); }
    /// Runs a short simulated batch (kScreenshotAssemblies) and waits for it (bounded).
    void prepareScreenshot() override;
    void setSession(const core::access::Session &session) override;

    /// @brief The batch the controls describe.
    core::session::BatchRequest request() const;
    const core::assembly::ProductionStatistics &statistics() const { return m_stats; }
    /// @brief The state last reported by the cell (Disconnected without one).
    core::session::CellState cellState() const { return m_state; }
    int alarmCount() const;
    /// @brief Zeroes the production figures (not the alarm list).
    void clearCounters();

Q_SIGNALS:
    /// @brief The figures changed (an assembly finished or the counters were cleared).
    void countersChanged();

private:
    enum class AlarmKind { Error, Abort, EStop, Fault, Stop };

    void buildUi();
    void start();
    void onStateChanged(core::session::CellState state, const QString &detail);
    void onPhaseChanged(core::learning::TaskPhase phase);
    void onMoveRecorded(const core::learning::MoveRecord &record);
    void onAssemblyFinished(const core::assembly::AssemblyResult &result);
    void onBatchFinished(int assemblies, int successes, const QString &reason);
    void addAlarm(AlarmKind kind, const QString &message);
    void updateControls();
    void showCounters();

    AppContext m_context;
    core::access::Session m_session;
    core::session::CellState m_state = core::session::CellState::Disconnected;
    core::assembly::ProductionStatistics m_stats;
    int m_batchDone = 0; ///< assemblies finished in the batch in progress
    int m_batchSize = 0; ///< 0: until stopped

    QLabel *m_banner = nullptr;
    QLabel *m_stateLabel = nullptr;
    QLabel *m_phaseLabel = nullptr;
    QLabel *m_batchLabel = nullptr;
    QPushButton *m_start = nullptr;
    QPushButton *m_stop = nullptr;
    QPushButton *m_eStop = nullptr;
    QPushButton *m_reset = nullptr;
    QSpinBox *m_batchSizeBox = nullptr;
    QSpinBox *m_seedBox = nullptr;
    QComboBox *m_strategy = nullptr;
    QComboBox *m_part = nullptr;
    QCheckBox *m_fresh = nullptr;
    QLabel *m_freshReason = nullptr;
    QLabel *m_cycles = nullptr;
    QLabel *m_successes = nullptr;
    QLabel *m_aborts = nullptr;
    QLabel *m_lastCycle = nullptr;
    QLabel *m_meanCycle = nullptr;
    QLabel *m_mean3Sigma = nullptr;
    QLabel *m_ftt = nullptr;
    QTableWidget *m_reasons = nullptr;
    QTableWidget *m_alarms = nullptr;
    QPushButton *m_clear = nullptr;
};

} // namespace sc::ui
