// Payload compensation in the reading path: a sensor with a zero offset holds a gripper and
// shaft whose centre of mass is off the axis, and touches something; the reader, given the
// payload and a tare taken at θ = 0, reads the same contact wrench at θ = 0 and at θ = 90°,
// and the tare keeps the sensor's offset alone (the residual), whatever θ it was taken at.
#include "core/assembly/ForceReader.h"
#include "core/live/PayloadCompensation.h"
#include "core/sim/ThesisSensor.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace sc;
using calibration::Wrench;

namespace {

/// A DAQ that answers the counts of whatever wrench (sensor frame) the test puts on it.
class FakeSensorLink : public core::cell::SensorLink
{
public:
    explicit FakeSensorLink(calibration::SensorChain chain)
        : m_chain(std::move(chain))
    { }
    void setWrench(const Wrench &sensorFrame) { m_wrench = sensorFrame; }

    QString description() const override { return QStringLiteral("fake"); }
    calibration::Expected<void> open() override { return {}; }
    void close() override { }
    bool isOpen() const override { return true; }
    calibration::Expected<core::cell::RawSample> read() override
    {
        core::cell::RawSample s;
        s.counts = m_chain.countsFromWrench(m_wrench);
        s.sequence = m_sequence++;
        return s;
    }
    core::cell::SensorLinkStats stats() const override { return {}; }

private:
    calibration::SensorChain m_chain;
    Wrench m_wrench;
    std::uint32_t m_sequence = 0;
};

Wrench wrench(double fx, double fy, double fz, double mx, double my, double mz)
{
    Wrench w;
    w.v = {fx, fy, fz, mx, my, mz};
    return w;
}

/// One ADC count is a few tens of mN on the thesis sensor: compare to that.
void compareWrench(const Wrench &actual, const Wrench &expected, const char *what)
{
    for (std::size_t i = 0; i < Wrench::kAxes; ++i) {
        const double tolerance = i < 3 ? 0.15 : 0.01; // N, N·m: a few counts through M
        QVERIFY2(std::abs(actual.v[i] - expected.v[i]) <= tolerance,
                 qPrintable(QStringLiteral("%1: %2 is %3, expected %4")
                                .arg(QLatin1String(what), QLatin1String(Wrench::kAxisNames[i]))
                                .arg(actual.v[i])
                                .arg(expected.v[i])));
    }
}

} // namespace

class TstForceReader : public QObject
{
    Q_OBJECT

private:
    Wrench m_offset = wrench(0.4, -0.3, 1.5, 0.02, -0.01, 0.005); ///< the sensor's zero error

private Q_SLOTS:
    void sameContactAtEveryTheta_data()
    {
        QTest::addColumn<double>("massKg");
        QTest::addColumn<double>("comX");
        QTest::addColumn<double>("comY");
        QTest::addColumn<double>("comZ");
        QTest::addColumn<Wrench>("contact"); // base axes
        QTest::newRow("no contact, CoM off axis in x")
            << 1.2 << 0.02 << 0.0 << -0.08 << wrench(0, 0, 0, 0, 0, 0);
        QTest::newRow("push on the hole face, CoM off in x and y")
            << 1.2 << 0.015 << -0.01 << -0.08 << wrench(3.0, -2.0, 20.0, 0.4, 0.6, 0.0);
        QTest::newRow("light gripper, lateral contact")
            << 0.5 << -0.01 << 0.02 << -0.05 << wrench(-5.0, 4.0, 8.0, -0.3, -0.2, 0.05);
    }

    void sameContactAtEveryTheta()
    {
        QFETCH(double, massKg);
        QFETCH(double, comX);
        QFETCH(double, comY);
        QFETCH(double, comZ);
        QFETCH(Wrench, contact);
        auto chain = core::sim::ThesisSensor::chain();
        QVERIFY(chain.hasValue());
        FakeSensorLink link(*chain);
        core::assembly::ForceReader reader(link, *chain);
        auto payload = core::live::PayloadCompensation::create({massKg, comX, comY, comZ});
        QVERIFY(payload.hasValue());
        reader.setPayload(*payload);

        // Tare in free space at θ = 0: offset plus the payload's weight on the sensor.
        link.setWrench(m_offset
                       + payload->payloadWrench(core::live::PayloadCompensation::scaraOrientation(0.0)));
        QVERIFY(reader.tare(16, 0.0).hasValue());
        compareWrench(reader.bias(), m_offset, "the residual bias");

        // Back and forth: the reader keeps the rotation of the last θ, and must notice each change.
        for (const double thetaDeg : {0.0, 90.0, 90.0, 0.0, -45.0, 90.0}) {
            const double theta = thetaDeg * std::numbers::pi / 180.0;
            const auto orientation = core::live::PayloadCompensation::scaraOrientation(theta);
            // The sensor turns with joint 4: it sees the base-frame contact turned back by θ.
            const Wrench contactInSensor = core::assembly::ForceReader::toBase(contact, -theta);
            link.setWrench(m_offset + payload->payloadWrench(orientation) + contactInSensor);
            auto read = reader.read(theta);
            QVERIFY(read.hasValue());
            compareWrench(*read, contact, qPrintable(QStringLiteral("θ = %1°").arg(thetaDeg)));
        }

        // Without the compensation (nor a tare), the same reading is not the contact alone.
        core::assembly::ForceReader plain(link, *chain);
        auto uncompensated = plain.read(std::numbers::pi / 2);
        QVERIFY(uncompensated.hasValue());
        QVERIFY(std::abs(uncompensated->fz() - contact.fz()) > 0.5 * massKg * 9.8);
    }

    void tareAtAnotherThetaKeepsTheSameResidual()
    {
        auto chain = core::sim::ThesisSensor::chain();
        QVERIFY(chain.hasValue());
        FakeSensorLink link(*chain);
        core::assembly::ForceReader reader(link, *chain);
        auto payload = core::live::PayloadCompensation::create({1.2, 0.02, -0.01, -0.08});
        QVERIFY(payload.hasValue());
        reader.setPayload(*payload);
        const double theta = std::numbers::pi / 2;
        link.setWrench(m_offset
                       + payload->payloadWrench(core::live::PayloadCompensation::scaraOrientation(theta)));
        QVERIFY(reader.tare(16, theta).hasValue());
        compareWrench(reader.bias(), m_offset, "the residual bias taken at θ = 90°");
        // Back at θ = 0 in free space: nothing but zero.
        link.setWrench(m_offset
                       + payload->payloadWrench(core::live::PayloadCompensation::scaraOrientation(0.0)));
        auto read = reader.read(0.0);
        QVERIFY(read.hasValue());
        compareWrench(*read, Wrench {}, "free space at θ = 0");
    }
};

QTEST_GUILESS_MAIN(TstForceReader)
#include "tst_forcereader.moc"
