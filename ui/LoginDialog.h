#pragma once

#include <QDialog>

class QLabel;
class QLineEdit;
class QPushButton;

namespace sc::core::access {
class AccessControl;
}

namespace sc::ui {

/**
 * @brief File → Log in: account name and password; the check runs off the GUI thread and the
 * dialog closes when it succeeds or shows why it did not.
 */
class LoginDialog : public QDialog
{
    Q_OBJECT
public:
    LoginDialog(core::access::AccessControl &access, QWidget *parent = nullptr);

private:
    void submit();

    core::access::AccessControl &m_access;
    QLineEdit *m_name = nullptr;
    QLineEdit *m_password = nullptr;
    QLabel *m_message = nullptr;
    QPushButton *m_ok = nullptr;
};

} // namespace sc::ui
