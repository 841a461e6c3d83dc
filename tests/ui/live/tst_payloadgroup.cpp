// The Live forces panel's payload group on a real CellSession and SQLite file: an engineer's
// save reaches the worker, is stored (metres, audited) and comes back as "saved … by"; a new
// panel on the same file shows it; an operator sees the group locked with the reason, and core
// refuses an operator's save that bypasses the buttons.
#include "core/access/AuditLog.h"
#include "core/live/TareStore.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"
#include "ui/LiveForcePanel.h"

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace sc;

namespace {
template<typename T> T *child(QWidget &w, const char *name)
{
    return w.findChild<T *>(QString::fromLatin1(name));
}
constexpr int kWaitMs = 20000;

core::access::Session session(core::access::AccessLevel level, const QString &name)
{
    return core::access::Session::loggedIn(name, level, QDateTime::currentDateTimeUtc());
}
} // namespace

class TstPayloadGroup : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void engineerSavesAndItIsPersisted()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cell.db"));
        auto db = core::storage::Database::open(path);
        QVERIFY(db.hasValue());
        core::session::CellSession::Options options;
        options.databasePath = path;
        options.connectOnStart = false;
        {
            core::session::CellSession cell(options);
            ui::AppContext context;
            context.database = db->get();
            context.databasePath = path;
            context.cell = &cell;
            ui::LiveForcePanel live(context);
            live.show();
            live.setSession(session(core::access::AccessLevel::Engineer, QStringLiteral("eve")));
            auto *save = child<QPushButton>(live, "payloadSave");
            QVERIFY(save->isEnabled());
            QVERIFY(child<QLabel>(live, "payloadLabel")->text().startsWith(QStringLiteral("no payload")));

            child<QDoubleSpinBox>(live, "payloadMass")->setValue(1.2);
            child<QDoubleSpinBox>(live, "payloadComX")->setValue(15.0);
            child<QDoubleSpinBox>(live, "payloadComY")->setValue(-10.0);
            child<QDoubleSpinBox>(live, "payloadComZ")->setValue(-80.0);
            save->click();
            QTRY_VERIFY_WITH_TIMEOUT(
                child<QLabel>(live, "payloadLabel")->text().contains(QStringLiteral("by eve")), kWaitMs);
        }
        auto latest = core::live::TareStore(**db).latestPayload();
        QVERIFY(latest.hasValue() && latest->has_value());
        QCOMPARE((*latest)->payload.massKg, 1.2);
        QVERIFY(std::abs((*latest)->payload.comX - 0.015) < 1e-12);
        QVERIFY(std::abs((*latest)->payload.comZ + 0.080) < 1e-12);
        QCOMPARE((*latest)->savedBy, QStringLiteral("eve"));
        QSqlDatabase connection = (*db)->connection();
        auto log = core::access::AuditLog::list(connection);
        QVERIFY(log.hasValue());
        QVERIFY(std::any_of(log->begin(), log->end(), [](const core::access::AuditRecord &r) {
            return r.action == QStringLiteral("payload.save") && r.actor == QStringLiteral("eve");
        }));

        // A restart: a new panel on the same file shows what was saved.
        ui::AppContext context;
        context.database = db->get();
        context.databasePath = path;
        ui::LiveForcePanel again(context);
        QCOMPARE(child<QDoubleSpinBox>(again, "payloadMass")->value(), 1.2);
        QCOMPARE(child<QDoubleSpinBox>(again, "payloadComZ")->value(), -80.0);
        QVERIFY(child<QLabel>(again, "payloadLabel")->text().contains(QStringLiteral("by eve")));
    }

    void lockedForOperator()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cell.db"));
        auto db = core::storage::Database::open(path);
        QVERIFY(db.hasValue());
        core::session::CellSession::Options options;
        options.databasePath = path;
        options.connectOnStart = false;
        core::session::CellSession cell(options);
        ui::AppContext context;
        context.database = db->get();
        context.databasePath = path;
        context.cell = &cell;
        ui::LiveForcePanel live(context);
        live.show();
        live.setSession(session(core::access::AccessLevel::Operator, QStringLiteral("olga")));
        QVERIFY(!child<QPushButton>(live, "payloadSave")->isEnabled());
        QVERIFY(!child<QDoubleSpinBox>(live, "payloadMass")->isEnabled());
        QVERIFY(!child<QDoubleSpinBox>(live, "payloadComX")->isEnabled());
        auto *reason = child<QLabel>(live, "payloadLockedReason");
        QVERIFY(reason->isVisible());
        QVERIFY2(reason->text().contains(QStringLiteral("engineer")), qPrintable(reason->text()));

        // Core refuses too, whatever the buttons say.
        QSignalSpy errors(&cell, &core::session::CellSession::errorOccurred);
        cell.setPayload({0.5, 0.0, 0.0, -0.05},
                        session(core::access::AccessLevel::Operator, QStringLiteral("olga")));
        QTRY_VERIFY_WITH_TIMEOUT(!errors.isEmpty(), kWaitMs);
        QVERIFY2(errors.first().first().toString().contains(QStringLiteral("permission denied")),
                 qPrintable(errors.first().first().toString()));
        QVERIFY(!core::live::TareStore(**db).latestPayload()->has_value());

        live.setSession(session(core::access::AccessLevel::Engineer, QStringLiteral("eve")));
        QVERIFY(child<QPushButton>(live, "payloadSave")->isEnabled());
        QVERIFY(!reason->isVisible());
    }
};

QTEST_MAIN(TstPayloadGroup)
#include "tst_payloadgroup.moc"
