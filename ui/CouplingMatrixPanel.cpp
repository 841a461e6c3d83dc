#include "ui/CouplingMatrixPanel.h"

#include "calibration/ElementCsvReader.h"
#include "calibration/ElementFitter.h"
#include "calibration/LoadingSetReader.h"
#include "calibration/Units.h"
#include "ui/CalibrationDataDirectory.h"
#include "ui/HeatMapWidget.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace sc::ui {

namespace {

using calibration::Expected;
using calibration::makeError;
namespace units = calibration::units;

constexpr double kMinFontPoints = 10.0;
constexpr double kCrossTalkScalePctFs = 1.0;
constexpr int kCellPaddingPx = 10; ///< a table cell's margins and grid line
constexpr int kRowPaddingPx = 6;
const char *const kAxes[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

QString axisName(int axis)
{
    return QString::fromLatin1(kAxes[axis]);
}

QString axisUnit(int axis)
{
    return axis < 3 ? QStringLiteral("N") : QStringLiteral("N·m");
}

QStringList axisNames()
{
    QStringList out;
    for (int a = 0; a < 6; ++a)
        out << axisName(a);
    return out;
}

QStringList elementNames()
{
    QStringList out;
    for (int e = 1; e <= 6; ++e)
        out << QStringLiteral("E%1").arg(e);
    return out;
}

QString number(double v, int significant = 4)
{
    return std::isfinite(v) ? QString::number(v, 'g', significant) : QStringLiteral("—");
}

QTableWidgetItem *readOnlyItem(const QString &text, bool right = true)
{
    auto *item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    if (right)
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

/// Every row of @p t in view: squeezed into 800 px the six rows scrolled, two at a time. The
/// panel scrolls instead (buildUi). Again after headers of more lines are set.
void showAllRows(QTableWidget *t)
{
    if (t->rowCount() > 0)
        t->setMinimumHeight(t->rowCount() * (t->fontMetrics().height() + kRowPaddingPx)
                            + t->horizontalHeader()->sizeHint().height() + 2 * t->frameWidth());
}

QTableWidget *makeTable(QWidget *parent, const char *name, int rows, int columns)
{
    auto *t = new QTableWidget(rows, columns, parent);
    t->setObjectName(QString::fromLatin1(name));
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->verticalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    showAllRows(t);
    return t;
}

/// Fills a 6×6 table with a matrix: force rows as numbers, moment rows in their unit.
void fillMatrix(QTableWidget *table, const calibration::Matrix6 &m, int decimalsForce, int decimalsMoment)
{
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c)
            table->setItem(
                r, c, readOnlyItem(QString::number(m(r, c), 'f', r < 3 ? decimalsForce : decimalsMoment)));
}

QDoubleSpinBox *makeSpin(QWidget *parent, const char *name, double min, double max, int decimals,
                         const QString &suffix)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setObjectName(QString::fromLatin1(name));
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false); // recompute on a finished number, not on every keystroke
    return s;
}

const char *const kShippedGeometry[3] = {"", "sensor_v1_geometry.json", "sensor_v2_geometry.json"};
const QString kShippedLoadingSet = QStringLiteral("sensor_v2_loading_set.csv");

QStringList shippedTables(int version)
{
    if (version == 1)
        return {QStringLiteral("table_VI_v1_elements_1_2.csv"),
                QStringLiteral("table_VIII_v1_elements_3_4.csv"),
                QStringLiteral("table_X_v1_elements_5_6.csv")};
    return {QStringLiteral("table_VII_v2_elements_1_2.csv"), QStringLiteral("table_IX_v2_elements_3_4.csv"),
            QStringLiteral("table_XI_v2_elements_5_6.csv")};
}

} // namespace

CouplingMatrixPanel::CouplingMatrixPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
{
    setObjectName(panelId());
    QFont f = font();
    if (f.pointSizeF() < kMinFontPoints) {
        f.setPointSizeF(kMinFontPoints);
        setFont(f);
    }
    buildUi();
    // Start from the version 2 dimensions of Table IA so that the panel is never empty.
    calibration::ThesisGeometryParameters p;
    p.radiusM = units::mm(38.0);
    p.heightM = units::mm(34.6);
    p.offsetM = units::mm(9.0);
    p.rodLengthM = units::mm(40.0);
    p.rodAngleRad = units::deg(60.0);
    m_elementLimit->setValue(247.0); // Table IIA, per element
    m_elementResolution->setValue(0.12); // Table IIA, absolute uncertainty
    setParameters(p);
}

CouplingMatrixPanel::~CouplingMatrixPanel() = default;

void CouplingMatrixPanel::buildUi()
{
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("errorLabel"));
    m_error->setWordWrap(true);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("QLabel { color: #b00000; font-weight: bold; }"));
    m_error->hide();

    // Geometry editor.
    auto *geometryBox = new QGroupBox(tr("Geometry"), this);
    auto *geometryLayout = new QVBoxLayout(geometryBox);
    auto *sourceRow = new QHBoxLayout;
    auto *shipped = new QComboBox(geometryBox);
    shipped->setObjectName(QStringLiteral("shippedGeometrySelector"));
    shipped->addItem(tr("Thesis geometry…"), 0);
    shipped->addItem(tr("Sensor v1 (Table I)"), 1);
    shipped->addItem(tr("Sensor v2 (Table IA)"), 2);
    connect(shipped, &QComboBox::activated, this, [this, shipped](int index) {
        const int version = shipped->itemData(index).toInt();
        shipped->setCurrentIndex(0);
        if (version > 0)
            loadShippedGeometry(version);
    });
    auto *loadGeometry = new QPushButton(tr("Load JSON…"), geometryBox);
    loadGeometry->setObjectName(QStringLiteral("loadGeometryButton"));
    connect(loadGeometry, &QPushButton::clicked, this, &CouplingMatrixPanel::chooseGeometryFile);
    m_modeSelector = new QComboBox(geometryBox);
    m_modeSelector->setObjectName(QStringLiteral("geometryModeSelector"));
    m_modeSelector->addItem(tr("From R, H, d"), int(GeometryMode::Parameters));
    m_modeSelector->addItem(tr("Point by point"), int(GeometryMode::Points));
    connect(m_modeSelector, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (!m_updating)
            setGeometryMode(GeometryMode(m_modeSelector->itemData(index).toInt()));
    });
    sourceRow->addWidget(shipped);
    sourceRow->addWidget(loadGeometry);
    sourceRow->addWidget(m_modeSelector);
    geometryLayout->addLayout(sourceRow);
    m_geometryName = new QLabel(geometryBox);
    m_geometryName->setObjectName(QStringLiteral("geometryNameLabel"));
    m_geometryName->setWordWrap(true);
    // Two lines in half the panel, which a wrapped label's minimum height does not count: the
    // table under it would lose its last row to them.
    m_geometryName->setMinimumHeight(2 * m_geometryName->fontMetrics().lineSpacing());
    geometryLayout->addWidget(m_geometryName);

    const QString mm = QStringLiteral(" mm");
    m_radius = makeSpin(geometryBox, "radiusSpinBox", 1.0, 1000.0, 2, mm);
    m_height = makeSpin(geometryBox, "heightSpinBox", 0.1, 1000.0, 2, mm);
    m_offset = makeSpin(geometryBox, "offsetSpinBox", 0.0, 500.0, 2, mm);
    m_rodLength = makeSpin(geometryBox, "rodLengthSpinBox", 0.1, 2000.0, 2, mm);
    m_rodAngle = makeSpin(geometryBox, "rodAngleSpinBox", 1.0, 90.0, 2, QStringLiteral(" °"));
    m_elementLimit = makeSpin(geometryBox, "elementLimitSpinBox", 0.001, 1e6, 1, QStringLiteral(" N"));
    m_elementResolution
        = makeSpin(geometryBox, "elementResolutionSpinBox", 0.0001, 1e4, 4, QStringLiteral(" N"));
    m_radius->setToolTip(tr("R: radius of the attachment circle (App. A)"));
    m_height->setToolTip(tr("H: height between the attachment planes of the two plates"));
    m_offset->setToolTip(tr("d: offset of each rod of a pair from the pair's centre line"));
    m_rodLength->setToolTip(tr("L as printed; the points follow from R, H and d"));
    m_rodAngle->setToolTip(tr("Rod angle from the plate as printed; the points follow from R, H and d"));
    for (QDoubleSpinBox *s : {m_radius, m_height, m_offset, m_rodLength, m_rodAngle})
        connect(s, &QDoubleSpinBox::valueChanged, this, &CouplingMatrixPanel::onParameterEdited);
    for (QDoubleSpinBox *s : {m_elementLimit, m_elementResolution})
        connect(s, &QDoubleSpinBox::valueChanged, this, &CouplingMatrixPanel::onLimitsEdited);
    auto *form = new QGridLayout;
    form->addWidget(new QLabel(tr("R:"), geometryBox), 0, 0);
    form->addWidget(m_radius, 0, 1);
    form->addWidget(new QLabel(tr("H:"), geometryBox), 0, 2);
    form->addWidget(m_height, 0, 3);
    form->addWidget(new QLabel(tr("d:"), geometryBox), 1, 0);
    form->addWidget(m_offset, 1, 1);
    form->addWidget(new QLabel(tr("L:"), geometryBox), 1, 2);
    form->addWidget(m_rodLength, 1, 3);
    form->addWidget(new QLabel(tr("Angle:"), geometryBox), 2, 0);
    form->addWidget(m_rodAngle, 2, 1);
    form->addWidget(new QLabel(tr("Element limit:"), geometryBox), 3, 0);
    form->addWidget(m_elementLimit, 3, 1);
    form->addWidget(new QLabel(tr("Resolution:"), geometryBox), 3, 2);
    form->addWidget(m_elementResolution, 3, 3);
    geometryLayout->addLayout(form);
    m_implied = new QLabel(geometryBox);
    m_implied->setObjectName(QStringLiteral("impliedGeometryLabel"));
    m_implied->setWordWrap(true);
    m_implied->setMinimumHeight(2 * m_implied->fontMetrics().lineSpacing());
    geometryLayout->addWidget(m_implied);

    m_points = makeTable(geometryBox, "geometryPointsTable", 6, 6);
    // Two-line headers and columns no narrower than "-000.000": in half the panel, one-line
    // headers sized to their contents ran past the table's edge ("base z (mm" and "-34.6").
    m_points->setHorizontalHeaderLabels({tr("top x\n(mm)"), tr("top y\n(mm)"), tr("top z\n(mm)"),
                                         tr("base x\n(mm)"), tr("base y\n(mm)"), tr("base z\n(mm)")});
    m_points->setVerticalHeaderLabels(elementNames());
    const int column = m_points->fontMetrics().horizontalAdvance(QStringLiteral("-000.000")) + kCellPaddingPx;
    m_points->horizontalHeader()->setMinimumSectionSize(column);
    // The geometry's half of the splitter is at least that wide.
    m_points->setMinimumWidth(6 * column + m_points->verticalHeader()->sizeHint().width()
                              + 2 * m_points->frameWidth() + kCellPaddingPx);
    showAllRows(m_points);
    connect(m_points, &QTableWidget::itemChanged, this, [this](QTableWidgetItem *) {
        if (!m_updating)
            onPointEdited();
    });
    geometryLayout->addWidget(m_points, 1);

    // M, its conditioning and the per-axis figures.
    auto *matrixBox = new QGroupBox(tr("Coupling matrix M: wrench = M · element forces (Eq. 4.1)"), this);
    auto *matrixLayout = new QVBoxLayout(matrixBox);
    m_matrixTable = makeTable(matrixBox, "couplingMatrixTable", 6, 6);
    m_matrixTable->setHorizontalHeaderLabels(elementNames());
    m_matrixTable->setVerticalHeaderLabels({QStringLiteral("Fx (N/N)"), QStringLiteral("Fy (N/N)"),
                                            QStringLiteral("Fz (N/N)"), QStringLiteral("Mx (N·m/N)"),
                                            QStringLiteral("My (N·m/N)"), QStringLiteral("Mz (N·m/N)")});
    matrixLayout->addWidget(m_matrixTable, 1);
    m_condition = new QLabel(matrixBox);
    m_condition->setObjectName(QStringLiteral("conditionNumberLabel"));
    m_closedForm = new QLabel(matrixBox);
    m_closedForm->setObjectName(QStringLiteral("closedFormLabel"));
    m_closedForm->setWordWrap(true);
    matrixLayout->addWidget(m_condition);
    matrixLayout->addWidget(m_closedForm);
    m_axisTable = makeTable(matrixBox, "axisTable", 6, 4);
    m_axisTable->setHorizontalHeaderLabels(
        {tr("Range"), tr("Resolution"), tr("Thesis range"), tr("Thesis res.")});
    QStringList axisRows;
    for (int a = 0; a < 6; ++a)
        axisRows << QStringLiteral("%1 (%2)").arg(axisName(a), axisUnit(a));
    m_axisTable->setVerticalHeaderLabels(axisRows);
    matrixLayout->addWidget(m_axisTable, 1);

    // The loading-set check.
    auto *checkBox = new QGroupBox(tr("Assembled-sensor check (known loads)"), this);
    auto *checkLayout = new QVBoxLayout(checkBox);
    auto *checkButtons = new QHBoxLayout;
    auto *loadSet = new QPushButton(tr("Load loading set…"), checkBox);
    loadSet->setObjectName(QStringLiteral("loadLoadingSetButton"));
    connect(loadSet, &QPushButton::clicked, this, &CouplingMatrixPanel::chooseLoadingSetFile);
    auto *loadCal = new QPushButton(tr("Element fits from calibration…"), checkBox);
    loadCal->setObjectName(QStringLiteral("loadCalibrationButton"));
    connect(loadCal, &QPushButton::clicked, this, &CouplingMatrixPanel::chooseCalibrationFile);
    checkButtons->addWidget(loadSet);
    checkButtons->addWidget(loadCal);
    checkButtons->addStretch(1);
    checkLayout->addLayout(checkButtons);
    m_checkSource = new QLabel(tr("No loading set"), checkBox);
    m_checkSource->setObjectName(QStringLiteral("checkSourceLabel"));
    m_checkSource->setWordWrap(true);
    checkLayout->addWidget(m_checkSource);

    auto *tabs = new QTabWidget(checkBox);
    tabs->setObjectName(QStringLiteral("checkTabs"));
    auto *errorsPage = new QWidget(tabs);
    auto *errorsLayout = new QHBoxLayout(errorsPage);
    m_axisErrors = makeTable(errorsPage, "axisErrorTable", 6, 3);
    m_axisErrors->setHorizontalHeaderLabels(
        {tr("Full scale"), tr("Max error\n(% FS)"), tr("RMS error\n(% FS)")});
    m_axisErrors->setVerticalHeaderLabels(axisRows);
    m_crossTalk = new HeatMapWidget(QStringLiteral("crossTalkHeatMap"), errorsPage);
    m_crossTalk->setTitle(tr("Cross-talk (% FS of the reading axis); rows: loaded axis"));
    m_crossTalk->setLabels(axisNames(), axisNames());
    m_crossTalk->setLegendUnit(tr("% FS"));
    // Loaded axis = reading axis: that is the axis' own error, not cross-talk.
    m_crossTalk->setDiagonalLabel(tr("loaded axis itself (its error)"));
    errorsLayout->addWidget(m_axisErrors, 2);
    errorsLayout->addWidget(m_crossTalk, 3);
    tabs->addTab(errorsPage, tr("Errors and cross-talk"));

    m_loadingTable = makeTable(tabs, "loadingSetTable", 0, 13);
    m_loadingTable->setHorizontalHeaderLabels(
        {tr("Load (N)"), tr("dir x"), tr("dir y"), tr("dir z"), tr("x (mm)"), tr("y (mm)"), tr("z (mm)"),
         tr("V1 (V)"), tr("V2 (V)"), tr("V3 (V)"), tr("V4 (V)"), tr("V5 (V)"), tr("V6 (V)")});
    m_loadingTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_loadingTable->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    tabs->addTab(m_loadingTable, tr("Loading set"));

    auto *fittedPage = new QWidget(tabs);
    auto *fittedLayout = new QGridLayout(fittedPage);
    m_fittedSummary = new QLabel(fittedPage);
    m_fittedSummary->setObjectName(QStringLiteral("fittedMatrixLabel"));
    m_fittedSummary->setWordWrap(true);
    m_fittedTable = makeTable(fittedPage, "fittedMatrixTable", 6, 6);
    m_geometricTable = makeTable(fittedPage, "geometricMatrixTable", 6, 6);
    QStringList voltRows;
    for (int a = 0; a < 6; ++a)
        voltRows << QStringLiteral("%1 (%2/V)").arg(axisName(a), axisUnit(a));
    QStringList voltColumns;
    for (int e = 1; e <= 6; ++e)
        voltColumns << QStringLiteral("V%1").arg(e);
    for (QTableWidget *t : {m_fittedTable, m_geometricTable}) {
        t->setHorizontalHeaderLabels(voltColumns);
        t->setVerticalHeaderLabels(voltRows);
    }
    fittedLayout->addWidget(m_fittedSummary, 0, 0, 1, 2);
    fittedLayout->addWidget(new QLabel(tr("Fitted C (least squares)"), fittedPage), 1, 0);
    fittedLayout->addWidget(new QLabel(tr("Geometric C = M · diag(1/slope)"), fittedPage), 1, 1);
    fittedLayout->addWidget(m_fittedTable, 2, 0);
    fittedLayout->addWidget(m_geometricTable, 2, 1);
    tabs->addTab(fittedPage, tr("Fitted vs geometric"));
    checkLayout->addWidget(tabs, 1);

    auto *top = new QSplitter(Qt::Horizontal, this);
    top->addWidget(geometryBox);
    top->addWidget(matrixBox);
    top->setStretchFactor(0, 1);
    top->setStretchFactor(1, 1);
    auto *vertical = new QSplitter(Qt::Vertical, this);
    vertical->setObjectName(QStringLiteral("couplingMatrixSplitter"));
    vertical->addWidget(top);
    vertical->addWidget(checkBox);
    vertical->setStretchFactor(0, 3);
    vertical->setStretchFactor(1, 2);

    // Geometry, matrix and check do not fit 800 px with every table row shown: the page scrolls.
    auto *body = new QScrollArea(this);
    body->setObjectName(QStringLiteral("couplingMatrixScroll"));
    body->setFrameShape(QFrame::NoFrame);
    body->setWidgetResizable(true);
    body->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // the panel fits 1280 px across
    body->setWidget(vertical);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_error);
    layout->addWidget(body, 1);
}

void CouplingMatrixPanel::prepareScreenshot()
{
    loadShippedGeometry(2);
    // The loading set was generated from this calibration document (calibration/data/README.md).
    const QString calibrationFile
        = CalibrationDataDirectory::file(QStringLiteral("sensor_v2_calibration.json"));
    if (calibrationFile.isEmpty() || !loadCalibrationFile(calibrationFile))
        useShippedElementFits(2);
    const QString set = CalibrationDataDirectory::file(kShippedLoadingSet);
    if (!set.isEmpty())
        loadLoadingSetFile(set);
}

QString CouplingMatrixPanel::errorText() const
{
    return m_error->text();
}

void CouplingMatrixPanel::showError(const QString &message)
{
    m_error->setText(message);
    m_error->show();
}

void CouplingMatrixPanel::clearError()
{
    m_error->clear();
    m_error->hide();
}

Expected<void> CouplingMatrixPanel::loadGeometryFile(const QString &path)
{
    auto geometry = calibration::SensorGeometry::fromJsonFile(path);
    if (!geometry) {
        showError(tr("Cannot load the geometry: %1").arg(geometry.error().toString()));
        return geometry.error();
    }
    clearError();
    setGeometry(geometry.value());
    Q_EMIT statusMessage(tr("Geometry from %1").arg(QFileInfo(path).fileName())); // the bar is short
    return {};
}

Expected<void> CouplingMatrixPanel::loadShippedGeometry(int version)
{
    const QString name = QString::fromLatin1(kShippedGeometry[version == 1 ? 1 : 2]);
    const QString file = CalibrationDataDirectory::file(name);
    if (file.isEmpty()) {
        const auto error = makeError(
            tr("shipped geometry not found (looked in '%1')").arg(CalibrationDataDirectory::path()), name);
        showError(error.toString());
        return error;
    }
    return loadGeometryFile(file);
}

Expected<void> CouplingMatrixPanel::loadLoadingSetFile(const QString &path)
{
    auto set = calibration::LoadingSetReader::readFile(path);
    if (!set) {
        showError(tr("Cannot load the loading set: %1").arg(set.error().toString()));
        return set.error();
    }
    clearError();
    m_loadingSet = set.value();
    showLoadingSet();
    runCheck();
    return {};
}

Expected<void> CouplingMatrixPanel::loadCalibrationFile(const QString &path)
{
    auto doc = calibration::CalibrationDocument::loadFile(path);
    if (!doc) {
        showError(tr("Cannot load the calibration: %1").arg(doc.error().toString()));
        return doc.error();
    }
    if (doc->elements.size() != 6) {
        const auto error = makeError(
            tr("the check needs the six element fits; this calibration has %1").arg(doc->elements.size()),
            path);
        showError(error.toString());
        return error;
    }
    clearError();
    m_calibration = doc.value();
    m_calibrationSource = QFileInfo(path).fileName();
    runCheck();
    return {};
}

Expected<void> CouplingMatrixPanel::useShippedElementFits(int version)
{
    QStringList files;
    for (const QString &name : shippedTables(version)) {
        const QString file = CalibrationDataDirectory::file(name);
        if (file.isEmpty()) {
            const auto error = makeError(tr("shipped table not found"), name);
            showError(error.toString());
            return error;
        }
        files << file;
    }
    auto set = calibration::ElementCsvReader::readFiles(files);
    if (!set) {
        showError(tr("Cannot read the element tables: %1").arg(set.error().toString()));
        return set.error();
    }
    auto fits = calibration::ElementFitter::fitAll(set.value());
    if (!fits) {
        showError(tr("Cannot fit the element tables: %1").arg(fits.error().toString()));
        return fits.error();
    }
    calibration::CalibrationDocument doc;
    doc.elements = fits.value();
    doc.origin = QStringLiteral("elements+geometry");
    m_calibration = doc;
    m_calibrationSource = tr("fits of the thesis tables (sensor v%1)").arg(version);
    runCheck();
    return {};
}

void CouplingMatrixPanel::setParameters(const calibration::ThesisGeometryParameters &p)
{
    {
        const QSignalBlocker b1(m_radius), b2(m_height), b3(m_offset), b4(m_rodLength), b5(m_rodAngle);
        m_radius->setValue(units::toMm(p.radiusM));
        m_height->setValue(units::toMm(p.heightM));
        m_offset->setValue(units::toMm(p.offsetM));
        m_rodLength->setValue(units::toMm(p.rodLengthM));
        m_rodAngle->setValue(units::toDeg(p.rodAngleRad));
    }
    m_mode = GeometryMode::Parameters;
    updateModeWidgets();
    onParameterEdited();
}

void CouplingMatrixPanel::updateModeWidgets()
{
    {
        const QSignalBlocker blocker(m_modeSelector);
        m_modeSelector->setCurrentIndex(m_modeSelector->findData(int(m_mode)));
    }
    const bool parameters = m_mode == GeometryMode::Parameters;
    for (QDoubleSpinBox *s : {m_radius, m_height, m_offset, m_rodLength, m_rodAngle})
        s->setEnabled(parameters);
    m_points->setEditTriggers(parameters ? QAbstractItemView::NoEditTriggers
                                         : QAbstractItemView::DoubleClicked
                                      | QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);
}

void CouplingMatrixPanel::setGeometryMode(GeometryMode mode)
{
    m_mode = mode;
    updateModeWidgets();
    if (mode == GeometryMode::Parameters)
        onParameterEdited(); // back to the geometry the parameters describe
}

void CouplingMatrixPanel::onParameterEdited()
{
    if (m_updating)
        return;
    calibration::ThesisGeometryParameters p;
    p.radiusM = units::mm(m_radius->value());
    p.heightM = units::mm(m_height->value());
    p.offsetM = units::mm(m_offset->value());
    p.rodLengthM = units::mm(m_rodLength->value());
    p.rodAngleRad = units::deg(m_rodAngle->value());
    calibration::SensorGeometry g = calibration::SensorGeometry::fromParameters(p);
    g.setName(m_geometry.name());
    g.setSource(m_geometry.source());
    g.setReference(m_geometry.reference());
    g.setElementLimitN(m_elementLimit->value());
    g.setElementResolutionN(m_elementResolution->value());
    m_geometry = g;
    m_mode = GeometryMode::Parameters;
    clearError();
    recompute();
}

void CouplingMatrixPanel::onPointEdited()
{
    calibration::SensorGeometry::Points top {}, base {};
    for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) {
            const QTableWidgetItem *item = m_points->item(r, c);
            bool ok = false;
            const double v = item ? item->text().toDouble(&ok) : 0.0;
            if (!ok || !std::isfinite(v)) {
                showError(tr("Rod %1, %2: '%3' is not a number; the matrix keeps the last valid geometry")
                              .arg(r + 1)
                              .arg(m_points->horizontalHeaderItem(c)->text().replace(QLatin1Char('\n'),
                                                                                     QLatin1Char(' ')),
                                   item ? item->text() : QString()));
                return;
            }
            (c < 3 ? top : base)[std::size_t(r)](c % 3) = units::mm(v);
        }
    }
    auto g = calibration::SensorGeometry::fromPoints(top, base);
    if (!g) {
        showError(tr("Geometry refused: %1").arg(g.error().toString()));
        return;
    }
    g->setName(m_geometry.name());
    g->setSource(m_geometry.source());
    g->setReference(m_geometry.reference());
    g->setElementLimitN(m_elementLimit->value());
    g->setElementResolutionN(m_elementResolution->value());
    m_geometry = g.value();
    clearError();
    recompute();
}

void CouplingMatrixPanel::onLimitsEdited()
{
    if (m_updating)
        return;
    m_geometry.setElementLimitN(m_elementLimit->value());
    m_geometry.setElementResolutionN(m_elementResolution->value());
    showAxisTable();
    runCheck(); // the full scale of the check comes from the element limit
}

void CouplingMatrixPanel::setGeometry(const calibration::SensorGeometry &geometry)
{
    m_geometry = geometry;
    m_updating = true;
    {
        const QSignalBlocker b1(m_elementLimit), b2(m_elementResolution);
        m_elementLimit->setValue(geometry.elementLimitN());
        m_elementResolution->setValue(geometry.elementResolutionN());
    }
    if (const auto &p = geometry.parameters()) {
        const QSignalBlocker b1(m_radius), b2(m_height), b3(m_offset), b4(m_rodLength), b5(m_rodAngle);
        m_radius->setValue(units::toMm(p->radiusM));
        m_height->setValue(units::toMm(p->heightM));
        m_offset->setValue(units::toMm(p->offsetM));
        m_rodLength->setValue(units::toMm(p->rodLengthM));
        m_rodAngle->setValue(units::toDeg(p->rodAngleRad));
    }
    m_updating = false;
    // A geometry given point by point has no parameters to edit.
    m_mode = geometry.parameters() ? GeometryMode::Parameters : GeometryMode::Points;
    updateModeWidgets();
    recompute();
}

void CouplingMatrixPanel::recompute()
{
    m_matrix = calibration::CouplingMatrix::fromGeometry(m_geometry);
    showGeometryPoints();
    showMatrix();
    showAxisTable();
    Q_EMIT matrixUpdated();
    runCheck();
}

void CouplingMatrixPanel::showGeometryPoints()
{
    m_updating = true;
    for (int r = 0; r < 6; ++r) {
        const auto &t = m_geometry.topPoints()[std::size_t(r)];
        const auto &b = m_geometry.basePoints()[std::size_t(r)];
        for (int c = 0; c < 6; ++c) {
            const double v = units::toMm(c < 3 ? t(c) : b(c - 3));
            // Update in place: this runs inside the itemChanged of an edited cell, which must survive.
            QTableWidgetItem *item = m_points->item(r, c);
            if (!item) {
                item = new QTableWidgetItem;
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                m_points->setItem(r, c, item);
            }
            item->setText(QString::number(v, 'f', 3));
        }
    }
    m_updating = false;

    QString name = m_geometry.name().isEmpty() ? tr("Edited geometry") : m_geometry.name();
    if (!m_geometry.source().isEmpty())
        name += QStringLiteral(" — ") + m_geometry.source();
    m_geometryName->setText(name);
    if (m_geometry.parameters()) {
        const double impliedL = units::toMm(m_geometry.impliedRodLengthM());
        const double impliedAngle = units::toDeg(m_geometry.impliedRodAngleRad());
        const double printedL = m_rodLength->value();
        const double printedAngle = m_rodAngle->value();
        // R, H and d fix the points; L and the angle as printed are only checked against them.
        m_implied->setText(tr("R, H, d imply L = %1 mm (printed %2) and angle = %3 ° (printed %4)")
                               .arg(QString::number(impliedL, 'f', 2), QString::number(printedL, 'f', 2),
                                    QString::number(impliedAngle, 'f', 2),
                                    QString::number(printedAngle, 'f', 2)));
        // The same tolerances as a geometry file is read with.
        const bool off
            = std::abs(impliedL - printedL) > calibration::SensorGeometry::kRodLengthTolerance * printedL
            || std::abs(impliedAngle - printedAngle) > calibration::SensorGeometry::kRodAngleToleranceDeg;
        m_implied->setStyleSheet(off ? QStringLiteral("color: #b05000;") : QString());
    } else {
        m_implied->setText(tr("Rod lengths: %1 mm").arg([this] {
            QStringList l;
            for (int i = 0; i < 6; ++i)
                l << QString::number(units::toMm(m_geometry.rodLength(i)), 'f', 2);
            return l.join(QStringLiteral(", "));
        }()));
        m_implied->setStyleSheet({});
    }
}

void CouplingMatrixPanel::showMatrix()
{
    fillMatrix(m_matrixTable, m_matrix.matrix(), 4, 5);
    const double k = m_matrix.conditionNumber();
    m_condition->setText(tr("Condition number κ(M) = %1 (lengths in m); %2 with moments per mm; rank %3")
                             .arg(number(k), number(m_matrix.conditionNumberMillimetres()))
                             .arg(m_matrix.rank()));
    if (const auto &p = m_geometry.parameters(); p && m_mode == GeometryMode::Parameters) {
        const calibration::Matrix6 a50
            = calibration::CouplingMatrix::closedFormA50(*p, m_geometry.impliedRodLengthM());
        const double diff = (a50 - m_matrix.matrix()).cwiseAbs().maxCoeff();
        m_closedForm->setText(
            tr("Closed form A50 (App. A): largest difference %1 %2")
                .arg(number(diff, 3), diff < 1e-9 ? tr("— reproduced") : tr("— DIFFERENT")));
        m_closedForm->setStyleSheet(diff < 1e-9 ? QStringLiteral("color: #006000;")
                                                : QStringLiteral("color: #b00000;"));
    } else {
        m_closedForm->setText(tr("Closed form A50 applies to the thesis' parametric arrangement only"));
        m_closedForm->setStyleSheet({});
    }
}

void CouplingMatrixPanel::showAxisTable()
{
    const auto range = m_matrix.axisRange(m_geometry.elementLimitN());
    const auto resolution = m_matrix.axisResolution(m_geometry.elementResolutionN());
    const QJsonObject ref = m_geometry.reference();
    // Table III has the moments too; Tables II/IIA only the forces (and, for v1, resolutions).
    const QJsonObject refRange = ref.contains(QStringLiteral("table_III_axis_range"))
        ? ref.value(QStringLiteral("table_III_axis_range")).toObject()
        : ref.value(QStringLiteral("axis_range")).toObject();
    const QJsonObject refResolution = ref.contains(QStringLiteral("table_III_axis_resolution"))
        ? ref.value(QStringLiteral("table_III_axis_resolution")).toObject()
        : ref.value(QStringLiteral("axis_resolution")).toObject();
    for (int a = 0; a < 6; ++a) {
        m_axisTable->setItem(
            a, 0, readOnlyItem(range ? number(range.value()[std::size_t(a)]) : QStringLiteral("—")));
        m_axisTable->setItem(a, 1, readOnlyItem(number(resolution[std::size_t(a)], 3)));
        const QJsonValue r = refRange.value(axisName(a));
        const QJsonValue s = refResolution.value(axisName(a));
        m_axisTable->setItem(a, 2, readOnlyItem(r.isDouble() ? number(r.toDouble()) : QStringLiteral("—")));
        m_axisTable->setItem(a, 3,
                             readOnlyItem(s.isDouble() ? number(s.toDouble(), 3) : QStringLiteral("—")));
    }
    if (!range)
        m_axisTable->setToolTip(range.error().toString());
    else
        m_axisTable->setToolTip(
            tr("Range: load on that axis alone at which the most loaded element reaches the "
               "element limit. Resolution: Σ|M(axis, i)| · element resolution."));
}

void CouplingMatrixPanel::showLoadingSet()
{
    const auto &cases = m_loadingSet ? m_loadingSet->cases : std::vector<calibration::LoadCase> {};
    m_loadingTable->setRowCount(int(cases.size()));
    for (int r = 0; r < int(cases.size()); ++r) {
        const auto &c = cases[std::size_t(r)];
        m_loadingTable->setItem(r, 0, readOnlyItem(number(c.magnitudeN, 5)));
        for (int i = 0; i < 3; ++i) {
            m_loadingTable->setItem(r, 1 + i, readOnlyItem(QString::number(c.direction(i), 'f', 3)));
            m_loadingTable->setItem(r, 4 + i,
                                    readOnlyItem(QString::number(units::toMm(c.pointM(i)), 'f', 1)));
        }
        for (int e = 0; e < 6; ++e)
            m_loadingTable->setItem(r, 7 + e, readOnlyItem(QString::number(c.volts[std::size_t(e)], 'f', 4)));
        m_loadingTable->setVerticalHeaderItem(r, new QTableWidgetItem(QString::number(c.line)));
    }
}

void CouplingMatrixPanel::runCheck()
{
    m_check.reset();
    m_checkError.clear();
    if (m_loadingSet && m_calibration) {
        calibration::CalibrationDocument doc = *m_calibration;
        // The check is of the geometry shown here, with the element fits chosen.
        doc.geometry = m_geometry;
        doc.couplingMatrix = m_matrix.matrix();
        auto result = calibration::AssembledCheck::run(*m_loadingSet, doc);
        if (result)
            m_check = result.value();
        else
            m_checkError = result.error().toString();
    }
    showCheck();
    Q_EMIT checkUpdated();
}

void CouplingMatrixPanel::showCheck()
{
    QString source;
    if (!m_loadingSet)
        source = tr("No loading set loaded.");
    else
        source = tr("%1 load cases from %2.")
                     .arg(m_loadingSet->cases.size())
                     .arg(QFileInfo(m_loadingSet->sourceFile).fileName());
    source += QLatin1Char(' ')
        + (m_calibration ? tr("Element fits: %1.").arg(m_calibrationSource) : tr("No element fits chosen."));
    if (!m_checkError.isEmpty())
        source += QLatin1Char(' ') + tr("Check failed: %1").arg(m_checkError);
    else if (m_check)
        source += QLatin1Char(' ') + tr("Full scale from the %1.").arg(m_check->fullScaleSource);
    m_checkSource->setText(source);
    m_checkSource->setStyleSheet(m_checkError.isEmpty() ? QString() : QStringLiteral("color: #b00000;"));

    QList<QList<double>> crossTalk;
    for (int a = 0; a < 6; ++a) {
        QList<double> row;
        for (int b = 0; b < 6; ++b)
            row << (m_check ? m_check->crossTalkPctFs[std::size_t(a)][std::size_t(b)] : std::nan(""));
        crossTalk << row;
        const auto i = std::size_t(a);
        m_axisErrors->setItem(
            a, 0,
            readOnlyItem(m_check ? number(m_check->fullScale[i]) + QLatin1Char(' ') + axisUnit(a)
                                 : QStringLiteral("—")));
        m_axisErrors->setItem(
            a, 1,
            readOnlyItem(m_check ? QString::number(m_check->maxErrorPctFs[i], 'f', 2) : QStringLiteral("—")));
        m_axisErrors->setItem(
            a, 2,
            readOnlyItem(m_check ? QString::number(m_check->rmsErrorPctFs[i], 'f', 2) : QStringLiteral("—")));
    }
    m_crossTalk->setValues(crossTalk);
    // Red means 1 % FS or more, so that a good sensor's few hundredths do not look alarming.
    // The diagonal is each axis' own error, drawn apart: it does not stretch the scale.
    double largest = 0.0;
    for (int a = 0; a < int(crossTalk.size()); ++a)
        for (int b = 0; b < int(crossTalk[a].size()); ++b)
            if (a != b && std::isfinite(crossTalk[a][b]))
                largest = std::max(largest, std::abs(crossTalk[a][b]));
    m_crossTalk->setScaleMaximum(std::max(kCrossTalkScalePctFs, largest));

    if (m_check && m_check->fitted.possible) {
        const auto &fitted = m_check->fitted;
        fillMatrix(m_fittedTable, fitted.matrix, 2, 3);
        fillMatrix(m_geometricTable, fitted.geometric, 2, 3);
        m_fittedSummary->setText(
            tr("Fitted from %1 cases: rank %2, design condition %3; ‖C − C_geo‖/‖C_geo‖ = %4 %%. %5")
                .arg(m_check->cases.size())
                .arg(fitted.rank)
                .arg(number(fitted.conditionNumber))
                .arg(QString::number(fitted.relativeDifference * 100.0, 'f', 2), fitted.reason));
    } else {
        m_fittedTable->clearContents();
        m_geometricTable->clearContents();
        if (m_check)
            fillMatrix(m_geometricTable, m_check->fitted.geometric, 2, 3);
        m_fittedSummary->setText(m_check ? tr("No fitted matrix: %1").arg(m_check->fitted.reason)
                                         : tr("Load a loading set to fit a 6×6 matrix."));
    }
}

void CouplingMatrixPanel::chooseGeometryFile()
{
    const QString file
        = QFileDialog::getOpenFileName(this, tr("Load sensor geometry"), CalibrationDataDirectory::path(),
                                       tr("Geometry (*.json);;All files (*)"));
    if (!file.isEmpty())
        loadGeometryFile(file);
}

void CouplingMatrixPanel::chooseLoadingSetFile()
{
    const QString file
        = QFileDialog::getOpenFileName(this, tr("Load loading set"), CalibrationDataDirectory::path(),
                                       tr("CSV files (*.csv);;All files (*)"));
    if (!file.isEmpty())
        loadLoadingSetFile(file);
}

void CouplingMatrixPanel::chooseCalibrationFile()
{
    const QString file = QFileDialog::getOpenFileName(this, tr("Element fits from a calibration document"),
                                                      QString(), tr("Calibration (*.json);;All files (*)"));
    if (!file.isEmpty())
        loadCalibrationFile(file);
}

} // namespace sc::ui
