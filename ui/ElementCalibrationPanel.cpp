#include "ui/ElementCalibrationPanel.h"

#include "calibration/CalibrationDocument.h"
#include "calibration/ElementCsvReader.h"
#include "calibration/ElementFitter.h"
#include "calibration/Units.h"
#include "core/access/AccountStore.h"
#include "ui/CalibrationDataDirectory.h"
#include "ui/CalibrationPointsModel.h"
#include "ui/LockedReasonLabel.h"
#include "ui/plots/PlotWidget.h"

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollBar>
#include <QShortcut>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace sc::ui {

namespace {

using calibration::Expected;
using calibration::makeError;
using plots::PlotWidget;
using plots::SeriesStyle;

constexpr double kDefaultTolerancePctFs = 1.0; // issue 3: default non-linearity tolerance
constexpr double kDefaultOutlierThreshold = 3.0;
constexpr double kMinFontPoints = 10.0;

// Legend entries: one word each, so that all of them fit under a chart a third of the room wide
// at 1280 × 800 ("Outlier residuals" was cut to "Outlier re..."). The axes say what is plotted.
const QString kPoints = QStringLiteral("Loading");
const QString kUnloading = QStringLiteral("Unloading");
const QString kExcluded = QStringLiteral("Excluded");
const QString kOutliers = QStringLiteral("Outliers");
const QString kFitLine = QStringLiteral("Fit");
const QString kResiduals = QStringLiteral("Residuals");
const QString kResidualOutliers = QStringLiteral("Outliers");

/// The shipped thesis tables per sensor version (App. E, Tables VI–XI).
QStringList shippedTables(int version)
{
    if (version == 1)
        return {QStringLiteral("table_VI_v1_elements_1_2.csv"),
                QStringLiteral("table_VIII_v1_elements_3_4.csv"),
                QStringLiteral("table_X_v1_elements_5_6.csv")};
    return {QStringLiteral("table_VII_v2_elements_1_2.csv"), QStringLiteral("table_IX_v2_elements_3_4.csv"),
            QStringLiteral("table_XI_v2_elements_5_6.csv")};
}

QString number(double v, int significant = 5)
{
    return std::isfinite(v) ? QString::number(v, 'g', significant) : QStringLiteral("—");
}

QString rowList(const std::vector<int> &rows)
{
    QStringList out;
    for (int r : rows)
        out << QString::number(r + 1); // the table's row numbers are 1-based
    return out.join(QStringLiteral(", "));
}

/// The width that shows every column of @p table whole, with room for a vertical scroll bar.
int fullWidth(QTableView *table)
{
    table->resizeColumnsToContents(); // now, not at the next layout: the width is needed now
    int width = 2 * table->frameWidth() + table->verticalScrollBar()->sizeHint().width()
        + table->horizontalHeader()->length();
    if (!table->verticalHeader()->isHidden())
        width += table->verticalHeader()->sizeHint().width();
    return width;
}

} // namespace

ElementCalibrationPanel::ElementCalibrationPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
{
    setObjectName(panelId());
    QFont f = font();
    if (f.pointSizeF() < kMinFontPoints) {
        f.setPointSizeF(kMinFontPoints);
        setFont(f);
    }
    m_model = new CalibrationPointsModel(this);
    m_acceptJob = new BackgroundJob(this);
    m_acceptJob->setObjectName(QStringLiteral("calibration-accept"));
    buildUi();
    connect(m_model, &CalibrationPointsModel::pointsEdited, this, &ElementCalibrationPanel::onPointsEdited);
    showElement();
    // Until the main window gives a session, lock as the database implies (no accounts: access
    // control is off; accounts: nobody is logged in, an operator).
    if (m_context.database) {
        auto startup = core::access::AccountStore(*m_context.database).startupSession();
        m_acceptLock->setSession(startup ? startup.value() : core::access::Session::anonymousOperator());
    }
    updateAcceptButton();
}

ElementCalibrationPanel::~ElementCalibrationPanel()
{
    // A store in progress finishes (it is one short transaction); the wait for it is bounded
    // (BackgroundJob::kStopWaitMs) and its result is dropped.
    m_acceptJob->stop();
}

void ElementCalibrationPanel::setSession(const core::access::Session &session)
{
    m_session = session;
    m_acceptLock->setSession(session);
    updateAcceptButton();
}

void ElementCalibrationPanel::updateAcceptButton()
{
    m_accept->setEnabled(m_context.database != nullptr && m_acceptLock->allowed() && !isAccepting());
    m_accept->setText(isAccepting() ? tr("Storing…") : tr("Accept calibration"));
    if (!m_context.database)
        m_accept->setToolTip(tr("No database is open"));
    else if (!m_acceptLock->allowed())
        m_accept->setToolTip(m_acceptLock->text());
    else
        m_accept->setToolTip(tr("Store the six element fits as a new calibration version"));
}

void ElementCalibrationPanel::buildUi()
{
    // Inputs row: where the data came from, and the choices the fit depends on.
    auto *loadButton = new QPushButton(tr("Load CSV…"), this);
    loadButton->setObjectName(QStringLiteral("loadCsvButton"));
    connect(loadButton, &QPushButton::clicked, this, &ElementCalibrationPanel::chooseCsvFiles);

    m_shippedSelector = new QComboBox(this);
    m_shippedSelector->setObjectName(QStringLiteral("shippedTablesSelector"));
    m_shippedSelector->addItem(tr("Thesis tables…"), 0);
    m_shippedSelector->addItem(tr("Sensor v1 (Tables VI, VIII, X)"), 1);
    m_shippedSelector->addItem(tr("Sensor v2 (Tables VII, IX, XI)"), 2);
    connect(m_shippedSelector, &QComboBox::activated, this, [this](int index) {
        const int version = m_shippedSelector->itemData(index).toInt();
        m_shippedSelector->setCurrentIndex(0);
        if (version > 0)
            loadShippedTables(version);
    });

    m_source = new QLabel(tr("No data loaded"), this);
    m_source->setObjectName(QStringLiteral("sourceLabel"));
    m_source->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_elementSelector = new QComboBox(this);
    m_elementSelector->setObjectName(QStringLiteral("elementSelector"));
    m_elementSelector->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_elementSelector->setMinimumContentsLength(9);
    connect(m_elementSelector, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_updating || index < 0)
            return;
        m_element = m_elementSelector->itemData(index).toInt();
        showElement();
    });

    m_unitSelector = new QComboBox(this);
    m_unitSelector->setObjectName(QStringLiteral("loadUnitSelector"));
    m_unitSelector->addItems({QStringLiteral("N"), QStringLiteral("kgf"), QStringLiteral("lbf")});
    m_unitSelector->setToolTip(tr("Unit of the load column and the chart's load axis (fits are in SI)"));
    connect(m_unitSelector, &QComboBox::currentTextChanged, this, [this](const QString &unit) {
        m_model->setLoadUnit(unit);
        updateCharts();
    });

    m_tolerance = new QDoubleSpinBox(this);
    m_tolerance->setObjectName(QStringLiteral("toleranceSpinBox"));
    m_tolerance->setRange(0.01, 100.0);
    m_tolerance->setDecimals(2);
    m_tolerance->setSingleStep(0.1);
    m_tolerance->setValue(kDefaultTolerancePctFs);
    m_tolerance->setSuffix(tr(" % FS"));
    m_tolerance->setToolTip(
        tr("Largest deviation from the line allowed, in % of the element's full-scale output"));
    connect(m_tolerance, &QDoubleSpinBox::valueChanged, this, [this] { refitAll(); });

    m_outlierThreshold = new QDoubleSpinBox(this);
    m_outlierThreshold->setObjectName(QStringLiteral("outlierThresholdSpinBox"));
    m_outlierThreshold->setRange(1.0, 20.0);
    m_outlierThreshold->setDecimals(1);
    m_outlierThreshold->setSingleStep(0.5);
    m_outlierThreshold->setValue(kDefaultOutlierThreshold);
    m_outlierThreshold->setPrefix(tr("|t| > "));
    m_outlierThreshold->setToolTip(
        tr("A point is an outlier when its externally studentised residual exceeds this"));
    connect(m_outlierThreshold, &QDoubleSpinBox::valueChanged, this, [this] { refitAll(); });

    m_excludeOutliers = new QCheckBox(tr("Refit without outliers"), this);
    m_excludeOutliers->setObjectName(QStringLiteral("excludeOutliersCheck"));
    connect(m_excludeOutliers, &QCheckBox::toggled, this, [this] { refitAll(); });

    auto *firstRow = new QHBoxLayout;
    auto *inputs = firstRow;
    inputs->addWidget(loadButton);
    inputs->addWidget(m_shippedSelector);
    inputs->addSpacing(12);
    inputs->addWidget(new QLabel(tr("Element:"), this));
    inputs->addWidget(m_elementSelector);
    inputs->addWidget(new QLabel(tr("Load unit:"), this));
    inputs->addWidget(m_unitSelector);
    inputs->addStretch(1);
    // The judging rules on a row of their own: on one row with the inputs it was wider than a
    // 1280 px window.
    auto *rules = new QHBoxLayout;
    inputs = rules;
    inputs->addWidget(new QLabel(tr("Tolerance:"), this));
    inputs->addWidget(m_tolerance);
    inputs->addWidget(new QLabel(tr("Outlier:"), this));
    inputs->addWidget(m_outlierThreshold);
    inputs->addWidget(m_excludeOutliers);
    inputs->addStretch(1);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("errorLabel"));
    m_error->setWordWrap(true);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("QLabel { color: #b00000; font-weight: bold; }"));
    m_error->hide();

    // Left: the points.
    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("pointsTable"));
    m_table->setModel(m_model);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed
                             | QAbstractItemView::AnyKeyPressed);
    auto *pasteShortcut = new QShortcut(QKeySequence::Paste, m_table, nullptr, nullptr, Qt::WidgetShortcut);
    connect(pasteShortcut, &QShortcut::activated, this, &ElementCalibrationPanel::pasteFromClipboard);
    auto *copyShortcut = new QShortcut(QKeySequence::Copy, m_table, nullptr, nullptr, Qt::WidgetShortcut);
    connect(copyShortcut, &QShortcut::activated, this, &ElementCalibrationPanel::copyToClipboard);

    auto *paste = new QPushButton(tr("Paste"), this);
    paste->setObjectName(QStringLiteral("pasteButton"));
    paste->setToolTip(tr("Replace the points with tab-separated rows from a spreadsheet: load, output (V)"));
    connect(paste, &QPushButton::clicked, this, &ElementCalibrationPanel::pasteFromClipboard);
    auto *add = new QPushButton(tr("Add point"), this);
    add->setObjectName(QStringLiteral("addPointButton"));
    connect(add, &QPushButton::clicked, this, [this] {
        const auto &s = m_model->series();
        const double load = s.loadsN.empty() ? 0.0 : s.loadsN.back() + 10.0;
        m_model->appendLoadingPoint(load, s.volts.empty() ? 0.0 : s.volts.back());
        m_table->scrollToBottom();
    });
    auto *remove = new QPushButton(tr("Remove point"), this);
    remove->setObjectName(QStringLiteral("removePointButton"));
    connect(remove, &QPushButton::clicked, this, [this] {
        const QModelIndex current = m_table->currentIndex();
        if (current.isValid())
            m_model->removePoint(current.row());
    });
    auto *tableButtons = new QHBoxLayout;
    tableButtons->addWidget(paste);
    tableButtons->addWidget(add);
    tableButtons->addWidget(remove);
    tableButtons->addStretch(1);

    auto *left = new QWidget(this);
    m_tablesPane = left;
    auto *leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_table, 3);
    leftLayout->addLayout(tableButtons);

    // Middle: the charts.
    m_pointsPlot = new PlotWidget(QStringLiteral("calibrationPlot"), this);
    m_pointsPlot->addSeries(kFitLine, SeriesStyle::Line, QColor(0x00, 0x72, 0xB2));
    m_pointsPlot->addSeries(kPoints, SeriesStyle::Scatter, QColor(0x00, 0x00, 0x00));
    m_pointsPlot->addSeries(kUnloading, SeriesStyle::Scatter, QColor(0xE6, 0x9F, 0x00));
    m_pointsPlot->addSeries(kExcluded, SeriesStyle::Scatter, QColor(0xB0, 0xB0, 0xB0));
    m_pointsPlot->addSeries(kOutliers, SeriesStyle::Outlier);
    // Up to five entries: a row under a chart 266 px wide cut them to "Lo...". A rising line
    // leaves the top left corner empty (updateCharts moves the legend for a falling one).
    m_pointsPlot->setLegendInside(Qt::AlignTop | Qt::AlignLeft);
    m_residualPlot = new PlotWidget(QStringLiteral("residualPlot"), this);
    m_residualPlot->addSeries(kResiduals, SeriesStyle::Scatter, QColor(0x00, 0x00, 0x00));
    m_residualPlot->addSeries(kResidualOutliers, SeriesStyle::Outlier);
    // Title and y axis say that the points are residuals; the legend needs its room for the
    // tolerance band and the outliers (three entries were cut in a chart 266 px wide).
    m_residualPlot->setSeriesInLegend(kResiduals, false);
    m_residualPlot->setReferenceLine(QStringLiteral("zero"), Qt::Horizontal, 0.0, QColor(0x70, 0x70, 0x70));
    auto *middle = new QWidget(this);
    auto *middleLayout = new QVBoxLayout(middle);
    middleLayout->setContentsMargins(0, 0, 0, 0);
    middleLayout->addWidget(m_pointsPlot, 3);
    middleLayout->addWidget(m_residualPlot, 2);

    // Right: statistics, the summary of all elements, acceptance.
    auto *statsBox = new QGroupBox(tr("Fit of the selected element"), this);
    auto *statsForm = new QFormLayout(statsBox);
    auto addStat = [&](const char *name, const QString &label) {
        auto *value = new QLabel(QStringLiteral("—"), statsBox);
        value->setObjectName(QString::fromLatin1(name));
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        QFont bold = value->font();
        bold.setBold(true);
        value->setFont(bold);
        statsForm->addRow(label, value);
        m_stats[QString::fromLatin1(name)] = value;
    };
    addStat("slopeValue", tr("Slope:"));
    addStat("interceptValue", tr("Intercept:"));
    addStat("r2Value", tr("R²:"));
    addStat("standardErrorValue", tr("Standard error:"));
    addStat("maxDeviationValue", tr("Max deviation:"));
    addStat("fullScaleValue", tr("Full scale:"));
    addStat("hysteresisValue", tr("Hysteresis:"));
    addStat("pointsUsedValue", tr("Points in fit:"));
    addStat("outliersValue", tr("Outliers:"));
    addStat("toleranceVerdict", tr("Non-linearity:"));

    m_summary = new QTableWidget(0, 6, this);
    m_summary->setObjectName(QStringLiteral("elementSummaryTable"));
    m_summary->setHorizontalHeaderLabels({tr("Element"), tr("Slope\n(V/N)"), tr("R²"), tr("Max dev.\n(% FS)"),
                                          tr("Outlier\nrows"), tr("Within\ntol.")});
    m_summary->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_summary->verticalHeader()->hide();
    m_summary->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_summary->setSelectionBehavior(QAbstractItemView::SelectRows);
    connect(m_summary, &QTableWidget::cellClicked, this, [this](int row, int) {
        if (auto *item = m_summary->item(row, 0))
            selectElement(item->data(Qt::UserRole).toInt());
    });

    auto *acceptBox = new QGroupBox(tr("Accept"), this);
    auto *acceptForm = new QFormLayout(acceptBox);
    m_serial = new QLineEdit(acceptBox);
    m_serial->setObjectName(QStringLiteral("sensorSerialEdit"));
    m_serial->setPlaceholderText(tr("e.g. WS-V2-001"));
    m_technician = new QLineEdit(acceptBox);
    m_technician->setObjectName(QStringLiteral("technicianEdit"));
    m_notes = new QLineEdit(acceptBox);
    m_notes->setObjectName(QStringLiteral("notesEdit"));
    m_accept = new QPushButton(tr("Accept calibration"), acceptBox);
    m_accept->setObjectName(QStringLiteral("acceptButton"));
    m_acceptLock = new LockedReasonLabel(core::access::Permission::AcceptCalibration, acceptBox);
    m_acceptLock->setObjectName(QStringLiteral("acceptLockedReason"));
    connect(m_accept, &QPushButton::clicked, this, &ElementCalibrationPanel::confirmAndAccept);
    auto *exportButton = new QPushButton(tr("Export charts…"), acceptBox);
    exportButton->setObjectName(QStringLiteral("exportChartsButton"));
    connect(exportButton, &QPushButton::clicked, this, &ElementCalibrationPanel::chooseExportPath);
    acceptForm->addRow(tr("Sensor serial:"), m_serial);
    acceptForm->addRow(tr("Technician:"), m_technician);
    m_geometrySelector = new QComboBox(acceptBox);
    m_geometrySelector->setObjectName(QStringLiteral("acceptGeometrySelector"));
    m_geometrySelector->addItem(tr("none (element fits only)"), 0);
    m_geometrySelector->addItem(tr("Sensor v1 (Table I)"), 1);
    m_geometrySelector->addItem(tr("Sensor v2 (Table IA)"), 2);
    m_geometrySelector->setToolTip(tr("The rods' geometry stored with the fits, so that the cell can turn "
                                      "voltages into a wrench (coupling matrix M)"));
    acceptForm->addRow(tr("Notes:"), m_notes);
    acceptForm->addRow(tr("Geometry:"), m_geometrySelector);
    auto *acceptButtons = new QHBoxLayout;
    acceptButtons->addWidget(m_accept);
    acceptButtons->addWidget(exportButton);
    acceptForm->addRow(acceptButtons);
    acceptForm->addRow(m_acceptLock);

    // The summary shares the tables' pane, which is made as wide as their columns
    // (fitTablesPane): beside the statistics it was cut to "Outl" in a third of the panel.
    // As tall as its six rows: the points table above takes the rest of the height.
    m_summary->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_summary->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    leftLayout->addWidget(m_summary, 0);

    auto *right = new QWidget(this);
    auto *rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(statsBox);
    rightLayout->addWidget(acceptBox);
    rightLayout->addStretch(1);

    auto *splitter = new QSplitter(Qt::Horizontal, this);
    splitter->setObjectName(QStringLiteral("elementCalibrationSplitter"));
    splitter->addWidget(left);
    splitter->addWidget(middle);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    splitter->setStretchFactor(2, 0);
    splitter->setChildrenCollapsible(false);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(firstRow);
    layout->addLayout(rules);
    layout->addWidget(m_source);
    layout->addWidget(m_error);
    layout->addWidget(splitter, 1);
}

void ElementCalibrationPanel::prepareScreenshot()
{
    // Version 1, element 6: real data with the one point the rule flags (Table X, last row).
    if (auto ok = loadShippedTables(1); ok) {
        selectElement(6);
        m_table->scrollToBottom(); // the flagged point is the last row
    }
}

Expected<void> ElementCalibrationPanel::loadCsvFiles(const QStringList &paths)
{
    if (paths.isEmpty())
        return makeError(tr("no file chosen"));
    auto set = paths.size() == 1 ? calibration::ElementCsvReader::readFile(paths.first())
                                 : calibration::ElementCsvReader::readFiles(paths);
    if (!set) {
        // The data shown before stays: a bad file must not cost the technician their work.
        showError(tr("Cannot load: %1").arg(set.error().toString()));
        Q_EMIT statusMessage(set.error().toString());
        return set.error();
    }
    clearError();
    setData(set.value());
    // The status bar is short and shared: file names, not paths (the source line lists them all).
    Q_EMIT statusMessage(paths.size() == 1 ? tr("Loaded %1").arg(QFileInfo(paths.first()).fileName())
                                           : tr("Loaded %n calibration file(s)", nullptr, int(paths.size())));
    return {};
}

Expected<void> ElementCalibrationPanel::loadShippedTables(int version)
{
    QStringList files;
    for (const QString &name : shippedTables(version)) {
        const QString file = CalibrationDataDirectory::file(name);
        if (file.isEmpty()) {
            const auto error = makeError(
                tr("shipped table not found (looked in '%1')").arg(CalibrationDataDirectory::path()), name);
            showError(error.toString());
            return error;
        }
        files << file;
    }
    auto loaded = loadCsvFiles(files);
    if (loaded)
        m_geometrySelector->setCurrentIndex(m_geometrySelector->findData(version));
    return loaded;
}

void ElementCalibrationPanel::setData(const calibration::CalibrationSet &set)
{
    m_set = set;
    m_handExcluded.clear();
    QStringList names;
    for (const QString &f : m_set.sourceFile.split(QStringLiteral(", ")))
        names << QFileInfo(f).fileName();
    m_source->setText(
        tr("%1 — loads declared in %2, shown in %3")
            .arg(names.join(QStringLiteral(", ")), m_set.declaredLoadUnit, m_unitSelector->currentText()));
    m_source->setToolTip(m_set.sourceFile);

    m_updating = true;
    m_elementSelector->clear();
    for (const auto &s : m_set.elements)
        m_elementSelector->addItem(tr("Element %1").arg(s.element), s.element);
    m_updating = false;
    const bool keep = m_set.find(m_element) != nullptr;
    if (!keep)
        m_element = m_set.elements.empty() ? 0 : m_set.elements.front().element;
    m_elementSelector->setCurrentIndex(std::max(0, m_elementSelector->findData(m_element)));
    refitAll();
}

calibration::ElementSeries *ElementCalibrationPanel::currentSeries()
{
    for (auto &s : m_set.elements)
        if (s.element == m_element)
            return &s;
    return nullptr;
}

void ElementCalibrationPanel::refitElement(int element)
{
    m_fits.erase(element);
    m_fitErrors.erase(element);
    const calibration::ElementSeries *series = m_set.find(element);
    if (!series)
        return;
    if (auto valid = calibration::ElementCsvReader::validate(*series); !valid) {
        m_fitErrors[element] = valid.error().toString();
        return;
    }
    calibration::FitOptions options;
    options.tolerancePctFs = m_tolerance->value();
    options.outlierThreshold = m_outlierThreshold->value();
    options.excludeOutliers = m_excludeOutliers->isChecked();
    if (auto it = m_handExcluded.find(element); it != m_handExcluded.end())
        options.excludeRows = it->second;
    auto fit = calibration::ElementFitter::fit(*series, options);
    if (!fit) {
        m_fitErrors[element] = fit.error().toString();
        return;
    }
    m_fits[element] = fit.value();
}

void ElementCalibrationPanel::refitAll()
{
    for (const auto &s : m_set.elements)
        refitElement(s.element);
    showElement();
    updateSummary();
    Q_EMIT refitted();
}

void ElementCalibrationPanel::onPointsEdited()
{
    if (m_updating)
        return;
    calibration::ElementSeries *series = currentSeries();
    if (!series)
        return;
    *series = m_model->series();
    m_handExcluded[m_element] = m_model->excludedRows();
    refitElement(m_element);
    if (auto it = m_fitErrors.find(m_element); it != m_fitErrors.end())
        showError(tr("Element %1 not refitted: %2").arg(m_element).arg(it->second));
    else
        clearError();
    m_updating = true;
    m_model->setFit(fit(m_element));
    m_updating = false;
    updateStatistics();
    updateCharts();
    updateSummary();
    Q_EMIT refitted();
}

void ElementCalibrationPanel::showElement()
{
    m_updating = true;
    const calibration::ElementSeries *series = m_set.find(m_element);
    m_model->setSeries(series ? *series : calibration::ElementSeries {});
    if (auto it = m_handExcluded.find(m_element); it != m_handExcluded.end())
        m_model->setExcludedRows(it->second);
    m_model->setFit(fit(m_element));
    const int index = m_elementSelector->findData(m_element);
    if (index >= 0)
        m_elementSelector->setCurrentIndex(index);
    m_updating = false;
    updateStatistics();
    updateCharts();
    fitTablesPane();
}

void ElementCalibrationPanel::fitTablesPane()
{
    m_tablesPane->setMinimumWidth(std::max(fullWidth(m_table), fullWidth(m_summary)));
}

void ElementCalibrationPanel::selectElement(int element)
{
    if (!m_set.find(element))
        return;
    m_element = element;
    showElement();
}

std::optional<calibration::ElementFit> ElementCalibrationPanel::fit(int element) const
{
    auto it = m_fits.find(element);
    if (it == m_fits.end())
        return std::nullopt;
    return it->second;
}

QString ElementCalibrationPanel::errorText() const
{
    return m_error->text();
}

void ElementCalibrationPanel::showError(const QString &message)
{
    m_error->setText(message);
    m_error->show();
}

void ElementCalibrationPanel::clearError()
{
    m_error->clear();
    m_error->hide();
}

void ElementCalibrationPanel::updateStatistics()
{
    auto set = [this](const char *name, const QString &text, const QString &style = {}) {
        QLabel *label = m_stats.at(QString::fromLatin1(name));
        label->setText(text);
        label->setStyleSheet(style);
    };
    const auto f = fit(m_element);
    if (!f) {
        for (auto &[name, label] : m_stats) {
            label->setText(QStringLiteral("—"));
            label->setStyleSheet({});
        }
        return;
    }
    const double kgf = calibration::units::kNewtonPerKgf;
    set("slopeValue", tr("%1 V/N").arg(number(f->slopeVPerN)));
    m_stats.at(QStringLiteral("slopeValue"))->setToolTip(tr("%1 V/kgf").arg(number(f->slopeVPerN * kgf)));
    set("interceptValue", tr("%1 V").arg(number(f->interceptV, 4)));
    set("r2Value", QString::number(f->r2, 'f', 6));
    set("standardErrorValue", tr("%1 mV").arg(number(f->standardError * 1e3, 4)));
    set("maxDeviationValue", tr("%1 % FS").arg(QString::number(f->maxDeviationPctFs, 'f', 2)));
    set("fullScaleValue",
        tr("%1 N → %2 V").arg(number(f->fullScaleLoadN, 4), number(f->fullScaleOutputV, 4)));
    set("hysteresisValue",
        f->hasHysteresis() ? tr("%1 % FS").arg(QString::number(f->hysteresisPctFs, 'f', 2))
                           : tr("not measured"));
    set("pointsUsedValue", tr("%1 of %2").arg(f->pointsUsed).arg(f->loadsN.size()));
    // "row 12", not "12" under "Points in fit: 12 of 12": a bare number reads as a count.
    if (f->outliers.empty()) {
        set("outliersValue", tr("none (|t| ≤ %1)").arg(f->outlierThreshold));
    } else {
        const bool allLeftOut = std::all_of(f->outliers.begin(), f->outliers.end(),
                                            [&f](int row) { return f->isExcluded(row); });
        const QString rows = f->outliers.size() == 1 ? tr("row %1").arg(rowList(f->outliers))
                                                     : tr("rows %1").arg(rowList(f->outliers));
        set("outliersValue",
            rows
                + (f->excluded.empty() ? tr(" (kept in the fit)")
                                       : (allLeftOut ? tr(" (left out of the fit)") : QString())),
            QStringLiteral("color: #b00000;"));
    }
    if (f->withinTolerance)
        set("toleranceVerdict", tr("within %1 % FS").arg(f->tolerancePctFs),
            QStringLiteral("color: #006000;"));
    else
        set("toleranceVerdict", tr("EXCEEDS %1 % FS").arg(f->tolerancePctFs),
            QStringLiteral("color: #b00000;"));
}

void ElementCalibrationPanel::updateCharts()
{
    const QString unit = m_model->loadUnit();
    const double perUnit = calibration::units::forceFactorToNewton(unit).value_or(1.0);
    const QString loadTitle = PlotWidget::axisTitle(tr("Load"), unit);
    m_pointsPlot->setTitle(m_element > 0 ? tr("Element %1: output against load").arg(m_element) : QString());
    m_pointsPlot->setAxisTitles(loadTitle, PlotWidget::axisTitle(tr("Output"), QStringLiteral("V")));
    m_residualPlot->setTitle(m_element > 0 ? tr("Element %1: residuals").arg(m_element) : QString());
    m_residualPlot->setAxisTitles(loadTitle, PlotWidget::axisTitle(tr("Residual"), QStringLiteral("mV")));

    const calibration::ElementSeries *series = m_set.find(m_element);
    const auto f = fit(m_element);
    QList<QPointF> used, excluded, outliers, unloading, residuals, residualOutliers;
    if (series) {
        for (std::size_t i = 0; i < series->loadsN.size(); ++i) {
            const QPointF p(series->loadsN[i] / perUnit, series->volts[i]);
            const int row = int(i);
            (f && f->isExcluded(row) ? excluded : used) << p;
            if (f && f->isOutlier(row))
                outliers << p;
            if (f && i < f->residuals.size()) {
                const QPointF r(p.x(), f->residuals[i] * 1e3);
                residuals << r;
                if (f->isOutlier(row))
                    residualOutliers << r;
            }
        }
        for (std::size_t i = 0; i < series->unloadLoadsN.size(); ++i)
            unloading << QPointF(series->unloadLoadsN[i] / perUnit, series->unloadVolts[i]);
    }
    QList<QPointF> line;
    if (f && series && !series->loadsN.empty()) {
        const auto [lo, hi] = std::minmax_element(series->loadsN.begin(), series->loadsN.end());
        const double x0 = std::min(0.0, *lo), x1 = *hi;
        line << QPointF(x0 / perUnit, f->voltsFromForce(x0)) << QPointF(x1 / perUnit, f->voltsFromForce(x1));
    }
    m_pointsPlot->setSeriesData(kPoints, used);
    m_pointsPlot->setSeriesData(kExcluded, excluded);
    m_pointsPlot->setSeriesData(kOutliers, outliers);
    m_pointsPlot->setSeriesData(kUnloading, unloading);
    m_pointsPlot->setSeriesData(kFitLine, line);
    m_pointsPlot->setSeriesVisible(kUnloading, !unloading.isEmpty());
    m_pointsPlot->setSeriesVisible(kExcluded, !excluded.isEmpty());
    m_residualPlot->setSeriesData(kResiduals, residuals);
    m_residualPlot->setSeriesData(kResidualOutliers, residualOutliers);
    if (f) {
        // The tolerance band: the largest residual the tolerance allows, in mV.
        const double band = f->tolerancePctFs / 100.0 * f->fullScaleOutputV * 1e3;
        const QString label = tr("±%1 % FS").arg(f->tolerancePctFs);
        m_residualPlot->setReferenceLine(QStringLiteral("toleranceHigh"), Qt::Horizontal, band,
                                         QColor(0xD5, 0x5E, 0x00), label);
        m_residualPlot->setReferenceLine(QStringLiteral("toleranceLow"), Qt::Horizontal, -band,
                                         QColor(0xD5, 0x5E, 0x00));
    } else {
        m_residualPlot->removeReferenceLine(QStringLiteral("toleranceHigh"));
        m_residualPlot->removeReferenceLine(QStringLiteral("toleranceLow"));
    }
    m_pointsPlot->setLegendInside(Qt::AlignTop | (f && f->slopeVPerN < 0.0 ? Qt::AlignRight : Qt::AlignLeft));
    // Ranges follow the data once per change; live auto ranging is not wanted here.
    m_pointsPlot->fitRangesToData(0.06);
    m_residualPlot->fitRangesToData(0.12);
}

void ElementCalibrationPanel::updateSummary()
{
    m_summary->setRowCount(int(m_set.elements.size()));
    int row = 0;
    for (const auto &s : m_set.elements) {
        const auto f = fit(s.element);
        auto cell = [&](int column, const QString &text) {
            auto *item = new QTableWidgetItem(text);
            item->setData(Qt::UserRole, s.element);
            if (column > 0)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_summary->setItem(row, column, item);
            return item;
        };
        cell(0, QString::number(s.element));
        if (f) {
            cell(1, number(f->slopeVPerN));
            cell(2, QString::number(f->r2, 'f', 5));
            cell(3, QString::number(f->maxDeviationPctFs, 'f', 2));
            auto *outliers = cell(4, f->outliers.empty() ? QStringLiteral("—") : rowList(f->outliers));
            if (!f->outliers.empty())
                outliers->setForeground(QColor(0xB0, 0x00, 0x00));
            auto *verdict = cell(5, f->withinTolerance ? tr("yes") : tr("NO"));
            verdict->setForeground(f->withinTolerance ? QColor(0x00, 0x60, 0x00) : QColor(0xB0, 0x00, 0x00));
        } else {
            for (int c = 1; c < 5; ++c)
                cell(c, QStringLiteral("—"));
            auto *verdict = cell(5, tr("invalid"));
            verdict->setToolTip(m_fitErrors.count(s.element) ? m_fitErrors.at(s.element) : QString());
            verdict->setForeground(QColor(0xB0, 0x00, 0x00));
        }
        ++row;
    }
    fitTablesPane();
}

Expected<void> ElementCalibrationPanel::acceptCalibration()
{
    if (!m_context.database)
        return makeError(tr("no database is open"));
    if (isAccepting())
        return makeError(tr("a calibration is still being stored"));
    const QString serial = m_serial->text().trimmed();
    if (serial.isEmpty())
        return makeError(tr("enter the sensor serial"), {}, 0, tr("Sensor serial"));
    calibration::CalibrationDocument doc;
    QStringList missing;
    for (int e = 1; e <= 6; ++e) {
        if (const auto f = fit(e))
            doc.elements.push_back(*f);
        else
            missing << QString::number(e);
    }
    if (!missing.isEmpty())
        return makeError(tr("a calibration needs the fits of all six elements; missing: %1")
                             .arg(missing.join(QStringLiteral(", "))));
    doc.sensorSerial = serial;
    doc.technician = m_technician->text().trimmed();
    doc.notes = m_notes->text().trimmed();
    doc.date = QDateTime::currentDateTimeUtc();
    doc.origin = QStringLiteral("elements");
    if (const int version = m_geometrySelector->currentData().toInt(); version > 0) {
        const QString name = version == 1 ? QStringLiteral("sensor_v1_geometry.json")
                                          : QStringLiteral("sensor_v2_geometry.json");
        const QString file = CalibrationDataDirectory::file(name);
        if (file.isEmpty())
            return makeError(tr("shipped geometry not found"), name);
        auto geometry = calibration::SensorGeometry::fromJsonFile(file);
        if (!geometry)
            return geometry.error();
        doc.geometry = geometry.value();
        doc.couplingMatrix = calibration::CouplingMatrix::fromGeometry(geometry.value()).matrix();
        doc.origin = QStringLiteral("elements+geometry");
    }
    if (!m_set.sourceFile.isEmpty())
        doc.notes = doc.notes.isEmpty()
            ? tr("points from %1").arg(m_set.sourceFile)
            : doc.notes + QStringLiteral(" — ") + tr("points from %1").arg(m_set.sourceFile);
    // The write runs on a worker thread with its own connection (see the class comment). Who
    // accepts: the session the main window gave, else what the database implies (no accounts:
    // access control is off; accounts: an anonymous operator, whom core refuses).
    const std::optional<core::access::Session> session = m_session;
    const QString path
        = m_context.databasePath.isEmpty() ? m_context.database->path() : m_context.databasePath;
    using Stored = Expected<core::storage::StoredCalibrationInfo>;
    m_acceptJob->start<Stored>(
        // The token goes unread: an acceptance the technician asked for is stored even when the
        // panel closes meanwhile (one short transaction, within the busy timeout).
        [doc, session, path](const core::device::CancelToken &) -> Stored {
            core::storage::Database::Options options;
            options.create = false;
            auto db = core::storage::Database::open(path, options);
            if (!db)
                return db.error();
            core::access::Session by;
            if (session) {
                by = *session;
            } else {
                auto startup = core::access::AccountStore(**db).startupSession();
                if (!startup)
                    return startup.error();
                by = startup.value();
            }
            core::storage::CalibrationStore store(**db);
            return store.accept(doc, by);
        },
        [this](Stored stored) { acceptFinished(stored); });
    updateAcceptButton();
    return {};
}

void ElementCalibrationPanel::acceptFinished(const Expected<core::storage::StoredCalibrationInfo> &stored)
{
    updateAcceptButton();
    if (!stored) {
        showError(tr("Not accepted: %1").arg(stored.error().toString()));
        Q_EMIT calibrationAcceptFailed(stored.error().toString());
        return;
    }
    clearError();
    Q_EMIT calibrationAccepted(stored->id, stored->version);
    Q_EMIT statusMessage(
        tr("Calibration %1 version %2 stored and active").arg(stored->sensorSerial).arg(stored->version));
}

Expected<QStringList> ElementCalibrationPanel::exportCharts(const QString &basePath)
{
    QStringList written;
    const std::pair<plots::PlotWidget *, QString> charts[]
        = {{m_pointsPlot, QStringLiteral("-points")}, {m_residualPlot, QStringLiteral("-residuals")}};
    for (const auto &[plot, suffix] : charts) {
        const QString png = basePath + suffix + QStringLiteral(".png");
        if (auto ok = plot->exportPng(png); !ok)
            return ok.error();
        const QString svg = basePath + suffix + QStringLiteral(".svg");
        if (auto ok = plot->exportSvg(svg); !ok)
            return ok.error();
        written << png << svg;
    }
    return written;
}

void ElementCalibrationPanel::chooseCsvFiles()
{
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Load element calibration points"),
                                                            CalibrationDataDirectory::path(),
                                                            tr("CSV files (*.csv);;All files (*)"));
    if (!files.isEmpty())
        loadCsvFiles(files);
}

void ElementCalibrationPanel::chooseExportPath()
{
    const QString base
        = QFileDialog::getSaveFileName(this, tr("Export charts (PNG and SVG)"),
                                       QStringLiteral("element-%1").arg(m_element), tr("Base name (*)"));
    if (base.isEmpty())
        return;
    auto written = exportCharts(base);
    if (!written)
        showError(tr("Export failed: %1").arg(written.error().toString()));
    else
        Q_EMIT statusMessage(tr("Wrote %1").arg(written->join(QStringLiteral(", "))));
}

void ElementCalibrationPanel::confirmAndAccept()
{
    QStringList failing;
    for (const auto &[element, f] : m_fits)
        if (!f.withinTolerance || !f.outliers.empty())
            failing << QString::number(element);
    if (!failing.isEmpty()) {
        const auto answer
            = QMessageBox::question(this, tr("Accept calibration"),
                                    tr("Elements %1 exceed the tolerance or have outliers. Accept anyway?")
                                        .arg(failing.join(QStringLiteral(", "))));
        if (answer != QMessageBox::Yes)
            return;
    }
    if (auto started = acceptCalibration(); !started)
        showError(tr("Not accepted: %1").arg(started.error().toString()));
}

void ElementCalibrationPanel::pasteFromClipboard()
{
    pastePoints(QApplication::clipboard()->text());
}

void ElementCalibrationPanel::copyToClipboard()
{
    QApplication::clipboard()->setText(m_model->toText());
}

Expected<void> ElementCalibrationPanel::pastePoints(const QString &text)
{
    if (!currentSeries()) {
        const auto error = makeError(tr("load a calibration table first"));
        showError(error.toString());
        return error;
    }
    auto ok = m_model->pasteText(text); // emits pointsEdited → refit on success
    if (!ok) {
        showError(tr("Cannot paste: %1").arg(ok.error().toString()));
        return ok.error();
    }
    return {};
}

} // namespace sc::ui
