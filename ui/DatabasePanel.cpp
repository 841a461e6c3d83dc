#include "ui/DatabasePanel.h"

#include "core/storage/DatabaseInspector.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <map>

namespace sc::ui {

namespace {
constexpr int kInspectThreadWaitMs = 5000;
constexpr int kScreenshotWaitMs = 10000;
/// What one row of a table is: the same word ("states") counts different things on different
/// pages, and a bare table name does not say which.
QString rowMeaning(const QString &table)
{
    static const std::map<QString, const char *> kMeanings {
        {QStringLiteral("assemblies"), QT_TRANSLATE_NOOP("DatabasePanel", "a recorded assembly")},
        {QStringLiteral("assembly_moves"),
         QT_TRANSLATE_NOOP("DatabasePanel", "a move of a recorded assembly")},
        {QStringLiteral("experience_states"),
         QT_TRANSLATE_NOOP("DatabasePanel",
                           "a distinct state visited by a recorded assembly or an imported "
                           "example, with its visit count")},
        {QStringLiteral("experience_sequences"),
         QT_TRANSLATE_NOOP("DatabasePanel", "a stored example (the moves of one assembly)")},
        {QStringLiteral("experience_steps"),
         QT_TRANSLATE_NOOP("DatabasePanel", "a stored (state, move) step of an example")},
        {QStringLiteral("experience_moves"), QT_TRANSLATE_NOOP("DatabasePanel", "a move code and its name")},
        {QStringLiteral("calibrations"), QT_TRANSLATE_NOOP("DatabasePanel", "an accepted calibration")},
        {QStringLiteral("calibration_points"),
         QT_TRANSLATE_NOOP("DatabasePanel", "a point of a calibration")},
        {QStringLiteral("tuning_profiles"), QT_TRANSLATE_NOOP("DatabasePanel", "a stored profile version")},
        {QStringLiteral("audit_log"), QT_TRANSLATE_NOOP("DatabasePanel", "an audited change")},
        {QStringLiteral("users"), QT_TRANSLATE_NOOP("DatabasePanel", "an account")},
        {QStringLiteral("batch_locks"),
         QT_TRANSLATE_NOOP("DatabasePanel", "a batch that says it is running")},
        {QStringLiteral("sensor_tares"), QT_TRANSLATE_NOOP("DatabasePanel", "a tare of the sensor")},
        {QStringLiteral("sensor_payloads"), QT_TRANSLATE_NOOP("DatabasePanel", "a saved payload")},
        {QStringLiteral("schema_version"), QT_TRANSLATE_NOOP("DatabasePanel", "an applied schema version")},
    };
    const auto it = kMeanings.find(table);
    return it == kMeanings.end() ? QString() : QCoreApplication::translate("DatabasePanel", it->second);
}

} // namespace

DatabasePanel::DatabasePanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
{
    setObjectName(panelId());
    qRegisterMetaType<core::storage::DatabaseInfo>();

    auto *form = new QFormLayout;
    auto makeValue = [this](const char *name) {
        auto *label = new QLabel(this);
        label->setObjectName(QString::fromLatin1(name));
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return label;
    };
    m_path = makeValue("databasePath");
    m_size = makeValue("databaseSize");
    m_schema = makeValue("databaseSchema");
    m_journal = makeValue("databaseJournal");
    m_integrity = makeValue("databaseIntegrity");
    m_path->setText(m_context.databasePath);
    form->addRow(tr("File:"), m_path);
    form->addRow(tr("Size:"), m_size);
    form->addRow(tr("Schema version:"), m_schema);
    form->addRow(tr("Journal mode:"), m_journal);
    form->addRow(tr("Integrity:"), m_integrity);

    m_tables = new QTableWidget(0, 3, this);
    m_tables->setObjectName(QStringLiteral("databaseTables"));
    m_tables->setHorizontalHeaderLabels({tr("Table"), tr("Rows"), tr("One row is")});
    m_tables->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_tables->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_tables->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
    m_tables->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_tables->verticalHeader()->hide();

    m_check = new QPushButton(tr("Run full integrity check"), this);
    m_check->setObjectName(QStringLiteral("checkIntegrityButton"));
    connect(m_check, &QPushButton::clicked, this, [this] { refresh(true); });

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_tables, 1);
    layout->addWidget(m_check, 0, Qt::AlignLeft);

    m_inspector = new core::storage::DatabaseInspector;
    m_inspector->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_inspector, &QObject::deleteLater);
    connect(this, &DatabasePanel::inspectRequested, m_inspector, &core::storage::DatabaseInspector::inspect);
    connect(m_inspector, &core::storage::DatabaseInspector::inspected, this, &DatabasePanel::showInfo);
    connect(m_inspector, &core::storage::DatabaseInspector::failed, this, &DatabasePanel::showFailure);
    m_thread.setObjectName(QStringLiteral("database-inspector"));
    m_thread.start();
}

DatabasePanel::~DatabasePanel()
{
    m_thread.quit();
    m_thread.wait(kInspectThreadWaitMs);
}

void DatabasePanel::refresh(bool fullIntegrityCheck)
{
    if (m_busy)
        return;
    m_busy = true;
    m_check->setEnabled(false);
    m_integrity->setText(fullIntegrityCheck ? tr("checking…") : m_integrity->text());
    Q_EMIT inspectRequested(m_context.databasePath, fullIntegrityCheck);
}

void DatabasePanel::showEvent(QShowEvent *event)
{
    Panel::showEvent(event);
    refresh(false);
}

void DatabasePanel::prepareScreenshot()
{
    QEventLoop loop;
    connect(this, &DatabasePanel::refreshed, &loop, &QEventLoop::quit);
    QTimer::singleShot(kScreenshotWaitMs, &loop, &QEventLoop::quit);
    refresh(true);
    if (m_busy)
        loop.exec();
}

void DatabasePanel::showInfo(const core::storage::DatabaseInfo &info)
{
    m_busy = false;
    m_check->setEnabled(true);
    m_path->setText(info.path);
    // The write-ahead log holds the latest transactions until a checkpoint folds them into the
    // file: the data's size is both.
    const QLocale locale;
    m_size->setText(info.walSizeBytes > 0
                        ? tr("%1 (file %2 + write-ahead log %3)")
                              .arg(locale.formattedDataSize(info.fileSizeBytes + info.walSizeBytes),
                                   locale.formattedDataSize(info.fileSizeBytes),
                                   locale.formattedDataSize(info.walSizeBytes))
                        : locale.formattedDataSize(info.fileSizeBytes));
    m_schema->setText(
        tr("%1 (this build knows up to %2)").arg(info.schemaVersion).arg(info.latestSchemaVersion));
    m_journal->setText(info.journalMode);
    m_integrity->setText(info.integrityOk ? tr("ok") : tr("FAILED: %1").arg(info.integrityMessage));
    m_tables->setRowCount(int(info.tableCounts.size()));
    int row = 0;
    for (const auto &[name, count] : info.tableCounts) {
        m_tables->setItem(row, 0, new QTableWidgetItem(name));
        auto *countItem = new QTableWidgetItem(QLocale().toString(count));
        countItem->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_tables->setItem(row, 1, countItem);
        m_tables->setItem(row, 2, new QTableWidgetItem(rowMeaning(name)));
        ++row;
    }
    Q_EMIT refreshed();
}

void DatabasePanel::showFailure(const QString &message)
{
    m_busy = false;
    m_check->setEnabled(true);
    m_integrity->setText(tr("FAILED: %1").arg(message));
    Q_EMIT statusMessage(message);
    Q_EMIT refreshed();
}

} // namespace sc::ui
