// The live force panel offscreen, fed by a test-owned WrenchBuffer: latest values and counters,
// pause stops the updates, the window changes the time axis, gauge health, the filter's
// refusal, recording (and a path that cannot be opened), and the screenshot's simulated contact.
#include "core/live/WrenchBuffer.h"
#include "ui/LiveForcePanel.h"
#include "ui/plots/PlotWidget.h"

#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace sc;
using core::live::GaugeStatus;
using core::live::WrenchBuffer;
using core::live::WrenchSample;
using ui::LiveForcePanel;

namespace {

/// @p count samples at 1 kHz from sample @p first, Fz = @p fz, element counts around 400.
std::vector<WrenchSample> stream(std::uint32_t first, int count, double fz, std::int16_t element3 = 0)
{
    std::vector<WrenchSample> out;
    for (int i = 0; i < count; ++i) {
        WrenchSample s;
        s.sequence = first + static_cast<std::uint32_t>(i);
        s.timeS = s.sequence * 0.001;
        for (int e = 0; e < 6; ++e)
            s.counts[static_cast<std::size_t>(e)] = static_cast<std::int16_t>(400 + (i * 7 + e) % 31);
        if (element3 != 0)
            s.counts[2] = element3;
        s.wrench.v = {0.5, -0.25, fz, 0.01, -0.02, 0.003};
        out.push_back(s);
    }
    return out;
}

template<typename T> T *child(QWidget &w, const char *name)
{
    return w.findChild<T *>(QString::fromLatin1(name));
}

} // namespace

class TstLiveForcePanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void noCell()
    {
        LiveForcePanel panel(ui::AppContext {});
        panel.show();
        auto *status = child<QLabel>(panel, "cellStatus");
        QVERIFY(status && status->text().startsWith(QStringLiteral("No cell")));
        QVERIFY(!child<QPushButton>(panel, "tareButton")->isEnabled());
        QVERIFY(!child<QPushButton>(panel, "recordButton")->isEnabled());
        panel.tick(); // nothing to read: no crash
        QCOMPARE(panel.samplesReceived(), std::uint64_t(0));
    }

    void latestValuesAndCounters()
    {
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel panel(ui::AppContext {});
        panel.setBuffer(buffer);
        panel.show();
        buffer->push(stream(0, 1000, -4.5));
        buffer->push(stream(1003, 997, -12.25)); // 3 samples lost on the link
        panel.tick();
        QCOMPARE(panel.samplesReceived(), std::uint64_t(1997));
        QCOMPARE(panel.linkLost(), std::uint64_t(3));
        QCOMPARE(panel.displaySkipped(), std::uint64_t(0));
        QVERIFY2(std::abs(panel.sampleRateHz() - 1000.0) < 1.0,
                 qPrintable(QString::number(panel.sampleRateHz())));
        QCOMPARE(panel.latestWrench().fz(), -12.25);
        QVERIFY2(child<QLabel>(panel, "valueFz")->text().contains(QStringLiteral("-12.25")),
                 qPrintable(child<QLabel>(panel, "valueFz")->text()));
        QVERIFY(
            child<QLabel>(panel, "lostSamples")->text().startsWith(QStringLiteral("lost: 3 on the link")));
        QVERIFY(child<QLabel>(panel, "sampleRate")->text().contains(QStringLiteral("1,000"))
                || child<QLabel>(panel, "sampleRate")->text().contains(QStringLiteral("1000")));
        // The plots hold the window's envelope, newest at t = 0.
        auto *fz = child<ui::plots::PlotWidget>(panel, "plotFz");
        QVERIFY(fz);
        const auto points = fz->seriesData(QStringLiteral("value"));
        QVERIFY(!points.isEmpty());
        QVERIFY(points.last().x() <= 0.0 && points.last().x() > -0.1);
        QCOMPARE(points.last().y(), -12.25);
        QVERIFY(fz->yMin() <= -30.0); // the −30 N threshold stays in view
        QVERIFY(fz->hasReferenceLine(QStringLiteral("thresholdLower")));
        QVERIFY(!child<ui::plots::PlotWidget>(panel, "plotMz")
                     ->hasReferenceLine(QStringLiteral("thresholdLower")));
        // The 30 Hz timer pulls by itself too.
        buffer->push(stream(2000, 100, -7.0));
        QTRY_COMPARE_WITH_TIMEOUT(panel.latestWrench().fz(), -7.0, 5000);
    }

    void pauseStopsUpdates()
    {
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel panel(ui::AppContext {});
        panel.setBuffer(buffer);
        buffer->push(stream(0, 500, -3.0));
        panel.tick();
        child<QPushButton>(panel, "pauseButton")->click();
        QVERIFY(panel.isPaused());
        QCOMPARE(child<QPushButton>(panel, "pauseButton")->text(), QStringLiteral("Resume"));
        const QString shown = child<QLabel>(panel, "valueFz")->text();
        const auto pointsBefore
            = child<ui::plots::PlotWidget>(panel, "plotFz")->seriesData(QStringLiteral("value"));
        buffer->push(stream(500, 500, -20.0));
        panel.tick();
        QCOMPARE(child<QLabel>(panel, "valueFz")->text(), shown);
        QCOMPARE(child<ui::plots::PlotWidget>(panel, "plotFz")->seriesData(QStringLiteral("value")),
                 pointsBefore);
        QCOMPARE(panel.samplesReceived(), std::uint64_t(1000)); // counters keep counting
        child<QPushButton>(panel, "pauseButton")->click();
        QVERIFY(!panel.isPaused());
        QCOMPARE(panel.latestWrench().fz(), -20.0);
        QVERIFY(child<QLabel>(panel, "valueFz")->text().contains(QStringLiteral("-20.00")));
    }

    void windowChange()
    {
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel panel(ui::AppContext {});
        panel.setBuffer(buffer);
        buffer->push(stream(0, 20000, -5.0)); // 20 s
        panel.tick();
        auto *fx = child<ui::plots::PlotWidget>(panel, "plotFx");
        QCOMPARE(fx->xMin(), -10.0);
        QVERIFY(fx->seriesData(QStringLiteral("value")).first().x() >= -10.05);
        child<QSpinBox>(panel, "windowSeconds")->setValue(3);
        QCOMPARE(panel.windowSeconds(), 3);
        QCOMPARE(fx->xMin(), -3.0);
        QCOMPARE(fx->xMax(), 0.0);
        const auto points = fx->seriesData(QStringLiteral("value"));
        QVERIFY(!points.isEmpty());
        QVERIFY2(points.first().x() >= -3.01, qPrintable(QString::number(points.first().x())));
        QVERIFY(points.size() <= 2 * LiveForcePanel::kBucketsPerWindow + 2);
        panel.setWindowSeconds(120); // clamped
        QCOMPARE(panel.windowSeconds(), 60);
        QVERIFY(fx->seriesData(QStringLiteral("value")).first().x() < -19.0); // the whole 20 s now
    }

    void gaugeHealthAndRawVoltages()
    {
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel panel(ui::AppContext {});
        panel.setBuffer(buffer);
        panel.show();
        buffer->push(stream(0, 600, -1.0, -32768)); // element 3: open bridge
        panel.tick();
        const auto status = panel.gaugeStatus();
        QCOMPARE(status[0], GaugeStatus::Ok);
        QCOMPARE(status[2], GaugeStatus::OpenBridge);
        QCOMPARE(child<QLabel>(panel, "gauge3")->accessibleDescription(), QStringLiteral("open bridge"));
        QVERIFY(child<QLabel>(panel, "gauge3")->toolTip().contains(QStringLiteral("element 3: open bridge")));
        QVERIFY(!child<QWidget>(panel, "rawGroup")->isVisible());
        child<QPushButton>(panel, "rawToggle")->click();
        QVERIFY(child<QWidget>(panel, "rawGroup")->isVisible());
        QVERIFY2(child<QLabel>(panel, "rawE3")->text().contains(QStringLiteral("-2.5000 V (-32768)")),
                 qPrintable(child<QLabel>(panel, "rawE3")->text()));
    }

    void filterRefusesNyquist()
    {
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel panel(ui::AppContext {});
        panel.setBuffer(buffer);
        buffer->push(stream(0, 1000, -1.0));
        panel.tick();
        auto bad = panel.setFilter(core::live::LowPassFilter::Kind::Butterworth2, 600.0);
        QVERIFY(!bad.hasValue());
        QCOMPARE(bad.error().field, QStringLiteral("cutoffHz"));
        QVERIFY(child<QLabel>(panel, "filterStatus")->text().startsWith(QStringLiteral("unfiltered")));
        QVERIFY(panel.setFilter(core::live::LowPassFilter::Kind::FirstOrder, 5.0).hasValue());
        QCOMPARE(child<QLabel>(panel, "filterStatus")->text(), QStringLiteral("1st order 5 Hz"));
        // A step from −1 N to −11 N, filtered at 5 Hz: 10 ms later the display is far from −11 N.
        buffer->push(stream(1000, 10, -11.0));
        panel.tick();
        QVERIFY2(panel.latestWrench().fz() > -5.0, qPrintable(QString::number(panel.latestWrench().fz())));
    }

    void recording()
    {
        QTemporaryDir dir;
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel panel(ui::AppContext {});
        panel.setBuffer(buffer);
        const QString path = dir.filePath(QStringLiteral("live.csv"));
        QVERIFY(panel.startRecording(path).hasValue());
        QVERIFY(panel.isRecording());
        buffer->push(stream(0, 1500, -2.0));
        panel.tick();
        QTRY_VERIFY_WITH_TIMEOUT(
            (panel.tick(),
             child<QLabel>(panel, "recordStatus")->text().contains(QStringLiteral("1,500 samples"))
                 || child<QLabel>(panel, "recordStatus")->text().contains(QStringLiteral("1500 samples"))),
            10000);
        QVERIFY(
            child<QLabel>(panel, "recordStatus")->text().startsWith(QStringLiteral("● recording live.csv")));
        QCOMPARE(child<QPushButton>(panel, "recordButton")->text(), QStringLiteral("Stop recording"));
        panel.stopRecording();
        QVERIFY(!panel.isRecording());
        QVERIFY(child<QLabel>(panel, "recordStatus")->text().startsWith(QStringLiteral("saved live.csv")));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        int rows = 0;
        while (!f.atEnd())
            rows += f.readLine().startsWith('#') ? 0 : 1;
        QCOMPARE(rows, 1501); // the column line and every sample

        const QString bad = dir.filePath(QStringLiteral("missing/folder/x.csv"));
        auto refused = panel.startRecording(bad);
        QVERIFY(!refused.hasValue());
        QVERIFY(child<QLabel>(panel, "recordStatus")->text().contains(bad));
        QVERIFY(!panel.isRecording());
    }

    void screenshotShowsSimulatedContact()
    {
        LiveForcePanel panel(ui::AppContext {});
        panel.resize(1200, 800);
        panel.prepareScreenshot();
        QVERIFY(panel.buffer());
        QVERIFY(panel.buffer()->size() > 5000);
        auto *fz = child<ui::plots::PlotWidget>(panel, "plotFz");
        const auto points = fz->seriesData(QStringLiteral("value"));
        QVERIFY(points.size() > 100);
        double lowest = 0.0;
        for (const QPointF &p : points)
            lowest = std::min(lowest, p.y());
        QVERIFY2(lowest < -2.0, qPrintable(QString::number(lowest))); // the shaft pressed on the part
        QVERIFY(std::abs(panel.sampleRateHz() - 1000.0) < 5.0);
        QCOMPARE(panel.linkLost(), std::uint64_t(0));
    }

    void livePlotsAreAliasedThinLines()
    {
        LiveForcePanel panel(ui::AppContext {});
        for (const char *name : {"plotFx", "plotFy", "plotFz", "plotMx", "plotMy", "plotMz"}) {
            auto *plot = child<ui::plots::PlotWidget>(panel, name);
            QVERIFY(plot);
            QVERIFY(!plot->antialiased());
            QCOMPARE(plot->lineWidth(), 1.0);
        }
    }

    void traceBreaksAtAGapInTheStream()
    {
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel panel(ui::AppContext {});
        panel.setBuffer(buffer);
        panel.show();
        buffer->push(stream(0, 500, -2.0));
        // One second without samples (sequence numbers go on: nothing was lost on the link).
        auto later = stream(500, 500, -8.0);
        for (auto &s : later)
            s.timeS += 1.0;
        buffer->push(later);
        panel.tick();
        auto *fz = child<ui::plots::PlotWidget>(panel, "plotFz");
        QCOMPARE(fz->segmentCount(QStringLiteral("value")), 2);
        // A stream without pauses stays one line.
        auto steady = std::make_shared<WrenchBuffer>(100000);
        LiveForcePanel other(ui::AppContext {});
        other.setBuffer(steady);
        other.show();
        steady->push(stream(0, 2000, -3.0));
        other.tick();
        QCOMPARE(child<ui::plots::PlotWidget>(other, "plotFz")->segmentCount(QStringLiteral("value")), 1);
    }

    void filterNoneNeedsNoCutoff()
    {
        LiveForcePanel panel(ui::AppContext {});
        auto *cutoff = child<QWidget>(panel, "filterCutoff");
        auto *status = child<QLabel>(panel, "filterStatus");
        QVERIFY(cutoff && status);
        QVERIFY(!cutoff->isEnabled());
        QVERIFY(status->isHidden());
        QVERIFY(panel.setFilter(core::live::LowPassFilter::Kind::FirstOrder, 5.0).hasValue());
        QVERIFY(cutoff->isEnabled());
        QVERIFY(!status->isHidden());
        QVERIFY(panel.setFilter(core::live::LowPassFilter::Kind::None, 5.0).hasValue());
        QVERIFY(!cutoff->isEnabled());
        QVERIFY(status->isHidden());
    }

    void thresholdLinesAreAsThinAsTheTrace()
    {
        LiveForcePanel panel(ui::AppContext {});
        for (const char *name : {"plotFx", "plotFy", "plotFz"}) {
            auto *plot = child<ui::plots::PlotWidget>(panel, name);
            QCOMPARE(plot->referenceLineWidth(QStringLiteral("thresholdLower")), plot->lineWidth());
            QCOMPARE(plot->referenceLineWidth(QStringLiteral("thresholdUpper")), plot->lineWidth());
        }
    }

    void hiddenBehindAnotherPanelDrawsWhenShown()
    {
        auto buffer = std::make_shared<WrenchBuffer>(100000);
        QStackedWidget window;
        auto *other = new QWidget(&window);
        auto *panel = new LiveForcePanel(ui::AppContext {}, &window);
        window.addWidget(other);
        window.addWidget(panel);
        window.setCurrentWidget(other);
        window.show();
        panel->setBuffer(buffer);
        buffer->push(stream(0, 500, -4.0));
        panel->tick();
        // Counted and folded, but not drawn while another page is in front.
        QCOMPARE(panel->samplesReceived(), std::uint64_t(500));
        QCOMPARE(panel->latestWrench().fz(), -4.0);
        auto *fz = child<ui::plots::PlotWidget>(*panel, "plotFz");
        QVERIFY(fz->seriesData(QStringLiteral("value")).isEmpty());
        window.setCurrentWidget(panel);
        const auto points = fz->seriesData(QStringLiteral("value"));
        QVERIFY(!points.isEmpty());
        QCOMPARE(points.last().y(), -4.0);
    }
};

QTEST_MAIN(TstLiveForcePanel)
#include "tst_liveforcepanel.moc"
