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
#include <QStatusBar>
#include <QTableWidget>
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
        // Each count says what it counts: "states" means something else on the other pages.
        auto *tables = panel->findChild<QTableWidget *>(QStringLiteral("databaseTables"));
        QVERIFY(tables);
        bool found = false;
        for (int r = 0; r < tables->rowCount(); ++r) {
            if (tables->item(r, 0)->text() != QLatin1String("experience_states"))
                continue;
            found = true;
            QVERIFY(tables->item(r, 2)->text().contains(QStringLiteral("distinct state visited")));
        }
        QVERIFY(found);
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

    void switchingPanelClearsTheStatusMessage()
    {
        auto window = makeWindow();
        window->show();
        window->showPanel(0);
        Q_EMIT window->panels()[0]->statusMessage(QStringLiteral("about panel one"));
        QCOMPARE(window->statusBar()->currentMessage(), QStringLiteral("about panel one"));
        window->showPanel(1);
        QCOMPARE(window->statusBar()->currentMessage(), QString());
    }

    void navigationRowsAreTouchSized()
    {
        auto window = makeWindow();
        window->show();
        auto *nav = window->findChild<QListWidget *>(QStringLiteral("navigation"));
        for (int i = 0; i < nav->count(); ++i)
            QVERIFY2(nav->visualItemRect(nav->item(i)).height() >= 40, qPrintable(nav->item(i)->text()));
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

    void everyPanelFitsTheSmallestSupportedScreen()
    {
        // 1280 × 800: the operators' panel PCs. A panel that needs more widens the whole window.
        const QSize screen(1280, 800);
        auto window = makeWindow();
        window->resize(screen);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        auto *stack = window->findChild<QStackedWidget *>(QStringLiteral("panelStack"));
        // What the stack gets of the screen: the window less the navigation, menus, status bar.
        const QSize room = screen - (window->size() - stack->size());
        QStringList tooLarge;
        for (int i = 0; i < int(window->panels().size()); ++i) {
            window->showPanel(i);
            QCoreApplication::processEvents();
            const auto *panel = window->panels()[std::size_t(i)];
            const QSize need = panel->minimumSizeHint().expandedTo(panel->minimumSize());
            if (need.width() > room.width() || need.height() > room.height())
                tooLarge << QStringLiteral("%1 needs %2×%3 in %4×%5")
                                .arg(panel->panelId())
                                .arg(need.width())
                                .arg(need.height())
                                .arg(room.width())
                                .arg(room.height());
        }
        QVERIFY2(tooLarge.isEmpty(), qPrintable(tooLarge.join(QStringLiteral("; "))));
        QCOMPARE(window->size(), screen);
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
            QCOMPARE(image.size(), QSize(1280, 800)); // what the renderer asks for
        }
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
