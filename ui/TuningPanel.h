#pragma once

#include "calibration/Expected.h"
#include "core/access/Session.h"
#include "core/learning/TuningProfile.h"
#include "core/profiles/EdgeProposal.h"
#include "core/profiles/ProfileStore.h"
#include "core/profiles/ReplayResult.h"
#include "core/profiles/WhatIf.h"
#include "ui/AppContext.h"
#include "ui/BackgroundJob.h"
#include "ui/Panel.h"

#include <functional>
#include <memory>
#include <optional>

class QLabel;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;
class QComboBox;
class QDoubleSpinBox;
class QTableWidget;
class QTabWidget;

namespace sc::ui::plots {
class PlotWidget;
}

namespace sc::ui {

class TuningHistograms;
class TuningProfileForm;

/**
 * @brief The engineer's tuning panel (issue 7): edit a profile with live validation naming each
 * field, see the recorded readings per axis with the region edges drawn on them, replay the
 * recorded assemblies with the edited profile, propose edges from the readings and the noise
 * floor, diff against the active profile, save as a new version and activate.
 *
 * Saving and activating need the engineer level: with a lower session the buttons are disabled
 * and a label says why (core refuses anyway). Replay and proposals read the whole recording, so
 * they run on a thread of their own with their own database connection; saving, activating
 * and listing are short transactions on the GUI connection. What-if learning simulates on a
 * worker thread too (no database: nothing is stored).
 */
class TuningPanel : public Panel
{
    Q_OBJECT
public:
    explicit TuningPanel(const AppContext &context, QWidget *parent = nullptr);
    ~TuningPanel() override;

    QString panelId() const override { return QStringLiteral("tuning"); }
    QString title() const override { return tr("Tuning"); }
    /// With no recorded assemblies, runs 20 simulated ones into the database (assembly::Campaign),
    /// then replays synchronously, so that histograms, edges and results are drawn.
    void prepareScreenshot() override;
    void setSession(const core::access::Session &session) override;

    TuningProfileForm *form() const { return m_form; }
    TuningHistograms *histograms() const { return m_histograms; }
    /// @brief "field: message" for every problem of the profile as edited.
    QStringList validationMessages() const;
    /// @brief Puts @p profile into the editor.
    void loadProfile(const core::learning::TuningProfile &profile);
    /// @brief The active profile (as last read).
    const core::profiles::StoredProfile &activeProfile() const { return m_active; }
    /// @brief Rereads the stored profiles and the active one.
    void refreshStored();

    /// @brief Stores the edited profile as the next version of its name (engineer).
    calibration::Expected<core::profiles::StoredProfileInfo> saveNewVersion();
    /// @brief Activates the stored version chosen in the selector (engineer).
    calibration::Expected<core::profiles::StoredProfileInfo> activateSelected();
    /// @brief Fills the diff table: the active profile against the edited one.
    void showDiff();
    /// @brief Replays the recording with the edited profile (and the active one) on a worker.
    void startReplay();
    /// @brief Proposes edges from the recorded readings on a worker; they replace the edited edges.
    void startProposal();
    /// @brief Runs what-if learning on a worker: the edited and the active profile, each over the
    /// chosen number of simulated assemblies from an empty experience base, on the same seeded parts.
    void startWhatIf();
    const std::optional<core::profiles::WhatIfResult> &lastWhatIf() const { return m_whatIf; }
    /// @brief True while a worker runs.
    bool busy() const;
    const std::optional<core::profiles::ReplayResult> &lastReplay() const { return m_replay; }

Q_SIGNALS:
    void replayFinished(bool ok);
    void proposalFinished(bool ok);
    void whatIfFinished(bool ok);
    /// @brief A stored profile became the active one: the cell should run with it from the next batch.
    void profileActivated(const sc::core::learning::TuningProfile &profile);

protected:
    void showEvent(QShowEvent *event) override;

private:
    struct ReplayPair
    {
        core::profiles::ReplayResult candidate;
        core::profiles::ReplayResult active;
    };

    void buildUi();
    void onEdited();
    void updateAccess();
    void applyReplay(const ReplayPair &pair);
    void applyProposal(const core::profiles::EdgeProposal &proposal);
    void applyWhatIf(const core::profiles::WhatIfResult &result);
    void showError(const QString &message);
    void chooseFileToLoad();
    void chooseFileToSave();
    void selectStored(int index);
    /// Runs @p work on m_job with the worker buttons off; @p done gets its result on the GUI thread.
    template<typename Result>
    void runInBackground(std::function<Result(const core::device::CancelToken &)> work,
                         std::function<void(const Result &)> done);

    AppContext m_context;
    core::access::Session m_session;
    core::profiles::StoredProfile m_active;
    core::learning::TuningProfile m_loaded; ///< as last loaded or saved: the form is edited when it differs
    std::optional<core::profiles::ReplayResult> m_replay;
    std::optional<core::profiles::WhatIfResult> m_whatIf;
    BackgroundJob *m_job = nullptr; ///< replay, proposal and what-if, one at a time
    bool m_shownOnce = false;

    TuningProfileForm *m_form = nullptr;
    TuningHistograms *m_histograms = nullptr;
    QComboBox *m_selector = nullptr;
    QLabel *m_activeLabel = nullptr;
    QLabel *m_accessLabel = nullptr;
    QLabel *m_errorLabel = nullptr;
    QLabel *m_validationSummary = nullptr;
    QListWidget *m_validationList = nullptr;
    QPushButton *m_saveVersion = nullptr;
    QPushButton *m_activate = nullptr;
    QPushButton *m_replayButton = nullptr;
    QPushButton *m_proposeButton = nullptr;
    QDoubleSpinBox *m_proposeK = nullptr;
    QPushButton *m_diffButton = nullptr;
    QTabWidget *m_results = nullptr;
    QTableWidget *m_replayTable = nullptr;
    QLabel *m_replaySummary = nullptr;
    QPlainTextEdit *m_reasoning = nullptr;
    QTableWidget *m_diffTable = nullptr;
    QLabel *m_diffSummary = nullptr;
    QPushButton *m_whatIfButton = nullptr;
    QSpinBox *m_whatIfAssemblies = nullptr;
    QSpinBox *m_whatIfSeed = nullptr;
    QLabel *m_whatIfSummary = nullptr;
    plots::PlotWidget *m_whatIfPlot = nullptr;
};

} // namespace sc::ui
