#include "calibration/ElementCsvReader.h"
#include "calibration/ElementFitter.h"
#include "core/storage/CalibrationStore.h"
#include "core/storage/Database.h"
#include "ui/CalibrationPointsModel.h"
#include "ui/ElementCalibrationPanel.h"
#include "ui/plots/PlotWidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace sc;
using ui::CalibrationPointsModel;
using ui::ElementCalibrationPanel;

namespace {

QString dataFile(const char *name)
{
    return QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/") + QString::fromLatin1(name);
}

const char *const kTableVII = "table_VII_v2_elements_1_2.csv";
const char *const kTableX = "table_X_v1_elements_5_6.csv";

} // namespace

/**
 * @brief The element calibration panel offscreen: shipped tables, refits on edits, pasting, bad
 * input, units, acceptance into a database and chart export.
 */
class TestElementCalibrationPanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void shippedTableFillsStatistics();
    void flagsWhatTheDataWarrants();
    void editingAPointRefits();
    void untickingARowExcludesIt();
    void badCsvShowsErrorAndKeepsData_data();
    void badCsvShowsErrorAndKeepsData();
    void pasteFromSpreadsheet();
    void badPasteKeepsPoints();
    void loadUnitChangesTheTableOnly();
    void toleranceRejudges();
    void acceptStoresVersions();
    void acceptRefusesIncompleteCalibration();
    void exportsCharts();
    void screenshotShowsRealData();
    void tablesShowEveryColumnWhole();
    void chartLegendsAreNotCut();
    void loadMessageNamesFilesNotPaths();

private:
    static QString label(const ElementCalibrationPanel &panel, const char *name)
    {
        auto *l = panel.findChild<QLabel *>(QString::fromLatin1(name));
        return l ? l->text() : QStringLiteral("<no label %1>").arg(QString::fromLatin1(name));
    }
};

void TestElementCalibrationPanel::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    qputenv("SPLINECELL_CALIBRATION_DATA", SPLINECELL_SOURCE_DIR "/calibration/data");
}

void TestElementCalibrationPanel::shippedTableFillsStatistics()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    panel.resize(1100, 720);
    panel.show();
    QCOMPARE(panel.objectName(), QStringLiteral("element-calibration"));
    QCOMPARE(label(panel, "slopeValue"), QStringLiteral("—"));
    QSignalSpy refits(&panel, &ElementCalibrationPanel::refitted);

    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    QTRY_VERIFY_WITH_TIMEOUT(refits.count() > 0, 5000);
    auto *selector = panel.findChild<QComboBox *>(QStringLiteral("elementSelector"));
    QVERIFY(selector);
    QCOMPARE(selector->count(), 2);
    QCOMPARE(panel.currentElement(), 1);

    // The statistics are those of the library's fit of the same file, with their units.
    auto set = calibration::ElementCsvReader::readFile(dataFile(kTableVII));
    QVERIFY(set.hasValue());
    auto expected = calibration::ElementFitter::fit(*set->find(1));
    QVERIFY(expected.hasValue());
    const auto shown = panel.fit(1);
    QVERIFY(shown.has_value());
    QCOMPARE(shown->slopeVPerN, expected->slopeVPerN);
    QCOMPARE(shown->r2, expected->r2);
    QVERIFY(label(panel, "slopeValue").contains(QStringLiteral("V/N")));
    QVERIFY(label(panel, "slopeValue").startsWith(QString::number(expected->slopeVPerN, 'g', 5)));
    QVERIFY(label(panel, "interceptValue").endsWith(QStringLiteral(" V")));
    QCOMPARE(label(panel, "r2Value"), QString::number(expected->r2, 'f', 6));
    QVERIFY(label(panel, "standardErrorValue").endsWith(QStringLiteral(" mV")));
    QCOMPARE(label(panel, "maxDeviationValue"),
             QStringLiteral("%1 % FS").arg(QString::number(expected->maxDeviationPctFs, 'f', 2)));
    QCOMPARE(label(panel, "pointsUsedValue"), QStringLiteral("%1 of %1").arg(set->find(1)->size()));

    // Table, charts and summary are filled.
    auto *table = panel.findChild<QTableView *>(QStringLiteral("pointsTable"));
    QVERIFY(table);
    QCOMPARE(table->model()->rowCount(), int(set->find(1)->size()));
    auto *summary = panel.findChild<QTableWidget *>(QStringLiteral("elementSummaryTable"));
    QVERIFY(summary);
    QCOMPARE(summary->rowCount(), 2);
    QVERIFY(!label(panel, "sourceLabel").isEmpty());
    QVERIFY(label(panel, "sourceLabel").contains(QString::fromLatin1(kTableVII)));

    selector->setCurrentIndex(1);
    QTRY_COMPARE_WITH_TIMEOUT(panel.currentElement(), 2, 5000);
    auto expected2 = calibration::ElementFitter::fit(*set->find(2));
    QVERIFY(label(panel, "slopeValue").startsWith(QString::number(expected2->slopeVPerN, 'g', 5)));
}

void TestElementCalibrationPanel::flagsWhatTheDataWarrants()
{
    // Table VII (version 2): the two highest loads lie below the line through the others, so
    // both elements fail the 1 % FS tolerance — but the deviation is spread over two
    // high-leverage rows and no single row is an outlier by the studentised-residual rule.
    ElementCalibrationPanel panel(ui::AppContext {});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    for (int e : {1, 2}) {
        const auto f = panel.fit(e);
        QVERIFY(f.has_value());
        QVERIFY(!f->withinTolerance);
        QVERIFY(f->outliers.empty());
    }
    QVERIFY(label(panel, "toleranceVerdict").contains(QStringLiteral("EXCEEDS")));
    QVERIFY(label(panel, "outliersValue").startsWith(QStringLiteral("none")));

    // Table X (version 1), element 6: the last row reads 1.01918 V, far below the line — flagged.
    QVERIFY(panel.loadCsvFiles({dataFile(kTableX)}).hasValue());
    panel.selectElement(6);
    QCOMPARE(panel.currentElement(), 6);
    const auto f = panel.fit(6);
    QVERIFY(f.has_value());
    const auto &series = *panel.calibrationSet().find(6);
    const int suspicious = int(series.size()) - 1;
    QCOMPARE(series.volts.back(), 1.01918);
    QCOMPARE(f->outliers, std::vector<int> {suspicious});
    QVERIFY(!f->withinTolerance);
    QCOMPARE(label(panel, "outliersValue"), QStringLiteral("row %1 (kept in the fit)").arg(suspicious + 1));
    auto *model = panel.pointsModel();
    QCOMPARE(model->data(model->index(suspicious, CalibrationPointsModel::FlagColumn)).toString(),
             QStringLiteral("outlier"));
    // The summary names the flagged row of element 6.
    auto *summary = panel.findChild<QTableWidget *>(QStringLiteral("elementSummaryTable"));
    QCOMPARE(summary->item(1, 4)->text(), QString::number(suspicious + 1));

    // Refit without outliers: the flag stays, the row leaves the fit, the line gets better.
    panel.findChild<QCheckBox *>(QStringLiteral("excludeOutliersCheck"))->setChecked(true);
    QTRY_VERIFY_WITH_TIMEOUT(panel.fit(6) && panel.fit(6)->isExcluded(suspicious), 5000);
    QVERIFY(panel.fit(6)->isOutlier(suspicious));
    QVERIFY(panel.fit(6)->r2 > f->r2);
    QCOMPARE(label(panel, "pointsUsedValue"),
             QStringLiteral("%1 of %2").arg(series.size() - 1).arg(series.size()));
    QCOMPARE(label(panel, "outliersValue"),
             QStringLiteral("row %1 (left out of the fit)").arg(suspicious + 1));
}

void TestElementCalibrationPanel::editingAPointRefits()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableX)}).hasValue());
    panel.selectElement(6);
    const auto before = panel.fit(6);
    QVERIFY(before && !before->outliers.empty());
    const int row = before->outliers.front();
    auto *model = panel.pointsModel();
    // Correct the suspicious reading to what the other points say (the line without it).
    calibration::FitOptions options;
    options.excludeRows = {row};
    const auto without = calibration::ElementFitter::fit(*panel.calibrationSet().find(6), options);
    QVERIFY(without.hasValue());
    const double corrected
        = without->voltsFromForce(panel.calibrationSet().find(6)->loadsN[std::size_t(row)]);
    QSignalSpy refits(&panel, &ElementCalibrationPanel::refitted);
    QVERIFY(model->setData(model->index(row, CalibrationPointsModel::VoltsColumn), corrected));
    QTRY_VERIFY_WITH_TIMEOUT(refits.count() == 1, 5000);
    const auto after = panel.fit(6);
    QVERIFY(after.has_value());
    QCOMPARE(panel.calibrationSet().find(6)->volts[std::size_t(row)], corrected);
    QVERIFY(after->r2 > before->r2);
    QVERIFY(!after->isOutlier(row));
    QVERIFY(after->maxDeviationPctFs < before->maxDeviationPctFs);
    QCOMPARE(label(panel, "r2Value"), QString::number(after->r2, 'f', 6));
    QVERIFY(!label(panel, "outliersValue").contains(QStringLiteral("row %1").arg(row + 1)));
    // Element 5 was not refitted differently.
    QCOMPARE(panel.fit(5)->slopeVPerN,
             calibration::ElementFitter::fit(*panel.calibrationSet().find(5))->slopeVPerN);
    // A value that is not a number is refused by the model and changes nothing.
    QVERIFY(!model->setData(model->index(0, CalibrationPointsModel::LoadColumn), QStringLiteral("abc")));
    QCOMPARE(refits.count(), 1);
}

void TestElementCalibrationPanel::untickingARowExcludesIt()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    auto *model = panel.pointsModel();
    QVERIFY(model->setData(model->index(0, CalibrationPointsModel::UseColumn), Qt::Unchecked,
                           Qt::CheckStateRole));
    QTRY_VERIFY_WITH_TIMEOUT(panel.fit(1) && panel.fit(1)->isExcluded(0), 5000);
    QCOMPARE(panel.fit(1)->pointsUsed, int(panel.calibrationSet().find(1)->size()) - 1);
    QVERIFY(model->data(model->index(0, CalibrationPointsModel::FlagColumn))
                .toString()
                .contains(QStringLiteral("excluded")));
}

void TestElementCalibrationPanel::badCsvShowsErrorAndKeepsData_data()
{
    QTest::addColumn<QString>("content");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::newRow("not a number") << QStringLiteral("load_kgf,element_1_V\n1,0.1\n2,abc\n3,0.3\n4,0.4\n") << 3
                                  << QStringLiteral("element_1_V");
    QTest::newRow("unknown unit") << QStringLiteral("load_stone,element_1_V\n1,0.1\n2,0.2\n3,0.3\n") << 1
                                  << QStringLiteral("load_stone");
    QTest::newRow("too few points") << QStringLiteral("load_N,element_1_V\n1,0.1\n2,0.2\n") << 0 << QString();
}

void TestElementCalibrationPanel::badCsvShowsErrorAndKeepsData()
{
    QFETCH(QString, content);
    QFETCH(int, line);
    QFETCH(QString, field);
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.csv"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content.toUtf8());
    f.close();

    ElementCalibrationPanel panel(ui::AppContext {});
    panel.show();
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    const auto before = panel.fit(1);
    const QString sourceBefore = panel.calibrationSet().sourceFile;
    auto *errorLabel = panel.findChild<QLabel *>(QStringLiteral("errorLabel"));
    QVERIFY(errorLabel);
    QVERIFY(!errorLabel->isVisible());

    const auto result = panel.loadCsvFiles({bad});
    QVERIFY(!result.hasValue());
    QCOMPARE(result.error().file, bad);
    if (line > 0)
        QCOMPARE(result.error().line, line);
    if (!field.isEmpty())
        QCOMPARE(result.error().field, field);
    QTRY_VERIFY_WITH_TIMEOUT(errorLabel->isVisible(), 5000);
    QVERIFY(errorLabel->text().contains(bad));
    if (!field.isEmpty())
        QVERIFY(errorLabel->text().contains(field));
    // The previous data is still what the panel shows and fits.
    QCOMPARE(panel.calibrationSet().sourceFile, sourceBefore);
    QVERIFY(panel.fit(1).has_value());
    QCOMPARE(panel.fit(1)->slopeVPerN, before->slopeVPerN);
    QCOMPARE(panel.pointsModel()->rowCount(), int(panel.calibrationSet().find(1)->size()));

    // A good load clears the message.
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    QVERIFY(!errorLabel->isVisible());
}

void TestElementCalibrationPanel::pasteFromSpreadsheet()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    // As a spreadsheet copies it: a header row, tab-separated cells, CR LF line ends.
    const QString text = QStringLiteral("Load (N)\tElement 1 (V)\r\n10\t0.105\r\n20\t0.207\r\n30\t0.311\r\n"
                                        "40\t0.412\r\n50\t0.515\r\n");
    QSignalSpy refits(&panel, &ElementCalibrationPanel::refitted);
    QVERIFY(panel.pastePoints(text).hasValue());
    QTRY_VERIFY_WITH_TIMEOUT(refits.count() == 1, 5000);
    QCOMPARE(panel.pointsModel()->rowCount(), 5);
    QCOMPARE(panel.calibrationSet().find(1)->loadsN.front(), 10.0);
    const auto f = panel.fit(1);
    QVERIFY(f.has_value());
    QCOMPARE(f->pointsUsed, 5);
    QVERIFY(std::abs(f->slopeVPerN - 0.01025) < 2e-4);
    // Element 2 was not touched.
    QVERIFY(panel.calibrationSet().find(2)->size() > 5);
    // Copy gives text that pastes back to the same points.
    const QString copied = panel.pointsModel()->toText();
    QVERIFY(panel.pastePoints(copied).hasValue());
    const auto *pasted = panel.calibrationSet().find(1);
    QVERIFY(pasted);
    QCOMPARE(pasted->volts, (std::vector<double> {0.105, 0.207, 0.311, 0.412, 0.515}));
}

void TestElementCalibrationPanel::badPasteKeepsPoints()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    const int rows = panel.pointsModel()->rowCount();
    const auto bad = panel.pastePoints(QStringLiteral("1\t0.1\n2\tx\n3\t0.3\n"));
    QVERIFY(!bad.hasValue());
    QCOMPARE(bad.error().line, 2);
    QCOMPARE(bad.error().field, QStringLiteral("output (V)"));
    QVERIFY(panel.errorText().contains(QStringLiteral("pasted data:2")));
    QCOMPARE(panel.pointsModel()->rowCount(), rows);
    QVERIFY(!panel.pastePoints(QStringLiteral("1\t0.1\n2\t0.2\n")).hasValue()); // fewer than 3 points
    QVERIFY(!panel.pastePoints(QStringLiteral("1\t0.1\t?\n2\t0.2\n3\t0.3\n")).hasValue()); // bad series
    QVERIFY(!panel.pastePoints(QStringLiteral("header only\n")).hasValue());
    QCOMPARE(panel.pointsModel()->rowCount(), rows);
    QVERIFY(panel.fit(1).has_value());
}

void TestElementCalibrationPanel::loadUnitChangesTheTableOnly()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    auto *model = panel.pointsModel();
    const double slope = panel.fit(1)->slopeVPerN;
    QCOMPARE(model->headerData(CalibrationPointsModel::LoadColumn, Qt::Horizontal).toString(),
             QStringLiteral("Load (N)"));
    panel.findChild<QComboBox *>(QStringLiteral("loadUnitSelector"))->setCurrentText(QStringLiteral("kgf"));
    QCOMPARE(model->headerData(CalibrationPointsModel::LoadColumn, Qt::Horizontal).toString(),
             QStringLiteral("Load (kgf)"));
    // Table VII prints 1.147 kgf for the first point.
    QCOMPARE(model->data(model->index(0, CalibrationPointsModel::LoadColumn)).toString(),
             QStringLiteral("1.1470"));
    QCOMPARE(panel.fit(1)->slopeVPerN, slope);
    // Typing in kgf stores newtons.
    QVERIFY(model->setData(model->index(0, CalibrationPointsModel::LoadColumn), 2.0));
    QVERIFY(std::abs(panel.calibrationSet().find(1)->loadsN.front() - 2.0 * 9.80665) < 1e-9);
}

void TestElementCalibrationPanel::toleranceRejudges()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    auto *tolerance = panel.findChild<QDoubleSpinBox *>(QStringLiteral("toleranceSpinBox"));
    QVERIFY(tolerance);
    QCOMPARE(tolerance->value(), 1.0);
    QVERIFY(!panel.fit(1)->withinTolerance);
    tolerance->setValue(50.0);
    QTRY_VERIFY_WITH_TIMEOUT(panel.fit(1)->withinTolerance, 5000);
    QCOMPARE(panel.fit(1)->tolerancePctFs, 50.0);
    QVERIFY(label(panel, "toleranceVerdict").startsWith(QStringLiteral("within")));
}

void TestElementCalibrationPanel::acceptStoresVersions()
{
    QTemporaryDir dir;
    auto db = core::storage::Database::open(dir.filePath(QStringLiteral("cell.db")));
    QVERIFY2(db.hasValue(), qPrintable(db ? QString() : db.error().toString()));
    ui::AppContext context {db->get(), dir.filePath(QStringLiteral("cell.db"))};
    ElementCalibrationPanel panel(context);
    QVERIFY(panel.loadShippedTables(2).hasValue());
    for (int e = 1; e <= 6; ++e)
        QVERIFY2(panel.fit(e).has_value(), qPrintable(QString::number(e)));

    // No serial: refused, nothing stored.
    auto refused = panel.acceptCalibration();
    QVERIFY(!refused.hasValue());
    QVERIFY(refused.error().message.contains(QStringLiteral("serial")));

    panel.findChild<QLineEdit *>(QStringLiteral("sensorSerialEdit"))->setText(QStringLiteral("WS-V2-TEST"));
    panel.findChild<QLineEdit *>(QStringLiteral("technicianEdit"))->setText(QStringLiteral("tech"));
    QSignalSpy accepted(&panel, &ElementCalibrationPanel::calibrationAccepted);
    QSignalSpy failed(&panel, &ElementCalibrationPanel::calibrationAcceptFailed);
    auto *acceptButton = panel.findChild<QPushButton *>(QStringLiteral("acceptButton"));
    QVERIFY(acceptButton->isEnabled());
    // The write runs on a worker thread: the call returns at once, the button waits for it and a
    // second acceptance is refused until the first one has finished.
    auto first = panel.acceptCalibration();
    QVERIFY2(first.hasValue(), qPrintable(first ? QString() : first.error().toString()));
    QVERIFY(panel.isAccepting());
    QVERIFY(!acceptButton->isEnabled());
    auto meanwhile = panel.acceptCalibration();
    QVERIFY(!meanwhile.hasValue());
    QVERIFY(meanwhile.error().message.contains(QStringLiteral("still being stored")));
    QTRY_COMPARE_WITH_TIMEOUT(accepted.count(), 1, 20000);
    QCOMPARE(accepted.at(0).at(1).toInt(), 1);
    QVERIFY(!panel.isAccepting());
    QVERIFY(acceptButton->isEnabled());
    QVERIFY(panel.acceptCalibration().hasValue());
    QTRY_COMPARE_WITH_TIMEOUT(accepted.count(), 2, 20000);
    QCOMPARE(accepted.at(1).at(1).toInt(), 2);
    QCOMPARE(failed.count(), 0);

    core::storage::CalibrationStore store(*db.value());
    auto list = store.list(QStringLiteral("WS-V2-TEST"));
    QVERIFY(list.hasValue());
    QCOMPARE(int(list->size()), 2);
    auto active = store.active();
    QVERIFY(active.hasValue() && active->has_value());
    QCOMPARE((*active)->info.version, 2);
    QCOMPARE(int((*active)->document.elements.size()), 6);
    QCOMPARE((*active)->document.elements[0].slopeVPerN, panel.fit(1)->slopeVPerN);
}

void TestElementCalibrationPanel::acceptRefusesIncompleteCalibration()
{
    QTemporaryDir dir;
    auto db = core::storage::Database::open(dir.filePath(QStringLiteral("cell.db")));
    QVERIFY(db.hasValue());
    ElementCalibrationPanel panel(ui::AppContext {db->get(), dir.filePath(QStringLiteral("cell.db"))});
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    panel.findChild<QLineEdit *>(QStringLiteral("sensorSerialEdit"))->setText(QStringLiteral("WS-1"));
    auto refused = panel.acceptCalibration();
    QVERIFY(!refused.hasValue());
    QVERIFY(refused.error().message.contains(QStringLiteral("3, 4, 5, 6")));

    ElementCalibrationPanel noDatabase(ui::AppContext {});
    QVERIFY(!noDatabase.acceptCalibration().hasValue());
    QVERIFY(!noDatabase.findChild<QPushButton *>(QStringLiteral("acceptButton"))->isEnabled());
}

void TestElementCalibrationPanel::exportsCharts()
{
    QTemporaryDir dir;
    ElementCalibrationPanel panel(ui::AppContext {});
    panel.resize(1100, 720);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.loadCsvFiles({dataFile(kTableVII)}).hasValue());
    auto written = panel.exportCharts(dir.filePath(QStringLiteral("element-1")));
    QVERIFY2(written.hasValue(), qPrintable(written ? QString() : written.error().toString()));
    QCOMPARE(written->size(), 4);
    for (const QString &file : *written) {
        QVERIFY2(QFileInfo(file).size() > 0, qPrintable(file));
        if (file.endsWith(QStringLiteral(".png")))
            QVERIFY(!QImage(file).isNull());
        else
            QVERIFY(QSvgRenderer(file).isValid());
    }
    QVERIFY(written->contains(dir.filePath(QStringLiteral("element-1-residuals.svg"))));
    QVERIFY(!panel.exportCharts(dir.filePath(QStringLiteral("missing/x"))).hasValue());
}

void TestElementCalibrationPanel::screenshotShowsRealData()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    panel.prepareScreenshot();
    QCOMPARE(panel.calibrationSet().elements.size(), std::size_t(6));
    QVERIFY(panel.fit(panel.currentElement()).has_value());
    QVERIFY(label(panel, "slopeValue") != QStringLiteral("—"));
    QCOMPARE(panel.findChild<QTableWidget *>(QStringLiteral("elementSummaryTable"))->rowCount(), 6);
    QVERIFY(panel.errorText().isEmpty());
}

void TestElementCalibrationPanel::tablesShowEveryColumnWhole()
{
    // The room the panel has in a 1280 × 800 main window, less the navigation and status bar.
    ElementCalibrationPanel panel(ui::AppContext {});
    panel.resize(1060, 720);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.loadShippedTables(1).hasValue());
    panel.selectElement(6);
    for (const char *name : {"pointsTable", "elementSummaryTable"}) {
        auto *table = panel.findChild<QTableView *>(QString::fromLatin1(name));
        QVERIFY(table);
        QTRY_VERIFY2_WITH_TIMEOUT(table->horizontalHeader()->length() <= table->viewport()->width(),
                                  qPrintable(QStringLiteral("%1: columns %2 px in %3 px")
                                                 .arg(QString::fromLatin1(name))
                                                 .arg(table->horizontalHeader()->length())
                                                 .arg(table->viewport()->width())),
                                  5000);
        for (int c = 0; c < table->model()->columnCount(); ++c)
            QVERIFY2(table->columnWidth(c) >= table->horizontalHeader()->sectionSizeHint(c),
                     qPrintable(table->model()->headerData(c, Qt::Horizontal).toString()));
    }
}

void TestElementCalibrationPanel::chartLegendsAreNotCut()
{
    // The room the panel has in a 1280 × 800 main window, less the navigation and status bar.
    ElementCalibrationPanel panel(ui::AppContext {});
    panel.resize(1060, 720);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    auto *points = panel.findChild<ui::plots::PlotWidget *>(QStringLiteral("calibrationPlot"));
    auto *residuals = panel.findChild<ui::plots::PlotWidget *>(QStringLiteral("residualPlot"));
    QVERIFY(points && residuals);
    // The screenshot's element: one outlier, kept in the fit.
    QVERIFY(panel.loadShippedTables(1).hasValue());
    panel.selectElement(6);
    QTRY_COMPARE_WITH_TIMEOUT(
        points->drawnLegendTexts(),
        QStringList({QStringLiteral("Fit"), QStringLiteral("Loading"), QStringLiteral("Outliers")}), 5000);
    QTRY_COMPARE_WITH_TIMEOUT(residuals->drawnLegendTexts(),
                              QStringList({QStringLiteral("±1 % FS"), QStringLiteral("Outliers")}), 5000);
    // An unticked row adds the excluded points to the legend.
    auto *model = panel.pointsModel();
    QVERIFY(model->setData(model->index(0, CalibrationPointsModel::UseColumn), Qt::Unchecked,
                           Qt::CheckStateRole));
    QTRY_COMPARE_WITH_TIMEOUT(points->drawnLegendTexts(),
                              QStringList({QStringLiteral("Fit"), QStringLiteral("Loading"),
                                           QStringLiteral("Excluded"), QStringLiteral("Outliers")}),
                              5000);

    // Loading and unloading points, an outlier and an unticked row: all five entries.
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("hysteresis.csv"));
    {
        QFile f(csv);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QByteArray text = "load_N,element_1_V,series\n";
        for (int i = 1; i <= 12; ++i)
            text += QByteArray::number(10 * i) + ','
                + QByteArray::number(0.01 * i + (i == 9 ? 0.02 : 0.0), 'f', 4) + ",loading\n";
        for (int i = 11; i >= 2; i -= 3)
            text += QByteArray::number(10 * i) + ',' + QByteArray::number(0.01 * i + 0.001, 'f', 4)
                + ",unloading\n";
        f.write(text);
    }
    QVERIFY(panel.loadCsvFiles({csv}).hasValue());
    panel.selectElement(1);
    QVERIFY(model->setData(model->index(0, CalibrationPointsModel::UseColumn), Qt::Unchecked,
                           Qt::CheckStateRole));
    QTRY_VERIFY_WITH_TIMEOUT(panel.fit(1) && !panel.fit(1)->outliers.empty(), 5000);
    QTRY_COMPARE_WITH_TIMEOUT(
        points->drawnLegendTexts(),
        QStringList({QStringLiteral("Fit"), QStringLiteral("Loading"), QStringLiteral("Unloading"),
                     QStringLiteral("Excluded"), QStringLiteral("Outliers")}),
        5000);
}

void TestElementCalibrationPanel::loadMessageNamesFilesNotPaths()
{
    ElementCalibrationPanel panel(ui::AppContext {});
    QSignalSpy messages(&panel, &ElementCalibrationPanel::statusMessage);
    QVERIFY(panel.loadCsvFiles({dataFile(kTableX)}).hasValue());
    QCOMPARE(messages.count(), 1);
    QCOMPARE(messages.first().first().toString(),
             QStringLiteral("Loaded %1").arg(QString::fromLatin1(kTableX)));
    QVERIFY(panel.loadShippedTables(1).hasValue());
    QVERIFY(!messages.last().first().toString().contains(QLatin1Char('/')));
}

QTEST_MAIN(TestElementCalibrationPanel)
#include "tst_elementcalibrationpanel.moc"
