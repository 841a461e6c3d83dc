#pragma once

#include "core/storage/DatabaseInfo.h"
#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <QThread>

class QLabel;
class QPushButton;
class QTableWidget;

namespace sc::core::storage {
class DatabaseInspector;
}

namespace sc::ui {

/**
 * @brief The database the app is using: file, size, schema version, journal mode, integrity and
 * the row count of every table. The integrity check runs on a thread of its own.
 */
class DatabasePanel : public Panel
{
    Q_OBJECT
public:
    explicit DatabasePanel(const AppContext &context, QWidget *parent = nullptr);
    ~DatabasePanel() override;

    QString panelId() const override { return QStringLiteral("database"); }
    QString title() const override { return tr("Database"); }
    void prepareScreenshot() override;

    /// Starts a (full) integrity check and refresh; the answer arrives asynchronously.
    void refresh(bool fullIntegrityCheck);

Q_SIGNALS:
    void inspectRequested(const QString &path, bool fullIntegrityCheck);
    void refreshed();

protected:
    void showEvent(QShowEvent *event) override;

private:
    void showInfo(const sc::core::storage::DatabaseInfo &info);
    void showFailure(const QString &message);

    AppContext m_context;
    QThread m_thread;
    core::storage::DatabaseInspector *m_inspector = nullptr;
    QLabel *m_path = nullptr;
    QLabel *m_size = nullptr;
    QLabel *m_schema = nullptr;
    QLabel *m_journal = nullptr;
    QLabel *m_integrity = nullptr;
    QTableWidget *m_tables = nullptr;
    QPushButton *m_check = nullptr;
    bool m_busy = false;
};

} // namespace sc::ui
