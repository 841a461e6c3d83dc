// The one rule that ends a batch after an assembly, shared by the GUI's worker and
// `splinecell-cli run`: which ends stop the batch, on which cell, and what the operator is told.
#include "core/assembly/AssemblyController.h"
#include "core/session/BatchHalt.h"

#include <QTest>

using namespace sc::core;
using session::BatchHalt;
using Controller = assembly::AssemblyController;

Q_DECLARE_METATYPE(std::optional<BatchHalt::Cause>)

class TestBatchHalt : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void after_data()
    {
        QTest::addColumn<QString>("abortReason");
        QTest::addColumn<bool>("springsReseatThemselves");
        QTest::addColumn<QString>("unloadFailure");
        QTest::addColumn<std::optional<BatchHalt::Cause>>("cause");
        QTest::addColumn<QString>("says");
        using C = BatchHalt::Cause;
        const std::optional<C> none;
        QTest::newRow("success") << QString() << false << QString() << none << QString();
        QTest::newRow("jam abort") << Controller::abortJammedTwice() << false << QString() << none
                                   << QString();
        QTest::newRow("link, real cell")
            << Controller::abortLink() + QStringLiteral(": no answer") << false << QString()
            << std::optional(C::LinkLost) << "no answer (assembly 7)";
        QTest::newRow("link, simulated cell")
            << Controller::abortLink() + QStringLiteral(": no answer") << true << QString()
            << std::optional(C::LinkLost) << "no further part";
        QTest::newRow("dislocated, real cell") << Controller::abortDislocated() << false << QString()
                                               << std::optional(C::Dislocated) << "re-seat the PCD's springs";
        QTest::newRow("dislocated, simulated cell")
            << Controller::abortDislocated() << true << QString() << none << QString();
        QTest::newRow("unload failed") << QString() << true << QStringLiteral("no answer to 'open gripper'")
                                       << std::optional(C::UnloadFailed) << "unloading it failed (no answer";
    }
    void after()
    {
        QFETCH(QString, abortReason);
        QFETCH(bool, springsReseatThemselves);
        QFETCH(QString, unloadFailure);
        QFETCH(std::optional<BatchHalt::Cause>, cause);
        QFETCH(QString, says);
        learning::AssemblyRecord record;
        record.success = abortReason.isEmpty();
        record.abortReason = abortReason;
        std::optional<sc::calibration::Error> unload;
        if (!unloadFailure.isEmpty())
            unload = sc::calibration::Error {unloadFailure, {}, 0, {}};
        const auto halt = BatchHalt::after(7, record, unload, springsReseatThemselves);
        QCOMPARE(halt.has_value(), cause.has_value());
        if (!halt)
            return;
        QVERIFY(halt->cause == *cause);
        QVERIFY2(halt->message.contains(says), qPrintable(halt->message));
        QVERIFY2(halt->message.contains(QStringLiteral("assembly 7")), qPrintable(halt->message));
        QVERIFY(halt->faultsTheCell());
        if (*cause != BatchHalt::Cause::Dislocated)
            QVERIFY2(halt->message.startsWith(Controller::abortLink()), qPrintable(halt->message));
    }

    void aRecordNotSavedLeavesTheCellIdle()
    {
        const BatchHalt halt = BatchHalt::notSaved(
            3, sc::calibration::Error {QStringLiteral("disk full"), QStringLiteral("/x.db"), 0, {}});
        QVERIFY(!halt.faultsTheCell());
        QVERIFY2(halt.message.contains(QStringLiteral("assembly 3 could not be saved (/x.db: disk full)")),
                 qPrintable(halt.message));
    }
};

QTEST_GUILESS_MAIN(TestBatchHalt)
#include "tst_batchhalt.moc"
