#pragma once

#include "core/access/AuditReader.h"
#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <QThread>

class QLabel;
class QPushButton;
class QTableWidget;

namespace sc::ui {

/**
 * @brief The audit log, newest first, and whether its hash chain is intact (who accepted which
 * calibration, changed which profile, reset the experience, managed which account).
 */
class AuditPanel : public Panel
{
    Q_OBJECT
public:
    static constexpr int kRowLimit = 1000;

    explicit AuditPanel(const AppContext &context, QWidget *parent = nullptr);
    ~AuditPanel() override;

    QString panelId() const override { return QStringLiteral("audit"); }
    QString title() const override { return tr("Audit log"); }
    void prepareScreenshot() override;
    void refresh();

Q_SIGNALS:
    void loadRequested(const QString &path, int limit);
    void refreshed();

protected:
    void showEvent(QShowEvent *event) override;

private:
    void show(const QList<sc::core::access::AuditRecord> &records,
              const sc::core::access::AuditVerification &v);

    AppContext m_context;
    QThread m_thread;
    QLabel *m_status = nullptr;
    QTableWidget *m_table = nullptr;
    QPushButton *m_refresh = nullptr;
};

} // namespace sc::ui
