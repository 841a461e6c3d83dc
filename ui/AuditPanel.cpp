#include "ui/AuditPanel.h"

#include <QEventLoop>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace sc::ui {

namespace {
constexpr int kThreadWaitMs = 5000;
constexpr int kScreenshotWaitMs = 10000;
constexpr int kColumns = 7; ///< #, when, who, level, action, what, before → after
} // namespace

AuditPanel::AuditPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
{
    setObjectName(panelId());
    qRegisterMetaType<QList<core::access::AuditRecord>>();
    qRegisterMetaType<core::access::AuditVerification>();

    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("auditStatus"));
    m_status->setWordWrap(true);
    m_table = new QTableWidget(0, kColumns, this);
    m_table->setObjectName(QStringLiteral("auditTable"));
    m_table->setHorizontalHeaderLabels(
        {tr("#"), tr("When (UTC)"), tr("Who"), tr("Level"), tr("Action"), tr("What"), tr("Before → after")});
    // "Before → after" takes the rest of the width; the others fit their contents (show()).
    m_table->horizontalHeader()->setSectionResizeMode(kColumns - 1, QHeaderView::Stretch);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->hide();
    m_refresh = new QPushButton(tr("Refresh and verify"), this);
    m_refresh->setObjectName(QStringLiteral("auditRefresh"));
    connect(m_refresh, &QPushButton::clicked, this, &AuditPanel::refresh);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_status);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_refresh, 0, Qt::AlignLeft);

    auto *reader = new core::access::AuditReader;
    reader->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, reader, &QObject::deleteLater);
    connect(this, &AuditPanel::loadRequested, reader, &core::access::AuditReader::load);
    connect(reader, &core::access::AuditReader::loaded, this, &AuditPanel::show);
    connect(reader, &core::access::AuditReader::failed, this, [this](const QString &message) {
        m_status->setText(tr("Cannot read the audit log: %1").arg(message));
        m_refresh->setEnabled(true);
        Q_EMIT refreshed();
    });
    m_thread.setObjectName(QStringLiteral("audit-reader"));
    m_thread.start();
}

AuditPanel::~AuditPanel()
{
    m_thread.quit();
    m_thread.wait(kThreadWaitMs);
}

void AuditPanel::refresh()
{
    m_refresh->setEnabled(false);
    Q_EMIT loadRequested(m_context.databasePath, kRowLimit);
}

void AuditPanel::showEvent(QShowEvent *event)
{
    Panel::showEvent(event);
    refresh();
}

void AuditPanel::prepareScreenshot()
{
    QEventLoop loop;
    connect(this, &AuditPanel::refreshed, &loop, &QEventLoop::quit);
    QTimer::singleShot(kScreenshotWaitMs, &loop, &QEventLoop::quit);
    refresh();
    loop.exec();
}

void AuditPanel::show(const QList<core::access::AuditRecord> &records,
                      const core::access::AuditVerification &v)
{
    m_refresh->setEnabled(true);
    if (v.ok && v.records == 0)
        m_status->setText(tr("The audit log is empty: nothing to verify yet."));
    else if (v.ok)
        m_status->setText(tr("Hash chain intact: %n record(s) verified.", nullptr, int(v.records)));
    else
        m_status->setText(
            tr("<b>The audit log has been tampered with:</b> row %1 — %2").arg(v.firstBadId).arg(v.problem));
    m_status->setStyleSheet(v.ok ? QString() : QStringLiteral("color: #b00020;"));
    m_table->setRowCount(int(records.size()));
    for (int row = 0; row < int(records.size()); ++row) {
        const auto &r = records[row];
        const QStringList cells {QString::number(r.id),
                                 r.at,
                                 r.actor,
                                 r.actorLevel,
                                 r.action,
                                 r.target,
                                 r.before + QStringLiteral(" → ") + r.after};
        for (int col = 0; col < int(cells.size()); ++col)
            m_table->setItem(row, col, new QTableWidgetItem(cells[col]));
    }
    // Not resizeColumnsToContents(): it would shrink the stretched last column to its header.
    for (int col = 0; col < kColumns - 1; ++col)
        m_table->resizeColumnToContents(col);
    Q_EMIT refreshed();
}

} // namespace sc::ui
