#pragma once

#include "core/access/Account.h"
#include "ui/AppContext.h"
#include "ui/Panel.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace sc::ui {

class LockedReasonLabel;

/**
 * @brief Accounts (admin): list, add, remove, change level. On a fresh install it says plainly
 * that access control is off and offers to add the first (admin) account.
 */
class AccountsPanel : public Panel
{
    Q_OBJECT
public:
    explicit AccountsPanel(const AppContext &context, QWidget *parent = nullptr);

    QString panelId() const override { return QStringLiteral("accounts"); }
    QString title() const override { return tr("Accounts"); }
    void setSession(const core::access::Session &session) override;
    void prepareScreenshot() override;

protected:
    void showEvent(QShowEvent *event) override;

private:
    void showAccounts(const QList<sc::core::access::Account> &accounts, bool accessControlOff);
    QString selectedName() const;
    void updateBanner();

    AppContext m_context;
    core::access::Session m_session;
    bool m_accessControlOff = false;
    QLabel *m_banner = nullptr;
    QTableWidget *m_table = nullptr;
    QLineEdit *m_name = nullptr;
    QComboBox *m_level = nullptr;
    QLineEdit *m_password = nullptr;
    QPushButton *m_add = nullptr;
    QPushButton *m_remove = nullptr;
    QPushButton *m_setLevel = nullptr;
    QLabel *m_message = nullptr;
    LockedReasonLabel *m_lock = nullptr; ///< why the account controls are locked
};

} // namespace sc::ui
