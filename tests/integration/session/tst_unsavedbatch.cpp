// The GUI's cell worker (CellSession → CellWorker on its thread) on the simulated cell, with a
// real SQLite file that refuses one assembly's record: the batch ends after that assembly instead
// of running on unrecorded, says which assembly was not saved and why, and leaves the cell idle
// (it is safe: the assembly itself ended normally), so the operator can start again once the
// database is mended. The refusal is the database's own: a trigger that raises on one ordinal.
#include "core/access/Session.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core;

namespace {
constexpr int kBatchTimeoutMs = 120000;
constexpr int kRefusedOrdinal = 2;

/// Runs @p sql on @p path through the product's own connection (schema made, migrated).
void execute(const QString &path, const QString &sql)
{
    auto db = storage::Database::open(path);
    QVERIFY2(static_cast<bool>(db), db ? "" : qPrintable(db.error().toString()));
    auto ok = (*db)->transaction([&](QSqlDatabase &c) -> sc::calibration::Expected<void> {
        QSqlQuery q(c);
        if (!q.exec(sql))
            return sc::calibration::Error {q.lastError().text(), path, 0, {}};
        return {};
    });
    QVERIFY2(static_cast<bool>(ok), ok ? "" : qPrintable(ok.error().toString()));
}

int storedAssemblies(const QString &path)
{
    auto db = storage::Database::open(path);
    if (!db)
        return -1;
    int n = -1;
    (void)(*db)->transaction([&](QSqlDatabase &c) -> sc::calibration::Expected<void> {
        QSqlQuery q(c);
        if (q.exec(QStringLiteral("SELECT COUNT(*) FROM assemblies")) && q.next())
            n = q.value(0).toInt();
        return {};
    });
    return n;
}
} // namespace

class TestUnsavedBatch : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aRefusedRecordEndsTheBatchIdle()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cell.db"));
        execute(path,
                QStringLiteral("CREATE TRIGGER refuse_one BEFORE INSERT ON assemblies WHEN NEW.ordinal = %1 "
                               "BEGIN SELECT RAISE(ABORT, 'the disk is full'); END")
                    .arg(kRefusedOrdinal));

        session::CellSession::Options options;
        options.databasePath = path;
        session::CellSession cell(options);
        session::CellState state = session::CellState::Disconnected;
        QStringList errors;
        QList<int> ran;
        int finished = -1;
        QString reason;
        connect(&cell, &session::CellSession::stateChanged, this,
                [&](session::CellState s, const QString &) { state = s; });
        connect(&cell, &session::CellSession::errorOccurred, this, [&](const QString &m) { errors << m; });
        connect(&cell, &session::CellSession::assemblyFinished, this,
                [&](const assembly::AssemblyResult &r) { ran << r.index; });
        connect(&cell, &session::CellSession::batchFinished, this, [&](int n, int, const QString &why) {
            finished = n;
            reason = why;
        });
        QTRY_COMPARE_WITH_TIMEOUT(state, session::CellState::Idle, kBatchTimeoutMs);

        session::BatchRequest request;
        request.assemblies = 5;
        request.seed = 1;
        cell.startBatch(request, access::Session::accessControlDisabled());
        QTRY_VERIFY_WITH_TIMEOUT(finished >= 0, kBatchTimeoutMs);
        QCOMPARE(ran, (QList<int> {0, 1, 2}));
        QCOMPARE(finished, kRefusedOrdinal + 1);
        QVERIFY2(reason.contains(QStringLiteral("assembly %1 could not be saved").arg(kRefusedOrdinal))
                     && reason.contains(QStringLiteral("the disk is full")) && reason.contains(path),
                 qPrintable(reason));
        QVERIFY2(errors.contains(reason), qPrintable(errors.join(u'\n')));
        QTRY_COMPARE_WITH_TIMEOUT(state, session::CellState::Idle, kBatchTimeoutMs);

        // Nothing half-written: the two assemblies before it, whole, and not the refused one.
        cell.disconnectCell();
        QCOMPARE(storedAssemblies(path), kRefusedOrdinal);

        // Idle, not faulted: a new batch starts without a reset (and is refused at the same part).
        finished = -1;
        ran.clear();
        cell.connectCell(session::CellSettings {});
        QTRY_COMPARE_WITH_TIMEOUT(state, session::CellState::Idle, kBatchTimeoutMs);
        request.assemblies = 1;
        cell.startBatch(request, access::Session::accessControlDisabled());
        QTRY_VERIFY_WITH_TIMEOUT(finished >= 0, kBatchTimeoutMs);
        QCOMPARE(ran, (QList<int> {0}));
    }
};

QTEST_GUILESS_MAIN(TestUnsavedBatch)
#include "tst_unsavedbatch.moc"
