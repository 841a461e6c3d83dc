#include "ui/AccountsPanel.h"

#include "core/access/AccessControl.h"
#include "ui/LockedReasonLabel.h"

#include <QComboBox>
#include <QEventLoop>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace sc::ui {

using core::access::AccessLevel;
using core::access::Permission;

AccountsPanel::AccountsPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
{
    setObjectName(panelId());

    m_banner = new QLabel(this);
    m_banner->setObjectName(QStringLiteral("accountsBanner"));
    m_banner->setWordWrap(true);
    m_table = new QTableWidget(0, 3, this);
    m_table->setObjectName(QStringLiteral("accountsTable"));
    m_table->setHorizontalHeaderLabels({tr("Account"), tr("Level"), tr("State")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->verticalHeader()->hide();

    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("accountName"));
    m_level = new QComboBox(this);
    m_level->setObjectName(QStringLiteral("accountLevel"));
    for (AccessLevel l :
         {AccessLevel::Operator, AccessLevel::Technician, AccessLevel::Engineer, AccessLevel::Admin})
        m_level->addItem(core::access::toString(l), int(l));
    m_password = new QLineEdit(this);
    m_password->setObjectName(QStringLiteral("accountPassword"));
    m_password->setEchoMode(QLineEdit::Password);
    m_add = new QPushButton(tr("Add account"), this);
    m_add->setObjectName(QStringLiteral("accountAdd"));
    m_remove = new QPushButton(tr("Remove selected"), this);
    m_remove->setObjectName(QStringLiteral("accountRemove"));
    m_setLevel = new QPushButton(tr("Give selected this level"), this);
    m_setLevel->setObjectName(QStringLiteral("accountSetLevel"));
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("accountsMessage"));
    m_message->setWordWrap(true);
    m_lock = new LockedReasonLabel(Permission::ManageAccounts, this);
    m_lock->setObjectName(QStringLiteral("accountsLockedReason"));
    for (QWidget *w :
         std::initializer_list<QWidget *> {m_name, m_level, m_password, m_add, m_remove, m_setLevel})
        m_lock->addControl(w);

    auto *form = new QFormLayout;
    form->addRow(tr("Name:"), m_name);
    form->addRow(tr("Level:"), m_level);
    form->addRow(tr("Password:"), m_password);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_add);
    buttons->addWidget(m_setLevel);
    buttons->addWidget(m_remove);
    buttons->addStretch(1);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_banner);
    layout->addWidget(m_table, 1);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(m_lock);
    layout->addWidget(m_message);

    if (auto *access = m_context.access) {
        connect(m_add, &QPushButton::clicked, this, [this, access] {
            access->addAccount(m_name->text().trimmed(), AccessLevel(m_level->currentData().toInt()),
                               m_password->text());
            m_password->clear();
        });
        connect(m_remove, &QPushButton::clicked, this, [this, access] {
            if (!selectedName().isEmpty())
                access->removeAccount(selectedName());
        });
        connect(m_setLevel, &QPushButton::clicked, this, [this, access] {
            if (!selectedName().isEmpty())
                access->setAccountLevel(selectedName(), AccessLevel(m_level->currentData().toInt()));
        });
        connect(access, &core::access::AccessControl::accountsListed, this, &AccountsPanel::showAccounts);
        connect(access, &core::access::AccessControl::operationFinished, this,
                [this](bool ok, const QString &message) {
                    m_message->setText(message);
                    m_message->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00020;"));
                });
        setSession(access->session());
    } else {
        m_banner->setText(tr("No account service in this window."));
        setSession(core::access::Session::anonymousOperator());
    }
}

QString AccountsPanel::selectedName() const
{
    const auto rows = m_table->selectionModel()->selectedRows();
    return rows.isEmpty() ? QString() : m_table->item(rows.first().row(), 0)->text();
}

void AccountsPanel::setSession(const core::access::Session &session)
{
    m_session = session;
    m_lock->setSession(session); // enables or locks the account controls, says why
    updateBanner();
    if (session.accessControlOff) // the first account must be an admin
        m_level->setCurrentIndex(m_level->findData(int(AccessLevel::Admin)));
    if (m_context.access && isVisible())
        m_context.access->refreshAccounts();
}

void AccountsPanel::updateBanner()
{
    if (m_session.accessControlOff) {
        m_banner->setText(tr("<b>Access control is off:</b> there are no accounts, so anyone can change "
                             "calibrations, profiles and the experience database. Add the first account "
                             "(it must be an admin) to switch access control on."));
    } else if (!m_session.allows(Permission::ManageAccounts)) {
        m_banner->setText(tr("%1. The accounts are shown read-only.").arg(m_session.describe()));
    } else {
        m_banner->setText(tr("%1. Changes are written to the audit log.").arg(m_session.describe()));
    }
}

void AccountsPanel::showEvent(QShowEvent *event)
{
    Panel::showEvent(event);
    if (m_context.access)
        m_context.access->refreshAccounts();
}

void AccountsPanel::prepareScreenshot()
{
    if (!m_context.access)
        return;
    QEventLoop loop;
    connect(m_context.access, &core::access::AccessControl::accountsListed, &loop, &QEventLoop::quit);
    QTimer::singleShot(5000, &loop, &QEventLoop::quit);
    m_context.access->refreshAccounts();
    loop.exec();
}

void AccountsPanel::showAccounts(const QList<core::access::Account> &accounts, bool accessControlOff)
{
    m_accessControlOff = accessControlOff;
    m_table->setRowCount(int(accounts.size()));
    for (int row = 0; row < int(accounts.size()); ++row) {
        const auto &a = accounts[row];
        m_table->setItem(row, 0, new QTableWidgetItem(a.name));
        m_table->setItem(row, 1, new QTableWidgetItem(core::access::toString(a.level)));
        m_table->setItem(row, 2,
                         new QTableWidgetItem(
                             a.lockedUntil.isValid()
                                 ? tr("locked until %1 UTC").arg(a.lockedUntil.toString(Qt::ISODate))
                                 : (a.failedAttempts > 0 ? tr("%1 failed attempt(s)").arg(a.failedAttempts)
                                                         : tr("active"))));
    }
    if (accessControlOff)
        m_level->setCurrentIndex(m_level->findData(int(AccessLevel::Admin)));
}

} // namespace sc::ui
