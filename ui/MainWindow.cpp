#include "ui/MainWindow.h"

#include "ui/AboutDialog.h"
#include "ui/LoginDialog.h"

#include "core/access/AccessControl.h"

#include "core/session/CellSession.h"
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QHBoxLayout>

#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>

#include <algorithm>

namespace sc::ui {

namespace {
const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
const QString kPanelKey = QStringLiteral("mainWindow/panel");
constexpr int kNavigationRowPx = 44;
} // namespace

MainWindow::MainWindow(const AppContext &context, std::vector<Panel *> panels, QWidget *parent)
    : QMainWindow(parent)
    , m_context(context)
    , m_panels(std::move(panels))
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("SplineCell"));
    setWindowIcon(QIcon(QStringLiteral(":/splinecell/icons/splinecell.svg")));

    auto *central = new QWidget(this);
    m_navigation = new QListWidget(central);
    m_navigation->setObjectName(QStringLiteral("navigation"));
    // Wide enough for the longest panel title, so no entry is cut off.
    int titleWidth = 0;
    for (const Panel *panel : m_panels)
        titleWidth = std::max(titleWidth, m_navigation->fontMetrics().horizontalAdvance(panel->title()));
    m_navigation->setIconSize(QSize(24, 24));
    bool anyIcon = false;
    for (const Panel *panel : m_panels)
        anyIcon = anyIcon || !panel->icon().isNull();
    m_navigation->setFixedWidth(titleWidth + (anyIcon ? m_navigation->iconSize().width() : 0) + 40);
    m_stack = new QStackedWidget(central);
    m_stack->setObjectName(QStringLiteral("panelStack"));
    for (Panel *panel : m_panels) {
        auto *item = new QListWidgetItem(panel->icon(), panel->title(), m_navigation);
        item->setData(Qt::UserRole, panel->panelId());
        // A row a finger can hit on the operators' touch screens.
        item->setSizeHint(QSize(0, kNavigationRowPx));
        m_stack->addWidget(panel);
        connect(panel, &Panel::statusMessage, this,
                [this](const QString &m) { statusBar()->showMessage(m, 10000); });
    }
    // A panel's message is about that panel: it must not stay under the next one. Cleared
    // before the new panel shows, so that a message it gives on showing stays.
    connect(m_navigation, &QListWidget::currentRowChanged, statusBar(), &QStatusBar::clearMessage);
    connect(m_navigation, &QListWidget::currentRowChanged, m_stack, &QStackedWidget::setCurrentIndex);
    auto *layout = new QHBoxLayout(central);
    layout->addWidget(m_navigation);
    layout->addWidget(m_stack, 1);
    setCentralWidget(central);

    m_cellState = new QLabel(tr("Cell: not connected"), this);
    m_cellState->setObjectName(QStringLiteral("statusCell"));
    m_databaseLabel = new QLabel(tr("Database: %1").arg(m_context.databasePath), this);
    m_databaseLabel->setObjectName(QStringLiteral("statusDatabase"));
    m_accessLabel = new QLabel(tr("Access control off (no accounts)"), this);
    m_accessLabel->setObjectName(QStringLiteral("statusAccess"));
    statusBar()->addPermanentWidget(m_cellState);
    statusBar()->addPermanentWidget(m_databaseLabel);
    statusBar()->addPermanentWidget(m_accessLabel);

    buildMenus();
    restoreWindowState();

    if (auto *access = m_context.access) {
        connect(access, &core::access::AccessControl::sessionChanged, this, &MainWindow::applySession);
        applySession(access->session());
        // Any key or click counts as activity for the idle log-out.
        qApp->installEventFilter(this);
    } else {
        applySession(core::access::Session::accessControlDisabled());
    }
}

bool MainWindow::eventFilter(QObject *watched, QEvent *event)
{
    if (m_context.access && (event->type() == QEvent::KeyPress || event->type() == QEvent::MouseButtonPress))
        m_context.access->noteActivity();
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::applySession(const core::access::Session &session)
{
    m_accessLabel->setText(session.describe());
    m_login->setEnabled(m_context.access && !session.accessControlOff);
    m_logout->setEnabled(m_context.access && !session.accessControlOff && !session.user.isEmpty());
    for (Panel *panel : m_panels)
        panel->setSession(session);
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("menuFile"));
    m_login = file->addAction(tr("Log &in…"), this, [this] {
        if (!m_context.access)
            return;
        auto *dialog = new LoginDialog(*m_context.access, this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->open();
    });
    m_login->setObjectName(QStringLiteral("actionLogin"));
    m_logout = file->addAction(tr("Log &out"), this, [this] {
        if (m_context.access)
            m_context.access->logout();
    });
    m_logout->setObjectName(QStringLiteral("actionLogout"));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setObjectName(QStringLiteral("actionQuit"));
    quit->setShortcut(QKeySequence::Quit);

    m_cellMenu = menuBar()->addMenu(tr("&Cell"));
    m_cellMenu->setObjectName(QStringLiteral("menuCell"));
    if (core::session::CellSession *cell = m_context.cell) {
        QAction *stop = m_cellMenu->addAction(tr("&Stop batch"), cell, &core::session::CellSession::stop);
        stop->setObjectName(QStringLiteral("actionStop"));
        QAction *eStop
            = m_cellMenu->addAction(tr("&Emergency stop"), cell, &core::session::CellSession::emergencyStop);
        eStop->setObjectName(QStringLiteral("actionEmergencyStop"));
        eStop->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
        QAction *reset = m_cellMenu->addAction(tr("&Reset after a stop or fault"), cell,
                                               &core::session::CellSession::reset);
        reset->setObjectName(QStringLiteral("actionReset"));
        connect(cell, &core::session::CellSession::stateChanged, this,
                [this](core::session::CellState state, const QString &detail) {
                    setCellState(detail.isEmpty()
                                     ? core::session::cellStateName(state)
                                     : core::session::cellStateName(state) + QStringLiteral(" — ") + detail);
                });
    }

    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("menuView"));
    for (int i = 0; i < int(m_panels.size()); ++i) {
        QAction *show = view->addAction(m_panels[std::size_t(i)]->title(), this, [this, i] { showPanel(i); });
        show->setObjectName(QStringLiteral("actionShow_") + m_panels[std::size_t(i)]->panelId());
        if (i < 9)
            show->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + i)));
    }
    view->addSeparator();
    QAction *fullScreen = view->addAction(tr("&Full screen"), this,
                                          [this](bool on) { on ? showFullScreen() : showNormal(); });
    fullScreen->setObjectName(QStringLiteral("actionFullScreen"));
    fullScreen->setCheckable(true);
    fullScreen->setShortcut(QKeySequence::FullScreen);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("menuHelp"));
    QAction *about = help->addAction(tr("&About SplineCell"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
    QAction *aboutQt = help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
    aboutQt->setObjectName(QStringLiteral("actionAboutQt"));
}

void MainWindow::restoreWindowState()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(kGeometryKey).toByteArray()))
        resize(1280, 800);
    restoreState(settings.value(kStateKey).toByteArray());
    const QString panelId = settings.value(kPanelKey).toString();
    int index = 0;
    for (int i = 0; i < int(m_panels.size()); ++i)
        if (m_panels[std::size_t(i)]->panelId() == panelId)
            index = i;
    if (!m_panels.empty())
        showPanel(index);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState());
    if (Panel *panel = currentPanel())
        settings.setValue(kPanelKey, panel->panelId());
    QMainWindow::closeEvent(event);
}

Panel *MainWindow::currentPanel() const
{
    return qobject_cast<Panel *>(m_stack->currentWidget());
}

void MainWindow::showPanel(int index)
{
    if (index < 0 || index >= int(m_panels.size()))
        return;
    m_navigation->setCurrentRow(index);
    m_stack->setCurrentIndex(index);
}

void MainWindow::showAbout()
{
    auto *dialog = new AboutDialog(m_context.databasePath, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

void MainWindow::setCellState(const QString &state)
{
    m_cellState->setText(tr("Cell: %1").arg(state));
}

void MainWindow::setAccessLevel(const QString &level)
{
    m_accessLabel->setText(level);
}

} // namespace sc::ui
