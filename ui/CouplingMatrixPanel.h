#pragma once

#include "calibration/AssembledCheck.h"
#include "calibration/CalibrationDocument.h"
#include "calibration/CouplingMatrix.h"
#include "calibration/Expected.h"
#include "calibration/LoadingSet.h"
#include "calibration/SensorGeometry.h"
#include "calibration/ThesisGeometryParameters.h"
#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableWidget;

namespace sc::ui {

class HeatMapWidget;

/**
 * @brief The assembled wrist sensor (Eq. 4.1, App. A, App. D, App. E power testing): the rods'
 * geometry — from the thesis parameters R, H, d, L and rod angle, or point by point — and the
 * coupling matrix M it gives, updated on every edit; M's condition number; each axis' range and
 * resolution next to the thesis' Tables II/IIA/III; and the check of a loading set of known
 * wrenches: per-axis error, cross-talk heat map and the least-squares 6×6 matrix against the
 * geometric one. Everything here is milliseconds of arithmetic, so it runs on the GUI thread.
 */
class CouplingMatrixPanel : public Panel
{
    Q_OBJECT
public:
    enum class GeometryMode { Parameters, Points };

    explicit CouplingMatrixPanel(const AppContext &context, QWidget *parent = nullptr);
    ~CouplingMatrixPanel() override;

    QString panelId() const override { return QStringLiteral("coupling-matrix"); }
    QString title() const override { return tr("Coupling matrix"); }
    /// Loads the shipped version 2 geometry, its calibration (element fits) and loading set.
    void prepareScreenshot() override;

    /// @brief Reads a geometry document; on error shows it and keeps the geometry shown.
    calibration::Expected<void> loadGeometryFile(const QString &path);
    /// @brief Loads the shipped geometry of sensor @p version (1: Table I, 2: Table IA).
    calibration::Expected<void> loadShippedGeometry(int version);
    /// @brief Reads a loading set CSV and runs the check; on error keeps the previous set.
    calibration::Expected<void> loadLoadingSetFile(const QString &path);
    /// @brief Uses the element fits of a calibration document for the check.
    calibration::Expected<void> loadCalibrationFile(const QString &path);
    /// @brief Uses the fits of the shipped element tables of sensor @p version for the check.
    calibration::Expected<void> useShippedElementFits(int version);

    /// @brief Generates the geometry from thesis parameters (switches to parameter mode).
    void setParameters(const calibration::ThesisGeometryParameters &parameters);
    void setGeometryMode(GeometryMode mode);
    GeometryMode geometryMode() const { return m_mode; }

    const calibration::SensorGeometry &geometry() const { return m_geometry; }
    const calibration::CouplingMatrix &matrix() const { return m_matrix; }
    const std::optional<calibration::CheckResult> &checkResult() const { return m_check; }
    /// @brief The message shown for the last refused input (empty when none).
    QString errorText() const;

Q_SIGNALS:
    /// @brief M (and the per-axis figures) were recomputed.
    void matrixUpdated();
    /// @brief The loading-set check was rerun (or cleared).
    void checkUpdated();

private:
    void buildUi();
    void onParameterEdited();
    void onPointEdited();
    void onLimitsEdited();
    void setGeometry(const calibration::SensorGeometry &geometry);
    void updateModeWidgets();
    void recompute();
    void runCheck();
    void showGeometryPoints();
    void showMatrix();
    void showAxisTable();
    void showLoadingSet();
    void showCheck();
    void showError(const QString &message);
    void clearError();
    void chooseGeometryFile();
    void chooseLoadingSetFile();
    void chooseCalibrationFile();

    AppContext m_context;
    GeometryMode m_mode = GeometryMode::Parameters;
    calibration::SensorGeometry m_geometry;
    calibration::CouplingMatrix m_matrix;
    std::optional<calibration::CalibrationDocument> m_calibration; ///< element fits for the check
    QString m_calibrationSource;
    std::optional<calibration::LoadingSet> m_loadingSet;
    std::optional<calibration::CheckResult> m_check;
    QString m_checkError;
    bool m_updating = false;

    QLabel *m_error = nullptr;
    QLabel *m_geometryName = nullptr;
    QComboBox *m_modeSelector = nullptr;
    QDoubleSpinBox *m_radius = nullptr;
    QDoubleSpinBox *m_height = nullptr;
    QDoubleSpinBox *m_offset = nullptr;
    QDoubleSpinBox *m_rodLength = nullptr;
    QDoubleSpinBox *m_rodAngle = nullptr;
    QDoubleSpinBox *m_elementLimit = nullptr;
    QDoubleSpinBox *m_elementResolution = nullptr;
    QLabel *m_implied = nullptr;
    QTableWidget *m_points = nullptr;
    QTableWidget *m_matrixTable = nullptr;
    QLabel *m_condition = nullptr;
    QLabel *m_closedForm = nullptr;
    QTableWidget *m_axisTable = nullptr;
    QLabel *m_checkSource = nullptr;
    QTableWidget *m_loadingTable = nullptr;
    QTableWidget *m_axisErrors = nullptr;
    HeatMapWidget *m_crossTalk = nullptr;
    QTableWidget *m_fittedTable = nullptr;
    QTableWidget *m_geometricTable = nullptr;
    QLabel *m_fittedSummary = nullptr;
};

} // namespace sc::ui
