#include "ui/LoginDialog.h"

#include "core/access/AccessControl.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace sc::ui {

LoginDialog::LoginDialog(core::access::AccessControl &access, QWidget *parent)
    : QDialog(parent)
    , m_access(access)
{
    setObjectName(QStringLiteral("loginDialog"));
    setWindowTitle(tr("Log in to SplineCell"));
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("loginName"));
    m_password = new QLineEdit(this);
    m_password->setObjectName(QStringLiteral("loginPassword"));
    m_password->setEchoMode(QLineEdit::Password);
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("loginMessage"));
    m_message->setWordWrap(true);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    m_ok->setObjectName(QStringLiteral("loginOk"));
    m_ok->setText(tr("Log in"));
    connect(buttons, &QDialogButtonBox::accepted, this, &LoginDialog::submit);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    connect(&m_access, &core::access::AccessControl::sessionChanged, this,
            [this](const core::access::Session &s) {
                if (!s.user.isEmpty())
                    accept();
            });
    connect(&m_access, &core::access::AccessControl::loginFailed, this, [this](const QString &message) {
        m_ok->setEnabled(true);
        m_message->setText(message);
        m_password->clear();
        m_password->setFocus();
    });

    auto *form = new QFormLayout;
    form->addRow(tr("Account:"), m_name);
    form->addRow(tr("Password:"), m_password);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_message);
    layout->addWidget(buttons);
}

void LoginDialog::submit()
{
    if (m_name->text().trimmed().isEmpty()) {
        m_message->setText(tr("Enter an account name."));
        return;
    }
    m_ok->setEnabled(false);
    m_message->setText(tr("Checking…"));
    m_access.login(m_name->text().trimmed(), m_password->text());
}

} // namespace sc::ui
