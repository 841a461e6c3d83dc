// Payload compensation: known mass and centre of mass at several θ (the SCARA's gravity does
// not change with θ), a horizontal tool axis, and every refused input.
#include "calibration/Units.h"
#include "core/live/PayloadCompensation.h"

#include <Eigen/Geometry>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace sc::core::live;
using sc::calibration::Wrench;
using sc::calibration::units::kStandardGravity;

class TstPayloadCompensation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void scaraAtSeveralTheta_data()
    {
        QTest::addColumn<double>("massKg");
        QTest::addColumn<double>("cx");
        QTest::addColumn<double>("cy");
        QTest::addColumn<double>("cz");
        QTest::addColumn<double>("thetaDeg");
        for (double theta : {0.0, 30.0, 90.0, -135.0, 277.0}) {
            QTest::addRow("1.2 kg on axis, θ=%g°", theta) << 1.2 << 0.0 << 0.0 << -0.08 << theta;
            QTest::addRow("0.5 kg off axis, θ=%g°", theta) << 0.5 << 0.01 << -0.02 << -0.06 << theta;
        }
    }

    void scaraAtSeveralTheta()
    {
        QFETCH(double, massKg);
        QFETCH(double, cx);
        QFETCH(double, cy);
        QFETCH(double, cz);
        QFETCH(double, thetaDeg);
        auto comp = PayloadCompensation::create({massKg, cx, cy, cz});
        QVERIFY2(comp.hasValue(), qPrintable(comp ? QString() : comp.error().toString()));
        const double theta = thetaDeg * std::numbers::pi / 180.0;
        // What the sensor feels holding the payload still (FRAMES.md: the weight reads Fz = +m·g),
        // with the moment of the weight about the sensor origin: M = c × (0, 0, m·g).
        const double w = massKg * kStandardGravity;
        Wrench reading;
        reading.v = {0.0, 0.0, w, cy * w, -cx * w, 0.0};
        const Wrench payload = comp->payloadWrench(PayloadCompensation::scaraOrientation(theta));
        for (std::size_t i = 0; i < 6; ++i)
            QVERIFY2(std::abs(payload.v[i] - reading.v[i]) < 1e-12, qPrintable(QString::number(i)));
        // A contact on top of the weight is what is left.
        Wrench contact;
        contact.v = {1.5, -2.0, -12.0, 0.05, -0.1, 0.02};
        const Wrench out = comp->compensate(reading + contact, theta);
        for (std::size_t i = 0; i < 6; ++i)
            QVERIFY2(std::abs(out.v[i] - contact.v[i]) < 1e-12, qPrintable(QString::number(i)));
    }

    void horizontalToolAxis()
    {
        // Another robot, tool axis along the base −X (S turned by +90° about the base Y): gravity
        // lies along the sensor's +X, so the weight reads in Fx, and a centre of mass along the
        // tool axis gives a moment about Y.
        const Eigen::Matrix3d sensorToBase
            = Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
        const Eigen::Vector3d g = PayloadCompensation::gravityInSensor(sensorToBase);
        QVERIFY(std::abs(g.x() - kStandardGravity) < 1e-12);
        QVERIFY(std::abs(g.z()) < 1e-12);
        auto comp = PayloadCompensation::create({2.0, 0.0, 0.0, -0.1});
        QVERIFY(comp.hasValue());
        const Wrench p = comp->payloadWrench(sensorToBase);
        const double w = 2.0 * kStandardGravity;
        QVERIFY(std::abs(p.fx() + w) < 1e-9);
        QVERIFY(std::abs(p.fz()) < 1e-9);
        QVERIFY(std::abs(p.my() - 0.1 * w) < 1e-9); // c × F = (0,0,−0.1) × (−w,0,0) = (0, 0.1w, 0)
    }

    void noPayloadPassesThrough()
    {
        PayloadCompensation none;
        Wrench w;
        w.v = {1, 2, 3, 4, 5, 6};
        QCOMPARE(none.compensate(w, 1.0), w);
    }

    void refused_data()
    {
        QTest::addColumn<double>("massKg");
        QTest::addColumn<double>("cx");
        QTest::addColumn<double>("cz");
        QTest::addColumn<QString>("field");
        QTest::newRow("negative mass") << -0.1 << 0.0 << 0.0 << QStringLiteral("mass_kg");
        QTest::newRow("NaN mass") << std::nan("") << 0.0 << 0.0 << QStringLiteral("mass_kg");
        QTest::newRow("20 kg") << 20.0 << 0.0 << 0.0 << QStringLiteral("mass_kg");
        QTest::newRow("infinite com x")
            << 1.0 << std::numeric_limits<double>::infinity() << 0.0 << QStringLiteral("com_x_m");
        QTest::newRow("com z 2 m") << 1.0 << 0.0 << -2.0 << QStringLiteral("com_z_m");
    }

    void refused()
    {
        QFETCH(double, massKg);
        QFETCH(double, cx);
        QFETCH(double, cz);
        QFETCH(QString, field);
        auto comp = PayloadCompensation::create({massKg, cx, 0.0, cz});
        QVERIFY(!comp.hasValue());
        QCOMPARE(comp.error().field, field);
    }
};

QTEST_GUILESS_MAIN(TstPayloadCompensation)
#include "tst_payloadcompensation.moc"
