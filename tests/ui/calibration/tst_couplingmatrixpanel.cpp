#include "calibration/CalibrationDocument.h"
#include "calibration/CouplingMatrix.h"
#include "calibration/ElementCsvReader.h"
#include "calibration/ElementFitter.h"
#include "calibration/LoadingSetGenerator.h"
#include "calibration/LoadingSetReader.h"
#include "calibration/SensorGeometry.h"
#include "calibration/Units.h"
#include "ui/CouplingMatrixPanel.h"
#include "ui/HeatMapWidget.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace sc;
using ui::CouplingMatrixPanel;

namespace {

QString dataFile(const char *name)
{
    return QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/") + QString::fromLatin1(name);
}

bool writeFile(const QString &path, const QString &text)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    return f.write(text.toUtf8()) >= 0;
}

/// A loading set made from the shipped v2 calibration (element fits of Tables VII, IX, XI and
/// the Table IA geometry), written to @p path.
bool writeLoadingSet(const QString &path, double noiseV)
{
    auto set = calibration::ElementCsvReader::readFiles({dataFile("table_VII_v2_elements_1_2.csv"),
                                                         dataFile("table_IX_v2_elements_3_4.csv"),
                                                         dataFile("table_XI_v2_elements_5_6.csv")});
    if (!set)
        return false;
    auto fits = calibration::ElementFitter::fitAll(set.value());
    auto geometry = calibration::SensorGeometry::fromJsonFile(dataFile("sensor_v2_geometry.json"));
    if (!fits || !geometry)
        return false;
    calibration::CalibrationDocument doc;
    doc.elements = fits.value();
    doc.geometry = geometry.value();
    doc.couplingMatrix = calibration::CouplingMatrix::fromGeometry(geometry.value()).matrix();
    calibration::LoadingSetGenerator::Options options;
    options.noiseV = noiseV;
    auto loading = calibration::LoadingSetGenerator::generate(doc, options);
    if (!loading)
        return false;
    return writeFile(path, calibration::LoadingSetReader::toCsv(loading.value()));
}

} // namespace

/**
 * @brief The coupling matrix panel offscreen: the geometry editor updates M live, shipped
 * geometries load, bad input is refused and the loading-set check fills errors and heat map.
 */
class TestCouplingMatrixPanel : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void parameterEditUpdatesMatrix();
    void shippedGeometryReproducesClosedForm_data();
    void shippedGeometryReproducesClosedForm();
    void pointByPointEditing();
    void badGeometryKeepsPrevious();
    void loadingSetCheck();
    void badLoadingSetKeepsPrevious();
    void screenshotShowsRealData();
    void geometryTableShowsEveryColumnWhole();

private:
    static QDoubleSpinBox *spin(CouplingMatrixPanel &panel, const char *name)
    {
        return panel.findChild<QDoubleSpinBox *>(QString::fromLatin1(name));
    }
    static QString cell(CouplingMatrixPanel &panel, const char *table, int row, int column)
    {
        auto *t = panel.findChild<QTableWidget *>(QString::fromLatin1(table));
        return t && t->item(row, column) ? t->item(row, column)->text() : QString();
    }
};

void TestCouplingMatrixPanel::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    qputenv("SPLINECELL_CALIBRATION_DATA", SPLINECELL_SOURCE_DIR "/calibration/data");
}

void TestCouplingMatrixPanel::parameterEditUpdatesMatrix()
{
    CouplingMatrixPanel panel(ui::AppContext {});
    panel.resize(1100, 720);
    panel.show();
    QCOMPARE(panel.objectName(), QStringLiteral("coupling-matrix"));
    QCOMPARE(panel.geometryMode(), CouplingMatrixPanel::GeometryMode::Parameters);
    QVERIFY(panel.matrix().rank() == 6);
    const QString before = cell(panel, "couplingMatrixTable", 3, 0);
    const double conditionBefore = panel.matrix().conditionNumber();

    QSignalSpy updated(&panel, &CouplingMatrixPanel::matrixUpdated);
    auto *radius = spin(panel, "radiusSpinBox");
    QVERIFY(radius);
    QCOMPARE(radius->suffix(), QStringLiteral(" mm"));
    radius->setValue(60.0);
    QTRY_VERIFY_WITH_TIMEOUT(updated.count() >= 1, 5000);

    // M is the generic construction for the parameters now in the editor.
    calibration::ThesisGeometryParameters p;
    p.radiusM = calibration::units::mm(60.0);
    p.heightM = calibration::units::mm(spin(panel, "heightSpinBox")->value());
    p.offsetM = calibration::units::mm(spin(panel, "offsetSpinBox")->value());
    p.rodLengthM = calibration::units::mm(spin(panel, "rodLengthSpinBox")->value());
    p.rodAngleRad = calibration::units::deg(spin(panel, "rodAngleSpinBox")->value());
    const auto expected
        = calibration::CouplingMatrix::fromGeometry(calibration::SensorGeometry::fromParameters(p));
    QVERIFY((expected.matrix() - panel.matrix().matrix()).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(cell(panel, "couplingMatrixTable", 3, 0) != before);
    QCOMPARE(cell(panel, "couplingMatrixTable", 3, 0), QString::number(expected.matrix()(3, 0), 'f', 5));
    QVERIFY(panel.matrix().conditionNumber() != conditionBefore);
    auto *condition = panel.findChild<QLabel *>(QStringLiteral("conditionNumberLabel"));
    QVERIFY(condition->text().contains(QString::number(expected.conditionNumber(), 'g', 4)));

    // The per-axis figures follow the matrix and the element limit.
    const auto range = expected.axisRange(spin(panel, "elementLimitSpinBox")->value());
    QVERIFY(range.hasValue());
    QCOMPARE(cell(panel, "axisTable", 2, 0), QString::number(range.value()[2], 'g', 4));
    spin(panel, "elementLimitSpinBox")->setValue(500.0);
    const auto range500 = expected.axisRange(500.0);
    QTRY_COMPARE_WITH_TIMEOUT(cell(panel, "axisTable", 2, 0), QString::number(range500.value()[2], 'g', 4),
                              5000);
}

void TestCouplingMatrixPanel::shippedGeometryReproducesClosedForm_data()
{
    QTest::addColumn<int>("version");
    QTest::addColumn<double>("radiusMm");
    QTest::newRow("v1 Table I") << 1 << 41.0;
    QTest::newRow("v2 Table IA") << 2 << 38.0;
}

void TestCouplingMatrixPanel::shippedGeometryReproducesClosedForm()
{
    QFETCH(int, version);
    QFETCH(double, radiusMm);
    CouplingMatrixPanel panel(ui::AppContext {});
    QVERIFY(panel.loadShippedGeometry(version).hasValue());
    QCOMPARE(spin(panel, "radiusSpinBox")->value(), radiusMm);
    const auto geometry = calibration::SensorGeometry::fromJsonFile(
        dataFile(version == 1 ? "sensor_v1_geometry.json" : "sensor_v2_geometry.json"));
    QVERIFY(geometry.hasValue());
    QCOMPARE(spin(panel, "elementLimitSpinBox")->value(), geometry->elementLimitN());
    const auto expected = calibration::CouplingMatrix::fromGeometry(geometry.value());
    QVERIFY((expected.matrix() - panel.matrix().matrix()).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY(panel.findChild<QLabel *>(QStringLiteral("closedFormLabel"))
                ->text()
                .contains(QStringLiteral("reproduced")));
    QVERIFY(
        panel.findChild<QLabel *>(QStringLiteral("geometryNameLabel"))->text().contains(geometry->name()));
    // The thesis' printed Fz range sits next to ours.
    const double printedFz = geometry->reference()
                                 .value(QStringLiteral("axis_range"))
                                 .toObject()
                                 .value(QStringLiteral("Fz"))
                                 .toDouble();
    QVERIFY(printedFz > 0.0);
    QVERIFY(!cell(panel, "axisTable", 2, 2).isEmpty());
    QVERIFY(cell(panel, "axisTable", 2, 2) != QStringLiteral("—"));
}

void TestCouplingMatrixPanel::pointByPointEditing()
{
    CouplingMatrixPanel panel(ui::AppContext {});
    QVERIFY(panel.loadShippedGeometry(2).hasValue());
    auto *mode = panel.findChild<QComboBox *>(QStringLiteral("geometryModeSelector"));
    QVERIFY(mode);
    mode->setCurrentIndex(mode->findData(int(CouplingMatrixPanel::GeometryMode::Points)));
    QCOMPARE(panel.geometryMode(), CouplingMatrixPanel::GeometryMode::Points);
    QVERIFY(!spin(panel, "radiusSpinBox")->isEnabled());

    auto *points = panel.findChild<QTableWidget *>(QStringLiteral("geometryPointsTable"));
    QVERIFY(points);
    const auto before = panel.matrix().matrix();
    QSignalSpy updated(&panel, &CouplingMatrixPanel::matrixUpdated);
    // Move rod 1's top attachment 5 mm outwards in x.
    const double x = points->item(0, 0)->text().toDouble();
    points->item(0, 0)->setText(QString::number(x + 5.0));
    QTRY_VERIFY_WITH_TIMEOUT(updated.count() == 1, 5000);
    QVERIFY((panel.matrix().matrix() - before).cwiseAbs().maxCoeff() > 1e-3);
    QVERIFY(std::abs(calibration::units::toMm(panel.geometry().topPoints()[0](0)) - (x + 5.0)) < 1e-9);
    auto *error = panel.findChild<QLabel *>(QStringLiteral("errorLabel"));

    // Not a number: refused with a message, M unchanged.
    const auto kept = panel.matrix().matrix();
    points->item(0, 1)->setText(QStringLiteral("abc"));
    QTRY_VERIFY_WITH_TIMEOUT(error->text().contains(QStringLiteral("abc")), 5000);
    QVERIFY(error->text().contains(QStringLiteral("Rod 1")));
    QCOMPARE(panel.matrix().matrix(), kept);

    // A rod of zero length is refused by the geometry.
    for (int c = 0; c < 3; ++c)
        points->item(1, c)->setText(points->item(1, c + 3)->text());
    points->item(0, 1)->setText(QStringLiteral("0"));
    QTRY_VERIFY_WITH_TIMEOUT(error->text().contains(QStringLiteral("refused")), 5000);

    // Back to parameters: the geometry the parameters describe again.
    mode->setCurrentIndex(mode->findData(int(CouplingMatrixPanel::GeometryMode::Parameters)));
    QVERIFY(spin(panel, "radiusSpinBox")->isEnabled());
    QVERIFY((panel.matrix().matrix() - before).cwiseAbs().maxCoeff() < 1e-9);
}

void TestCouplingMatrixPanel::badGeometryKeepsPrevious()
{
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    QVERIFY(writeFile(bad, QStringLiteral("{\"format\": \"splinecell-sensor-geometry\", \"version\": 1, ")));
    CouplingMatrixPanel panel(ui::AppContext {});
    QVERIFY(panel.loadShippedGeometry(1).hasValue());
    const auto before = panel.matrix().matrix();
    const auto result = panel.loadGeometryFile(bad);
    QVERIFY(!result.hasValue());
    QCOMPARE(result.error().file, bad);
    QVERIFY(panel.errorText().contains(bad));
    QCOMPARE(panel.matrix().matrix(), before);
    QCOMPARE(spin(panel, "radiusSpinBox")->value(), 41.0);
}

void TestCouplingMatrixPanel::loadingSetCheck()
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("loading.csv"));
    QVERIFY(writeLoadingSet(file, 0.0005));
    CouplingMatrixPanel panel(ui::AppContext {});
    panel.resize(1100, 720);
    panel.show();
    QVERIFY(panel.loadShippedGeometry(2).hasValue());
    QVERIFY(panel.useShippedElementFits(2).hasValue());
    QSignalSpy checked(&panel, &CouplingMatrixPanel::checkUpdated);
    QVERIFY(panel.loadLoadingSetFile(file).hasValue());
    QTRY_VERIFY_WITH_TIMEOUT(checked.count() >= 1, 5000);
    QVERIFY(panel.checkResult().has_value());
    const auto &result = *panel.checkResult();

    auto *loading = panel.findChild<QTableWidget *>(QStringLiteral("loadingSetTable"));
    QCOMPARE(loading->rowCount(), int(result.cases.size()));
    // A set made from this very calibration with 0.5 mV noise: small errors on every axis.
    for (int a = 0; a < 6; ++a) {
        QVERIFY2(result.maxErrorPctFs[std::size_t(a)] < 5.0, qPrintable(QString::number(a)));
        QCOMPARE(cell(panel, "axisErrorTable", a, 1),
                 QString::number(result.maxErrorPctFs[std::size_t(a)], 'f', 2));
    }
    auto *heat = panel.findChild<ui::HeatMapWidget *>(QStringLiteral("crossTalkHeatMap"));
    QVERIFY(heat);
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
            const double v = result.crossTalkPctFs[std::size_t(a)][std::size_t(b)];
            QVERIFY(std::isnan(v) ? std::isnan(heat->value(a, b)) : heat->value(a, b) == v);
        }
    // The diagonal (loaded = reading axis: the axis' own error) is drawn apart from the
    // cross-talk scale, and the scale is shown.
    QVERIFY(!heat->diagonalLabel().isEmpty());
    QVERIFY(!heat->legendUnit().isEmpty());
    for (int a = 0; a < 6; ++a) {
        QCOMPARE(heat->cellColour(a, a), heat->cellColour(0, 0));
        if (a > 0)
            QCOMPARE(heat->cellColour(a, 0), heat->colourFor(heat->value(a, 0)));
    }
    QVERIFY(heat->cellColour(0, 0) != heat->colourFor(heat->value(0, 0)));
    QVERIFY(std::isfinite(heat->value(2, 2))); // Fz is loaded by the set
    auto *fitted = panel.findChild<QLabel *>(QStringLiteral("fittedMatrixLabel"));
    if (result.fitted.possible) {
        QVERIFY(!cell(panel, "fittedMatrixTable", 0, 0).isEmpty());
        QVERIFY(fitted->text().contains(QStringLiteral("rank")));
    } else {
        QVERIFY(fitted->text().contains(result.fitted.reason));
    }
    QVERIFY(!cell(panel, "geometricMatrixTable", 0, 0).isEmpty());

    // Editing the geometry reruns the check against the new M.
    const double before = result.maxErrorPctFs[0] + result.maxErrorPctFs[3];
    checked.clear();
    spin(panel, "radiusSpinBox")->setValue(45.0);
    QTRY_VERIFY_WITH_TIMEOUT(checked.count() >= 1, 5000);
    QVERIFY(panel.checkResult().has_value());
    QVERIFY(panel.checkResult()->maxErrorPctFs[0] + panel.checkResult()->maxErrorPctFs[3] > before);
}

void TestCouplingMatrixPanel::badLoadingSetKeepsPrevious()
{
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("loading.csv"));
    QVERIFY(writeLoadingSet(good, 0.0));
    const QString bad = dir.filePath(QStringLiteral("bad.csv"));
    QVERIFY(writeFile(bad,
                      QStringLiteral("load_N,dir_x,dir_y,dir_z,point_x_mm,point_y_mm,point_z_mm,element_1_V,"
                                     "element_2_V,element_3_V,element_4_V,element_5_V,element_6_V\n"
                                     "10,0,0,1,0,0,0,0.1,0.1,0.1,0.1,0.1,zero\n")));
    CouplingMatrixPanel panel(ui::AppContext {});
    QVERIFY(panel.useShippedElementFits(2).hasValue());
    QVERIFY(panel.loadShippedGeometry(2).hasValue());
    QVERIFY(panel.loadLoadingSetFile(good).hasValue());
    const int rows = panel.findChild<QTableWidget *>(QStringLiteral("loadingSetTable"))->rowCount();
    const auto result = panel.loadLoadingSetFile(bad);
    QVERIFY(!result.hasValue());
    QCOMPARE(result.error().file, bad);
    QCOMPARE(result.error().line, 2);
    QCOMPARE(result.error().field, QStringLiteral("element_6_V"));
    QVERIFY(panel.errorText().contains(QStringLiteral("element_6_V")));
    QCOMPARE(panel.findChild<QTableWidget *>(QStringLiteral("loadingSetTable"))->rowCount(), rows);
    QVERIFY(panel.checkResult().has_value());
}

void TestCouplingMatrixPanel::screenshotShowsRealData()
{
    CouplingMatrixPanel panel(ui::AppContext {});
    panel.prepareScreenshot();
    QCOMPARE(spin(panel, "radiusSpinBox")->value(), 38.0);
    QVERIFY(panel.matrix().rank() == 6);
    if (QFile::exists(dataFile("sensor_v2_loading_set.csv")))
        QVERIFY(panel.checkResult().has_value());
    QVERIFY(panel.errorText().isEmpty());
}

void TestCouplingMatrixPanel::geometryTableShowsEveryColumnWhole()
{
    // The room the panel has in a 1280 × 800 main window, less the navigation and status bar.
    CouplingMatrixPanel panel(ui::AppContext {});
    panel.resize(1060, 720);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.loadShippedGeometry(2).hasValue());
    auto *points = panel.findChild<QTableWidget *>(QStringLiteral("geometryPointsTable"));
    QTRY_VERIFY2_WITH_TIMEOUT(points->horizontalHeader()->length() <= points->viewport()->width(),
                              qPrintable(QStringLiteral("%1 px of columns in %2 px")
                                             .arg(points->horizontalHeader()->length())
                                             .arg(points->viewport()->width())),
                              5000);
    // And every row: the six rods at once.
    QVERIFY2(points->rowViewportPosition(5) + points->rowHeight(5) <= points->viewport()->height(),
             qPrintable(QString::number(points->viewport()->height())));
    const int widest = points->fontMetrics().horizontalAdvance(QStringLiteral("-000.000"));
    for (int c = 0; c < points->columnCount(); ++c)
        QVERIFY2(points->columnWidth(c) > widest, qPrintable(points->horizontalHeaderItem(c)->text()));
}

QTEST_MAIN(TestCouplingMatrixPanel)
#include "tst_couplingmatrixpanel.moc"
