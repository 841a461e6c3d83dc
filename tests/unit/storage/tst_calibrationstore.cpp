// Accepted calibrations in a real SQLite file: versions, the one active calibration, earlier
// versions retrievable, access level enforced, audit record written, atomic on error.
#include "calibration/CalibrationDocument.h"
#include "core/access/AuditLog.h"
#include "core/storage/CalibrationStore.h"
#include "core/storage/Database.h"

#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <limits>

using namespace sc::calibration;
using namespace sc::core;
using namespace sc::core::storage;

namespace {

CalibrationDocument shipped()
{
    auto doc = CalibrationDocument::loadFile(
        QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/sensor_v2_calibration.json"));
    return *doc;
}

int count(Database &db, const QString &sql)
{
    QSqlQuery q(db.connection());
    if (!q.exec(sql) || !q.next())
        return -1;
    return q.value(0).toInt();
}

const access::Session kTechnician = access::Session::loggedIn(
    QStringLiteral("tess"), access::AccessLevel::Technician, QDateTime::currentDateTimeUtc());

} // namespace

class TstCalibrationStore : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void acceptVersionsAndActive()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("cal.db")));
        QVERIFY2(db.hasValue(), qPrintable(db ? QString() : db.error().toString()));
        CalibrationStore store(**db);
        QVERIFY(!store.active()->has_value());

        CalibrationDocument doc = shipped();
        auto v1 = store.accept(doc, kTechnician);
        QVERIFY2(v1.hasValue(), qPrintable(v1 ? QString() : v1.error().toString()));
        QCOMPARE(v1->version, 1);
        QVERIFY(v1->active);
        QVERIFY(!v1->withinTolerance); // the thesis' version-2 fits fail 1 % FS
        QCOMPARE(v1->acceptedBy, QStringLiteral("tess"));

        doc.notes = QStringLiteral("second calibration");
        doc.elements[0].slopeVPerN *= 1.01;
        auto v2 = store.accept(doc, kTechnician);
        QVERIFY(v2.hasValue());
        QCOMPARE(v2->version, 2);
        auto other = doc;
        other.sensorSerial = QStringLiteral("other-sensor");
        auto o1 = store.accept(other, kTechnician, false);
        QVERIFY(o1.hasValue());
        QCOMPARE(o1->version, 1);
        QVERIFY(!o1->active);

        // One active: the last one accepted as active.
        QCOMPARE(count(**db, QStringLiteral("SELECT COUNT(*) FROM calibrations WHERE is_active = 1")), 1);
        auto active = store.active();
        QVERIFY(active.hasValue() && active->has_value());
        QCOMPARE((*active)->info.id, v2->id);
        QCOMPARE((*active)->document.notes, QStringLiteral("second calibration"));

        // Earlier versions stay retrievable, unchanged.
        auto first = store.loadVersion(QStringLiteral("thesis-v2"), 1);
        QVERIFY(first.hasValue());
        QCOMPARE(first->document.fit(1)->slopeVPerN, shipped().fit(1)->slopeVPerN);
        QVERIFY(!first->info.active);
        QVERIFY(!store.loadVersion(QStringLiteral("thesis-v2"), 9).hasValue());

        auto all = store.list();
        QVERIFY(all.hasValue());
        QCOMPARE(all->size(), std::size_t(3));
        QCOMPARE(store.list(QStringLiteral("thesis-v2"))->size(), std::size_t(2));

        // Points stored with their flags: 6 elements × 11 rows per calibration.
        QCOMPARE(count(**db,
                       QStringLiteral("SELECT COUNT(*) FROM calibration_points WHERE calibration_id = %1")
                           .arg(v1->id)),
                 66);

        // Activate the earlier version again.
        QVERIFY(store.activate(v1->id, kTechnician).hasValue());
        QCOMPARE((*store.active())->info.id, v1->id);
        QCOMPARE(count(**db, QStringLiteral("SELECT COUNT(*) FROM calibrations WHERE is_active = 1")), 1);

        // Audit log: three acceptances and one activation.
        QSqlDatabase c = (*db)->connection();
        auto audit = access::AuditLog::list(c);
        QVERIFY(audit.hasValue());
        int accepts = 0;
        int activations = 0;
        for (const auto &r : *audit) {
            accepts += r.action == QLatin1String("calibration.accept") ? 1 : 0;
            activations += r.action == QLatin1String("calibration.activate") ? 1 : 0;
        }
        QCOMPARE(accepts, 3);
        QCOMPARE(activations, 1);
    }

    void activeChainUsesTheActiveFits()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("cal.db")));
        QVERIFY(db.hasValue());
        CalibrationStore store(**db);
        auto none = store.activeChain();
        QVERIFY2(none.hasValue(), qPrintable(none ? QString() : none.error().toString()));
        QVERIFY(!none->has_value()); // nothing accepted: the caller falls back to the sensor's own

        CalibrationDocument doc = shipped();
        doc.elements[2].slopeVPerN *= 1.02;
        QVERIFY(store.accept(doc, kTechnician).hasValue());
        auto chain = store.activeChain();
        QVERIFY2(chain.hasValue(), qPrintable(chain ? QString() : chain.error().toString()));
        QVERIFY(chain->has_value());
        QCOMPARE((**chain).slopesVPerN()[2], doc.elements[2].slopeVPerN);
        QCOMPARE((**chain).interceptsV()[5], doc.elements[5].interceptV);
        QCOMPARE((**chain).coupling(), *doc.couplingMatrix);

        // Accepted but not made active: the active one stays in use.
        CalibrationDocument later = doc;
        later.elements[2].slopeVPerN *= 1.5;
        QVERIFY(store.accept(later, kTechnician, false).hasValue());
        QCOMPARE((**store.activeChain()).slopesVPerN()[2], doc.elements[2].slopeVPerN);
    }

    void persistsAcrossReopen()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cal.db"));
        qint64 id = 0;
        {
            auto db = Database::open(path);
            QVERIFY(db.hasValue());
            CalibrationStore store(**db);
            auto info = store.accept(shipped(), kTechnician);
            QVERIFY2(info.hasValue(), qPrintable(info ? QString() : info.error().toString()));
            id = info->id;
        }
        auto db = Database::open(path);
        QVERIFY(db.hasValue());
        CalibrationStore store(**db);
        auto active = store.active();
        QVERIFY(active.hasValue() && active->has_value());
        QCOMPARE((*active)->info.id, id);
        QVERIFY((*active)->document.canConvert());
    }

    void refusals_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<QString>("message");
        QTest::newRow("operator may not accept") << 0 << "technician";
        QTest::newRow("no serial") << 1 << "serial";
        QTest::newRow("empty") << 2 << "empty";
        QTest::newRow("active but cannot convert") << 3 << "cannot make this calibration active";
        QTest::newRow("zero coupling matrix") << 4 << "singular";
        QTest::newRow("two equal rows") << 5 << "singular";
        QTest::newRow("slope of 1e-300 V/N") << 6 << "singular";
        QTest::newRow("voltage matrix with a NaN") << 7 << "not finite";
    }
    void refusals()
    {
        QFETCH(int, kind);
        QFETCH(QString, message);
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("cal.db")));
        CalibrationStore store(**db);
        CalibrationDocument doc = shipped();
        access::Session by = kTechnician;
        if (kind == 0)
            by = access::Session::anonymousOperator();
        if (kind == 1)
            doc.sensorSerial.clear();
        if (kind == 2) {
            doc.elements.clear();
            doc.voltageMatrix.reset();
        }
        if (kind == 3)
            doc.couplingMatrix.reset();
        if (kind == 4) // every wrench would read zero: the force limits would never trip
            doc.couplingMatrix = Matrix6::Zero();
        if (kind == 5)
            doc.couplingMatrix->row(1) = doc.couplingMatrix->row(0);
        if (kind == 6)
            doc.elements[2].slopeVPerN = 1e-300;
        if (kind == 7) {
            doc.voltageMatrix = Matrix6::Identity();
            (*doc.voltageMatrix)(3, 3) = std::numeric_limits<double>::quiet_NaN();
        }
        auto r = store.accept(doc, by);
        QVERIFY(!r.hasValue());
        QVERIFY2(r.error().message.contains(message, Qt::CaseInsensitive), qPrintable(r.error().toString()));
        QCOMPARE(count(**db, QStringLiteral("SELECT COUNT(*) FROM calibrations")), 0);
    }

    void atomicWhenAWriteFails()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("cal.db")));
        CalibrationStore store(**db);
        auto first = store.accept(shipped(), kTechnician);
        QVERIFY2(first.hasValue(), qPrintable(first ? QString() : first.error().toString()));
        // Make the database refuse the points of element 6, half-way through the second acceptance.
        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral(
            "CREATE TRIGGER refuse_six BEFORE INSERT ON calibration_points WHEN NEW.element = 6 "
            "BEGIN SELECT RAISE(ABORT, 'injected failure'); END")));
        const int pointsBefore = count(**db, QStringLiteral("SELECT COUNT(*) FROM calibration_points"));
        auto second = store.accept(shipped(), kTechnician);
        QVERIFY(!second.hasValue());
        QVERIFY2(second.error().message.contains(QStringLiteral("injected failure")),
                 qPrintable(second.error().toString()));
        // Nothing of the second acceptance remains; the first is still the active one.
        QCOMPARE(count(**db, QStringLiteral("SELECT COUNT(*) FROM calibrations")), 1);
        QCOMPARE(count(**db, QStringLiteral("SELECT COUNT(*) FROM calibration_points")), pointsBefore);
        QCOMPARE((*store.active())->info.id, first->id);
        QVERIFY(q.exec(QStringLiteral("DROP TRIGGER refuse_six")));
        auto third = store.accept(shipped(), kTechnician);
        QVERIFY(third.hasValue());
        QCOMPARE(third->version, 2); // the failed attempt used no version number
    }
};

QTEST_GUILESS_MAIN(TstCalibrationStore)
#include "tst_calibrationstore.moc"
