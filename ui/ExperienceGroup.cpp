#include "ui/ExperienceGroup.h"

#include "core/session/CellSession.h"
#include "ui/LockedReasonLabel.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

namespace sc::ui {

ExperienceGroup::ExperienceGroup(core::session::CellSession *cell, QWidget *parent)
    : QWidget(parent)
    , m_cell(cell)
    , m_session(core::access::Session::accessControlDisabled())
{
    setObjectName(QStringLiteral("experienceGroup"));
    m_size = new QLabel(tr("—"), this);
    m_size->setObjectName(QStringLiteral("experienceSize"));
    m_export = new QPushButton(tr("Export…"), this);
    m_export->setObjectName(QStringLiteral("experienceExport"));
    m_import = new QPushButton(tr("Import…"), this);
    m_import->setObjectName(QStringLiteral("experienceImport"));
    m_append = new QCheckBox(tr("keep stored"), this);
    m_append->setObjectName(QStringLiteral("experienceAppend"));
    m_append->setToolTip(tr("Import beside the stored examples instead of replacing them"));
    m_size->setToolTip(tr("Stored examples the learned strategy follows, and the states they cover"));
    m_export->setToolTip(tr("Write the stored examples to a CSV file"));
    m_import->setToolTip(
        tr("Store a CSV file's examples (replacing the stored ones unless 'keep stored' is ticked)"));
    m_reset = new QPushButton(tr("Reset…"), this);
    m_reset->setObjectName(QStringLiteral("experienceReset"));
    m_reset->setToolTip(tr("Forget the stored examples; the assembly history stays"));
    m_lock = new LockedReasonLabel(core::access::Permission::ManageExperience, this);
    m_lock->setObjectName(QStringLiteral("experienceLockedReason"));
    for (QWidget *w : {static_cast<QWidget *>(m_export), static_cast<QWidget *>(m_import),
                       static_cast<QWidget *>(m_append), static_cast<QWidget *>(m_reset)})
        m_lock->addControl(w);

    auto *row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Experience:"), this));
    row->addWidget(m_size);
    row->addWidget(m_export);
    row->addWidget(m_import);
    row->addWidget(m_append);
    row->addWidget(m_reset);
    // The reason, when locked, goes under the row: beside it, it would wrap into a tall column.
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(row);
    layout->addWidget(m_lock);

    connect(m_export, &QPushButton::clicked, this, &ExperienceGroup::chooseExport);
    connect(m_import, &QPushButton::clicked, this, &ExperienceGroup::chooseImport);
    connect(m_reset, &QPushButton::clicked, this, &ExperienceGroup::confirmReset);
    if (!m_cell) {
        setEnabled(false);
        m_size->setText(tr("no cell"));
        return;
    }
    connect(m_cell, &core::session::CellSession::experienceChanged, this,
            [this](qint64 examples, qint64 states) {
                m_size->setText(tr("%1 examples · %2 states").arg(examples).arg(states));
            });
    connect(m_cell, &core::session::CellSession::experienceJobFinished, this,
            [this](bool ok, const QString &m) {
                // Another group (a second panel) may have asked: answer only what this one asked.
                if (!m_asked)
                    return;
                m_asked = false;
                Q_EMIT jobFinished(ok, m);
            });
    m_cell->reportExperience();
}

void ExperienceGroup::setSession(const core::access::Session &session)
{
    m_session = session;
    m_lock->setSession(session);
}

void ExperienceGroup::exportTo(const QString &path)
{
    if (!m_cell)
        return;
    m_asked = true;
    m_cell->exportExperience(path, m_session);
}

void ExperienceGroup::importFrom(const QString &path)
{
    if (!m_cell)
        return;
    m_asked = true;
    m_cell->importExperience(path, m_append->isChecked(), m_session);
}

void ExperienceGroup::resetNow()
{
    if (!m_cell)
        return;
    m_asked = true;
    m_cell->resetExperience(m_session);
}

void ExperienceGroup::chooseExport()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the experience"),
                                                      QStringLiteral("experience.csv"), tr("CSV (*.csv)"));
    if (!path.isEmpty())
        exportTo(path);
}

void ExperienceGroup::chooseImport()
{
    const QString path
        = QFileDialog::getOpenFileName(this, tr("Import an experience"), QString(), tr("CSV (*.csv)"));
    if (!path.isEmpty())
        importFrom(path);
}

void ExperienceGroup::confirmReset()
{
    const auto answer = QMessageBox::question(
        this, tr("Reset the experience"),
        tr("Forget every stored example? The learned strategy starts again from its rules; the "
           "assembly history stays. Export first to keep a copy."),
        QMessageBox::Reset | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer == QMessageBox::Reset)
        resetNow();
}

} // namespace sc::ui
