#include "core/device/PortEnumerator.h"

#include <QSerialPortInfo>
#include <QTest>

using sc::core::device::AvailablePort;
using sc::core::device::PortEnumerator;

/// Port enumeration as plain values: the same ports, fields and order as the serial-port API.
class TestPortEnumerator : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sameAsTheSerialPortApi()
    {
        const auto infos = QSerialPortInfo::availablePorts();
        const std::vector<AvailablePort> ports = PortEnumerator::availablePorts();
        QCOMPARE(ports.size(), static_cast<std::size_t>(infos.size()));
        for (std::size_t i = 0; i < ports.size(); ++i) {
            const QSerialPortInfo &info = infos[static_cast<qsizetype>(i)];
            const AvailablePort &p = ports[i];
            QCOMPARE(p.path, info.systemLocation());
            QCOMPARE(p.name, info.portName());
            QCOMPARE(p.description, info.description());
            QCOMPARE(p.manufacturer, info.manufacturer());
            QCOMPARE(p.serialNumber, info.serialNumber());
            QCOMPARE(p.vendorId.has_value(), info.hasVendorIdentifier());
            if (p.vendorId)
                QCOMPARE(*p.vendorId, info.vendorIdentifier());
            QCOMPARE(p.productId.has_value(), info.hasProductIdentifier());
            if (p.productId)
                QCOMPARE(*p.productId, info.productIdentifier());
            QVERIFY(!p.path.isEmpty());
        }
    }
};

QTEST_MAIN(TestPortEnumerator)
#include "tst_portenumerator.moc"
