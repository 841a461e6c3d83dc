#pragma once

#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <QMainWindow>

#include <vector>

class QLabel;
class QListWidget;
class QStackedWidget;
class QMenu;

namespace sc::ui {

/**
 * @brief The main window: navigation on the left, the current panel on the right, a status bar
 * (cell link, database, access level), menus File / Cell / View / Help. It only assembles the
 * panels it is given; it owns them.
 */
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    MainWindow(const AppContext &context, std::vector<Panel *> panels, QWidget *parent = nullptr);

    const std::vector<Panel *> &panels() const { return m_panels; }
    Panel *currentPanel() const;
    void showPanel(int index);
    /// The Cell menu, for panels that contribute cell actions.
    QMenu *cellMenu() const { return m_cellMenu; }

public Q_SLOTS:
    void showAbout();
    void setCellState(const QString &state);
    void setAccessLevel(const QString &level);

protected:
    void closeEvent(QCloseEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void buildMenus();
    void restoreWindowState();
    void applySession(const core::access::Session &session);

    AppContext m_context;
    std::vector<Panel *> m_panels;
    QListWidget *m_navigation = nullptr;
    QStackedWidget *m_stack = nullptr;
    QLabel *m_cellState = nullptr;
    QLabel *m_databaseLabel = nullptr;
    QLabel *m_accessLabel = nullptr;
    QMenu *m_cellMenu = nullptr;
    QAction *m_login = nullptr;
    QAction *m_logout = nullptr;
};

} // namespace sc::ui
