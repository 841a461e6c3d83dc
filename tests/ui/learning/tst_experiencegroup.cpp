// The Learning curves panel's experience row on a real CellSession and SQLite file: it shows how
// many examples the cell follows; an engineer exports them, resets (after a confirmation that
// Cancel leaves alone) and imports them back, replacing or keeping the stored ones; a bad file's
// line reaches the status line; an operator sees the row locked with the reason, and core refuses
// an operator's export that bypasses the buttons. The live run's label names its batch's seed.
#include "core/access/Session.h"
#include "core/session/CellSession.h"
#include "core/storage/Database.h"
#include "ui/AppContext.h"
#include "ui/ExperienceGroup.h"
#include "ui/LearningCurvesPanel.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <memory>

using namespace sc;

namespace {
constexpr int kWaitMs = 60000;

template<typename T> T *child(QWidget &w, const char *name)
{
    return w.findChild<T *>(QString::fromLatin1(name));
}

core::access::Session as(core::access::AccessLevel level, const QString &name)
{
    return core::access::Session::loggedIn(name, level, QDateTime::currentDateTimeUtc());
}
} // namespace

class TstExperienceGroup : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::unique_ptr<core::storage::Database> m_db;
    std::unique_ptr<core::session::CellSession> m_cell;
    std::unique_ptr<ui::LearningCurvesPanel> m_panel;
    QString m_examples; ///< the size label after the first batch

    QString size() { return child<QLabel>(*m_panel, "experienceSize")->text(); }
    QString status() { return child<QLabel>(*m_panel, "learningStatus")->text(); }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        const QString path = m_dir.filePath(QStringLiteral("cell.db"));
        auto db = core::storage::Database::open(path);
        QVERIFY(db);
        m_db = std::move(db).value();
        core::session::CellSession::Options options;
        options.databasePath = path;
        m_cell = std::make_unique<core::session::CellSession>(options);
        ui::AppContext context;
        context.database = m_db.get();
        context.databasePath = path;
        context.cell = m_cell.get();
        m_panel = std::make_unique<ui::LearningCurvesPanel>(context);
        m_panel->resize(1280, 760);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
        QTRY_COMPARE_WITH_TIMEOUT(size(), QStringLiteral("0 examples · 0 states"), kWaitMs);

        int finished = 0;
        connect(m_cell.get(), &core::session::CellSession::batchFinished, this, [&finished] { ++finished; });
        core::session::BatchRequest request;
        request.assemblies = 10;
        m_cell->startBatch(request, core::access::Session::accessControlDisabled());
        QTRY_COMPARE_WITH_TIMEOUT(finished, 1, kWaitMs);
        QTRY_VERIFY_WITH_TIMEOUT(size().startsWith(QStringLiteral("10 examples · ")), kWaitMs);
        m_examples = size();
        // The live run names its parts' seed (the batch's), as stored runs do.
        QTRY_VERIFY_WITH_TIMEOUT(child<QComboBox>(*m_panel, "learningRun")
                                     ->currentText()
                                     .contains(QStringLiteral("seed 1 · 10 assemblies")),
                                 kWaitMs);
        m_panel->setSession(as(core::access::AccessLevel::Engineer, QStringLiteral("eve")));
    }

    void cleanupTestCase()
    {
        m_panel.reset();
        m_cell.reset();
        m_db.reset();
    }

    void exportResetImport()
    {
        auto *group = child<ui::ExperienceGroup>(*m_panel, "experienceGroup");
        QVERIFY(group);
        QVERIFY(child<QPushButton>(*m_panel, "experienceExport")->isEnabled());
        const QString csv = m_dir.filePath(QStringLiteral("experience.csv"));
        group->exportTo(csv);
        QTRY_VERIFY_WITH_TIMEOUT(status().contains(QStringLiteral("10 examples written to")), kWaitMs);
        QVERIFY(QFile::exists(csv));

        group->resetNow();
        QTRY_COMPARE_WITH_TIMEOUT(size(), QStringLiteral("0 examples · 0 states"), kWaitMs);
        QVERIFY2(status().contains(QStringLiteral("10 examples forgotten")), qPrintable(status()));

        group->importFrom(csv);
        QTRY_COMPARE_WITH_TIMEOUT(size(), m_examples, kWaitMs);
        child<QCheckBox>(*m_panel, "experienceAppend")->setChecked(true);
        group->importFrom(csv);
        QTRY_VERIFY_WITH_TIMEOUT(size().startsWith(QStringLiteral("20 examples · ")), kWaitMs);
        QVERIFY2(status().contains(QStringLiteral("the stored ones kept")), qPrintable(status()));
        child<QCheckBox>(*m_panel, "experienceAppend")->setChecked(false);
        group->importFrom(csv);
        QTRY_COMPARE_WITH_TIMEOUT(size(), m_examples, kWaitMs);
    }

    void resetAsksFirst()
    {
        // The button asks; Cancel leaves the experience as it is.
        bool asked = false;
        QTimer::singleShot(0, this, [&asked] {
            if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
                asked = true;
                box->button(QMessageBox::Cancel)->click();
            }
        });
        child<QPushButton>(*m_panel, "experienceReset")->click();
        QVERIFY(asked);
        m_cell->reportExperience();
        QTRY_COMPARE_WITH_TIMEOUT(size(), m_examples, kWaitMs);
    }

    void aBadFileNamesItsLine()
    {
        const QString bad = m_dir.filePath(QStringLiteral("bad.csv"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "# splinecell-experience 1\nsequence,assembly,step,phase,Fx,Fy,Fz,Mx,My,Mz,move,e\n1,0,0,x\n");
        f.close();
        child<ui::ExperienceGroup>(*m_panel, "experienceGroup")->importFrom(bad);
        QTRY_VERIFY_WITH_TIMEOUT(status().contains(bad + QStringLiteral(":3")), kWaitMs);
        QCOMPARE(size(), m_examples);
    }

    void anOperatorIsLockedOut()
    {
        m_panel->setSession(as(core::access::AccessLevel::Operator, QStringLiteral("olga")));
        for (const char *name : {"experienceExport", "experienceImport", "experienceReset"})
            QVERIFY2(!child<QPushButton>(*m_panel, name)->isEnabled(), name);
        auto *reason = child<QLabel>(*m_panel, "experienceLockedReason");
        QVERIFY(reason->isVisible());
        QVERIFY2(reason->text().contains(QStringLiteral("engineer")), qPrintable(reason->text()));
        // Bypassing the buttons does not bypass core.
        const QString csv = m_dir.filePath(QStringLiteral("olga.csv"));
        child<ui::ExperienceGroup>(*m_panel, "experienceGroup")->exportTo(csv);
        QTRY_VERIFY_WITH_TIMEOUT(status().contains(QStringLiteral("engineer")), kWaitMs);
        QVERIFY(!QFile::exists(csv));
        m_panel->setSession(as(core::access::AccessLevel::Engineer, QStringLiteral("eve")));
        QVERIFY(!reason->isVisible());
    }
};

QTEST_MAIN(TstExperienceGroup)
#include "tst_experiencegroup.moc"
