#include "core/storage/Database.h"
#include "ui/AppContext.h"
#include "ui/GuiApplication.h"
#include "ui/MainWindow.h"
#include "ui/PanelCatalogue.h"
#include "ui/ScreenshotRenderer.h"

#include "splinecell/Version.h"

#include <QAction>
#include <QDialog>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using sc::core::storage::Database;
using sc::ui::AppContext;
using sc::ui::MainWindow;
using sc::ui::PanelCatalogue;

/// @brief The main window under the offscreen platform: navigation, About, settings, screenshots.
class TestMainWindow : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::unique_ptr<Database> m_db;
    AppContext m_context;

    std::unique_ptr<MainWindow> makeWindow()
    {
        return std::make_unique<MainWindow>(m_context, PanelCatalogue::create(m_context));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        sc::ui::GuiApplication::setApplicationIdentity();
        QCoreApplication::setOrganizationName(QStringLiteral("SplineCellTest"));
        QSettings().clear();
        auto db = Database::open(m_dir.filePath(QStringLiteral("ui.db")));
        QVERIFY(db);
        m_db = std::move(db).value();
        m_context.database = m_db.get();
        m_context.databasePath = m_db->path();
    }

    void eachNavigationEntryShowsItsPanel()
    {
        auto window = makeWindow();
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        auto *nav = window->findChild<QListWidget *>(QStringLiteral("navigation"));
        auto *stack = window->findChild<QStackedWidget *>(QStringLiteral("panelStack"));
        QVERIFY(nav && stack);
        QVERIFY(nav->count() >= 1);
        QCOMPARE(nav->count(), int(window->panels().size()));
        for (int i = nav->count() - 1; i >= 0; --i) {
            QListWidgetItem *item = nav->item(i);
            QTest::mouseClick(nav->viewport(), Qt::LeftButton, {}, nav->visualItemRect(item).center());
            QTRY_COMPARE_WITH_TIMEOUT(stack->currentIndex(), i, 5000);
            QCOMPARE(window->currentPanel()->panelId(), item->data(Qt::UserRole).toString());
            QCOMPARE(window->currentPanel()->objectName(), window->currentPanel()->panelId());
            QVERIFY(window->currentPanel()->isVisible());
        }
    }

    void statusBarNamesDatabaseAndAccess()
    {
        auto window = makeWindow();
        auto *db = window->findChild<QLabel *>(QStringLiteral("statusDatabase"));
        auto *access = window->findChild<QLabel *>(QStringLiteral("statusAccess"));
        auto *cell = window->findChild<QLabel *>(QStringLiteral("statusCell"));
        QVERIFY(db && access && cell);
        QVERIFY(db->text().contains(m_db->path()));
        QVERIFY(access->text().contains(QStringLiteral("Access control off")));
    }

    void databasePanelShowsSchema()
    {
        auto window = makeWindow();
        window->show();
        auto *panel = window->findChild<QWidget *>(QStringLiteral("database"));
        QVERIFY(panel);
        auto *schema = panel->findChild<QLabel *>(QStringLiteral("databaseSchema"));
        QVERIFY(schema);
        window->showPanel(0);
        for (int i = 0; i < int(window->panels().size()); ++i)
            if (window->panels()[std::size_t(i)]->panelId() == QLatin1String("database"))
                window->showPanel(i);
        QTRY_VERIFY_WITH_TIMEOUT(schema->text().startsWith(QString::number(m_db->schemaVersion())), 10000);
        auto *integrity = panel->findChild<QLabel *>(QStringLiteral("databaseIntegrity"));
        QTRY_COMPARE_WITH_TIMEOUT(integrity->text(), QStringLiteral("ok"), 10000);
    }

    void aboutShowsVersion()
    {
        auto window = makeWindow();
        window->show();
        auto *about = window->findChild<QAction *>(QStringLiteral("actionAbout"));
        QVERIFY(about);
        about->trigger();
        QDialog *dialog = nullptr;
        QTRY_VERIFY_WITH_TIMEOUT(
            (dialog = window->findChild<QDialog *>(QStringLiteral("aboutDialog"))) != nullptr, 5000);
        auto *text = dialog->findChild<QLabel *>(QStringLiteral("aboutText"));
        QVERIFY(text);
        QVERIFY(text->text().contains(QString::fromLatin1(sc::kVersion)));
        QVERIFY(text->text().contains(QString::fromLatin1(qVersion())));
        QVERIFY(text->text().contains(m_db->path()));
        dialog->close();
    }

    void viewMenuHasOneActionPerPanel()
    {
        auto window = makeWindow();
        for (const auto *panel : window->panels())
            QVERIFY2(window->findChild<QAction *>(QStringLiteral("actionShow_") + panel->panelId()),
                     qPrintable(panel->panelId()));
    }

    void windowStateIsRemembered()
    {
        QString lastId;
        QSize wanted;
        {
            auto window = makeWindow();
            window->show();
            window->showPanel(int(window->panels().size()) - 1);
            lastId = window->currentPanel()->panelId();
            // Any size the panels allow, different from the default one.
            wanted = window->minimumSizeHint().expandedTo(QSize(1000, 700)) + QSize(37, 23);
            window->resize(wanted);
            window->close();
        }
        auto window = makeWindow();
        QCOMPARE(window->currentPanel()->panelId(), lastId);
        QCOMPARE(window->size(), wanted);
    }

    void screenshotsWriteOnePngPerPanel()
    {
        auto window = makeWindow();
        QTemporaryDir shots;
        auto files = sc::ui::ScreenshotRenderer::render(*window, shots.path());
        QVERIFY2(files, qPrintable(files ? QString() : files.error().toString()));
        QCOMPARE(files->size(), qsizetype(window->panels().size()));
        for (const QString &f : *files) {
            QImage image(f);
            QVERIFY2(!image.isNull(), qPrintable(f));
            QVERIFY(image.width() >= 800);
        }
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
