#pragma once

#include "calibration/CalibrationSet.h"
#include "calibration/ElementFit.h"
#include "calibration/Expected.h"
#include "core/access/Session.h"
#include "core/storage/CalibrationStore.h"
#include "ui/AppContext.h"
#include "ui/BackgroundJob.h"
#include "ui/Panel.h"

#include <QStringList>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;
class QTableWidget;

namespace sc::ui::plots {
class PlotWidget;
}

namespace sc::ui {

class CalibrationPointsModel;
class LockedReasonLabel;

/**
 * @brief Per-element calibration of the wrist sensor's strain-gauge rods (thesis App. E): the
 * points of each element, the least-squares line and its statistics, outliers flagged, the
 * non-linearity judged against a tolerance, and acceptance into the database.
 *
 * Every edit (a cell, a pasted block, a ticked-off row, the tolerance) refits at once; the fit
 * is microseconds for a dozen points, so it runs on the GUI thread. Accepting checks the input
 * on the GUI thread and then writes on a worker thread with its own database connection (a
 * connection belongs to the thread that opened it; the GUI thread's is for short reads), so the
 * panel stays responsive however long the database takes — a busy writer, a slow disk, a large
 * document; the result arrives as calibrationAccepted() or calibrationAcceptFailed().
 *
 * The Accept button is locked below the technician level, with the reason shown next to it
 * (LockedReasonLabel); core refuses such an acceptance again.
 */
class ElementCalibrationPanel : public Panel
{
    Q_OBJECT
public:
    explicit ElementCalibrationPanel(const AppContext &context, QWidget *parent = nullptr);
    ~ElementCalibrationPanel() override;

    QString panelId() const override { return QStringLiteral("element-calibration"); }
    QString title() const override { return tr("Element calibration"); }
    /// Loads the shipped version 1 tables (Tables VI, VIII, X) and shows element 6, whose last
    /// row is flagged as an outlier.
    void prepareScreenshot() override;

    /// @brief Reads calibration CSV files; on error shows it and keeps the data shown before.
    calibration::Expected<void> loadCsvFiles(const QStringList &paths);
    /// @brief Loads the thesis tables shipped for sensor @p version (1 or 2).
    calibration::Expected<void> loadShippedTables(int version);
    /// @brief Replaces the current element's points with spreadsheet text (see
    /// CalibrationPointsModel::pasteText); on error shows it and keeps the points.
    calibration::Expected<void> pastePoints(const QString &text);
    /// @brief Shows element @p element (1..6) if it is loaded.
    void selectElement(int element);
    int currentElement() const { return m_element; }

    /// @brief The data as edited (loads in N).
    const calibration::CalibrationSet &calibrationSet() const { return m_set; }
    /// @brief The current fit of @p element, or nullopt (not loaded, or its points are invalid).
    std::optional<calibration::ElementFit> fit(int element) const;
    /// @brief The message shown for the last refused input (empty when none).
    QString errorText() const;

    /// @brief Starts storing the six element fits as the next calibration version of the serial
    /// typed in (CalibrationStore::accept, on a worker thread). Returns at once: an error when the
    /// input is incomplete (no database, no serial, a missing fit) or a store is still running;
    /// otherwise the outcome comes as calibrationAccepted() or calibrationAcceptFailed().
    calibration::Expected<void> acceptCalibration();
    /// @brief True while a calibration is being stored.
    bool isAccepting() const { return m_acceptJob->busy(); }
    /// @brief Writes both charts: `<basePath>-points.{png,svg}` and `<basePath>-residuals.{png,svg}`.
    calibration::Expected<QStringList> exportCharts(const QString &basePath);

    CalibrationPointsModel *pointsModel() const { return m_model; }

    /// @brief Who is logged in; acceptance is checked against it in core. Without one, the
    /// panel uses "access control off" when the database has no accounts, else an operator.
    void setSession(const core::access::Session &session) override;

Q_SIGNALS:
    /// @brief The fits were recomputed (after a load, an edit or an option change).
    void refitted();
    /// @brief A calibration was stored.
    void calibrationAccepted(qint64 id, int version);
    /// @brief Storing a calibration failed (refused by core or by the database).
    void calibrationAcceptFailed(const QString &message);

private:
    void buildUi();
    void setData(const calibration::CalibrationSet &set);
    void refitAll();
    void refitElement(int element);
    void onPointsEdited();
    void showElement();
    void updateStatistics();
    void updateCharts();
    void updateSummary();
    /// Widens the tables' pane to their columns, so that no header or value is cut.
    void fitTablesPane();
    void showError(const QString &message);
    void clearError();
    void chooseCsvFiles();
    void chooseExportPath();
    void confirmAndAccept();
    void acceptFinished(const calibration::Expected<core::storage::StoredCalibrationInfo> &stored);
    void updateAcceptButton();
    void pasteFromClipboard();
    void copyToClipboard();
    calibration::ElementSeries *currentSeries();

    AppContext m_context;
    std::optional<core::access::Session> m_session;
    calibration::CalibrationSet m_set;
    std::map<int, calibration::ElementFit> m_fits;
    std::map<int, QString> m_fitErrors; ///< why an element has no fit
    std::map<int, std::vector<int>> m_handExcluded; ///< rows unticked per element
    int m_element = 0;
    bool m_updating = false;

    CalibrationPointsModel *m_model = nullptr;
    QLabel *m_source = nullptr;
    QLabel *m_error = nullptr;
    QComboBox *m_elementSelector = nullptr;
    QComboBox *m_unitSelector = nullptr;
    QComboBox *m_shippedSelector = nullptr;
    QDoubleSpinBox *m_tolerance = nullptr;
    QDoubleSpinBox *m_outlierThreshold = nullptr;
    QCheckBox *m_excludeOutliers = nullptr;
    QTableView *m_table = nullptr;
    QWidget *m_tablesPane = nullptr;
    plots::PlotWidget *m_pointsPlot = nullptr;
    plots::PlotWidget *m_residualPlot = nullptr;
    QTableWidget *m_summary = nullptr;
    QLineEdit *m_serial = nullptr;
    QLineEdit *m_technician = nullptr;
    QLineEdit *m_notes = nullptr;
    QComboBox *m_geometrySelector = nullptr;
    QPushButton *m_accept = nullptr;
    LockedReasonLabel *m_acceptLock = nullptr;
    BackgroundJob *m_acceptJob = nullptr; ///< the store, on a worker thread of its own
    std::map<QString, QLabel *> m_stats;
};

} // namespace sc::ui
