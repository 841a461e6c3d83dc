#pragma once

#include "calibration/Expected.h"
#include "core/access/Session.h"
#include "core/assembly/AssemblyResult.h"
#include "ui/AppContext.h"
#include "ui/LearningCurveRun.h"
#include "ui/Panel.h"

#include <QStringList>
#include <QTimer>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;

namespace sc::ui {

namespace plots {
class PlotWidget;
}
class ExperienceGroup;

/**
 * @brief How the cell learns (issue 5, §7.3): per assembly the moves, the cycle time, GI_S and
 * GI_L (§7.3.2), the cumulative success rate and the size of the experience database; one run
 * drawn, a second one (another strategy, another stored run, or a CSV exported earlier)
 * overlaid for comparison; export as PNG / SVG (each plot) and CSV (the data).
 *
 * The curves come from the assembly history in the database (a short read on the GUI
 * connection, at construction and on refresh) and, while a batch runs, live from the cell's
 * assemblyFinished; the drawing is coalesced (kRedrawMs) so that a fast simulated batch does not
 * redraw per assembly.
 */
class LearningCurvesPanel : public Panel
{
    Q_OBJECT
public:
    static constexpr int kRedrawMs = 100;
    static constexpr int kScreenshotAssemblies = 20;
    static constexpr int kScreenshotTimeoutMs = 60000;

    explicit LearningCurvesPanel(const AppContext &context, QWidget *parent = nullptr);
    ~LearningCurvesPanel() override;

    QString panelId() const override { return QStringLiteral("learning-curves"); }
    QString title() const override { return tr("Learning curves"); }
    /// Loads the history; without one (and with a cell) runs a short learned batch and a short
    /// fixed batch on the same parts, so that the picture shows both strategies.
    void prepareScreenshot() override;
    void setSession(const core::access::Session &session) override;

    /// @brief Reloads the stored runs from the database (keeps the selection where it can).
    calibration::Expected<void> refresh();
    /// @brief Reads runs from a CSV exported earlier and overlays the first one.
    calibration::Expected<void> loadComparisonCsv(const QString &path);
    /// @brief Writes the drawn run (and the overlaid one) as LearningCurveCsv.
    calibration::Expected<void> exportCsv(const QString &path) const;
    /// @brief Writes every plot next to @p basePath: `<base>-<plot>.png` or `.svg` (the suffix
    /// of @p basePath chooses). Returns the files written.
    calibration::Expected<QStringList> exportImages(const QString &basePath);

    const std::vector<LearningCurveRun> &storedRuns() const { return m_stored; }
    const LearningCurveRun *primaryRun() const;
    const LearningCurveRun *comparisonRun() const;
    /// @brief Selects runs by key ("live", "db:<first assembly id>", "csv:<n>"; empty: none).
    bool selectPrimary(const QString &key);
    bool selectComparison(const QString &key);
    /// @brief The keys the run selector offers, in its order.
    QStringList runKeys() const;
    static QString keyOf(const LearningCurveRun &run, int csvIndex = 0);

Q_SIGNALS:
    /// @brief The plots were redrawn (after a refresh, a selection or live data).
    void curvesUpdated();

private:
    void buildUi();
    void onAssemblyFinished(const core::assembly::AssemblyResult &result);
    void rebuildSelectors();
    void scheduleRedraw();
    void redraw();
    void showSummary();
    const LearningCurveRun *runFor(const QString &key) const;
    QString newestStoredKey(const QString &strategy, bool sameStrategy) const;
    void setStatus(const QString &text, bool error = false);
    void chooseCsvToLoad();
    void chooseCsvToExport();
    void chooseImagesToExport();

    AppContext m_context;
    core::access::Session m_session;
    int m_excludeFirst = 15;
    std::vector<LearningCurveRun> m_stored;
    std::optional<LearningCurveRun> m_live;
    std::vector<LearningCurveRun> m_csv;
    bool m_updatingSelectors = false;
    QTimer m_redrawTimer;

    QLabel *m_status = nullptr;
    QLabel *m_summary = nullptr;
    QComboBox *m_primary = nullptr;
    QComboBox *m_compare = nullptr;
    QPushButton *m_refresh = nullptr;
    QPushButton *m_loadCsv = nullptr;
    QPushButton *m_exportCsv = nullptr;
    ExperienceGroup *m_experienceGroup = nullptr;
    QPushButton *m_exportImages = nullptr;
    plots::PlotWidget *m_moves = nullptr;
    plots::PlotWidget *m_cycle = nullptr;
    plots::PlotWidget *m_indices = nullptr;
    plots::PlotWidget *m_success = nullptr;
    plots::PlotWidget *m_experience = nullptr;
};

} // namespace sc::ui
