// The GUI's cell worker (CellSession → CellWorker on its thread) running a batch on the serial
// cell, over real pseudo-terminals against `splinecell-cli emulate`: a PCD dislocation stops the
// batch faulted, as `splinecell-cli run` does, because on the real cell only the operator can
// re-seat the springs; the next start is refused until the operator resets.
#include "core/access/Session.h"
#include "core/session/CellSession.h"
#include "tests/support/EmulatorProcess.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core;
using Emulator = sc::tests::EmulatorProcess;

namespace {
/// A whole assembly over serial takes a few seconds; five with a fault well within this.
constexpr int kBatchTimeoutMs = 240000;
} // namespace

class TestSerialBatch : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void dislocationStopsTheBatchUntilReset()
    {
        // A lost 'close gripper' byte cannot be seen on the wire (the controller answers no
        // gripper command): the second assembly finds no shaft, "bottom passed without its
        // force", which on the real cell also means springs to re-seat by hand.
        QTemporaryDir dir;
        Emulator emulator(dir.path(), QStringLiteral("drop:robot:at=%1").arg(kSecondGrip));
        QTRY_VERIFY_WITH_TIMEOUT(emulator.serving(), Emulator::kServingTimeoutMs);

        session::CellSession::Options options;
        options.databasePath = dir.filePath(QStringLiteral("cell.db"));
        options.connectOnStart = false;
        session::CellSession cell(options);
        session::CellState state = session::CellState::Disconnected;
        QString detail;
        QStringList errors;
        int finishedAssemblies = -1;
        int successes = -1;
        QString reason;
        QList<bool> results;
        connect(&cell, &session::CellSession::stateChanged, this,
                [&](session::CellState s, const QString &d) {
                    state = s;
                    detail = d;
                });
        connect(&cell, &session::CellSession::errorOccurred, this, [&](const QString &m) { errors << m; });
        connect(&cell, &session::CellSession::assemblyFinished, this,
                [&](const assembly::AssemblyResult &r) { results << r.success; });
        connect(&cell, &session::CellSession::batchFinished, this, [&](int n, int ok, const QString &why) {
            finishedAssemblies = n;
            successes = ok;
            reason = why;
        });

        session::CellSettings settings;
        settings.kind = session::CellSettings::Kind::Serial;
        settings.robot.serial.portName = emulator.robot();
        settings.sensor.serial.portName = emulator.sensor();
        cell.connectCell(settings);
        QTRY_VERIFY2_WITH_TIMEOUT(state == session::CellState::Idle, qPrintable(errors.join(u'\n')),
                                  kBatchTimeoutMs);

        session::BatchRequest request;
        request.assemblies = 5;
        cell.startBatch(request, access::Session::accessControlDisabled());
        QTRY_VERIFY_WITH_TIMEOUT(finishedAssemblies >= 0, kBatchTimeoutMs);
        QVERIFY2(emulator.output().contains(
                     QStringLiteral("at command %1 (close gripper)").arg(kSecondGrip).toUtf8()),
                 emulator.output().constData());
        QCOMPARE(finishedAssemblies, 2);
        QCOMPARE(successes, 1);
        QCOMPARE(results, (QList<bool> {true, false}));
        QVERIFY2(reason.contains(QStringLiteral("PCD dislocated"))
                     && reason.contains(QStringLiteral("re-seat")),
                 qPrintable(reason));
        QCOMPARE(state, session::CellState::Faulted);
        QVERIFY2(errors.contains(reason), qPrintable(errors.join(u'\n')));

        // Refused until the operator resets (after re-seating the springs).
        errors.clear();
        finishedAssemblies = -1;
        cell.startBatch(request, access::Session::accessControlDisabled());
        QTRY_VERIFY_WITH_TIMEOUT(!errors.isEmpty(), kBatchTimeoutMs);
        QVERIFY2(errors.constFirst().contains(QStringLiteral("reset")), qPrintable(errors.constFirst()));
        QCOMPARE(finishedAssemblies, -1);
        cell.reset();
        QTRY_COMPARE_WITH_TIMEOUT(state, session::CellState::Idle, kBatchTimeoutMs);
    }

private:
    /// The robot command that closes the gripper for the second assembly on this path (the
    /// emulator's fault log names it; the test checks that it did).
    static constexpr int kSecondGrip = 326;
};

QTEST_GUILESS_MAIN(TestSerialBatch)
#include "tst_serialbatch.moc"
