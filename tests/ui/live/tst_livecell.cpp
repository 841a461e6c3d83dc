// Both live panels on a real CellSession driving the simulated cell (the worker on its
// thread): connect from the connection panel, jog (each jog's reading reaches the live panel
// through the WrenchBuffer), tare from the live panel, disconnect; controls follow the link state.
#include "core/session/CellSession.h"
#include "ui/ConnectionPanel.h"
#include "ui/LiveForcePanel.h"

#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;

namespace {
template<typename T> T *child(QWidget &w, const char *name)
{
    return w.findChild<T *>(QString::fromLatin1(name));
}
constexpr int kWaitMs = 20000;
} // namespace

class TstLiveCell : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void connectJogTareDisconnect()
    {
        QTemporaryDir dir;
        core::session::CellSession::Options options;
        options.databasePath = dir.filePath(QStringLiteral("cell.db"));
        options.connectOnStart = false;
        core::session::CellSession session(options);
        ui::AppContext context;
        context.databasePath = options.databasePath;
        context.cell = &session;
        ui::ConnectionPanel connection(context);
        ui::LiveForcePanel live(context);
        connection.show();
        live.show();

        QVERIFY(connection.jogDisabledReason().startsWith(QStringLiteral("Not connected")));
        QVERIFY(!child<QPushButton>(live, "tareButton")->isEnabled());
        QVERIFY(child<QPushButton>(connection, "connectButton")->isEnabled());

        child<QPushButton>(connection, "connectButton")->click();
        QTRY_VERIFY_WITH_TIMEOUT(connection.isConnected(), kWaitMs);
        QVERIFY(child<QLabel>(connection, "linkState")->text().startsWith(QStringLiteral("connected")));
        QTRY_VERIFY_WITH_TIMEOUT(child<QGroupBox>(connection, "jogGroup")->isEnabled(), kWaitMs);
        QVERIFY(connection.jogDisabledReason().isEmpty());
        QVERIFY(!child<QPushButton>(connection, "connectButton")->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(child<QPushButton>(live, "tareButton")->isEnabled(), kWaitMs);

        child<QPushButton>(connection, "jogPlusZ")->click(); // up: away from any contact
        QTRY_VERIFY_WITH_TIMEOUT(
            child<QLabel>(connection, "poseLabel")->text().contains(QStringLiteral("Z ")), kWaitMs);

        const QString before = child<QLabel>(live, "tareLabel")->text();
        child<QPushButton>(live, "tareButton")->click();
        QTRY_VERIFY_WITH_TIMEOUT(child<QLabel>(live, "tareLabel")->text() != before, kWaitMs);
        QVERIFY(child<QLabel>(live, "tareLabel")->text().startsWith(QStringLiteral("tare ")));
        // Each jog's force check is a reading that goes through the WrenchBuffer to the display.
        const std::uint64_t received = live.samplesReceived();
        child<QPushButton>(connection, "jogPlusZ")->click();
        child<QPushButton>(connection, "jogMinusZ")->click();
        QTRY_VERIFY_WITH_TIMEOUT(live.samplesReceived() >= received + 2, kWaitMs);

        child<QPushButton>(connection, "disconnectButton")->click();
        QTRY_VERIFY_WITH_TIMEOUT(!connection.isConnected(), kWaitMs);
        QVERIFY(connection.jogDisabledReason().startsWith(QStringLiteral("Not connected")));
        QVERIFY(!child<QGroupBox>(connection, "jogGroup")->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!child<QPushButton>(live, "tareButton")->isEnabled(), kWaitMs);
    }
};

QTEST_MAIN(TstLiveCell)
#include "tst_livecell.moc"
