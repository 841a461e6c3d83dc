#pragma once

#include "core/access/Session.h"

#include <QWidget>

class QCheckBox;
class QLabel;
class QPushButton;

namespace sc::core::session {
class CellSession;
}

namespace sc::ui {

class LockedReasonLabel;

/**
 * @brief The experience database as one row of the Learning curves panel (issue 5): how many
 * examples the learned strategy follows and how many states they cover; export them to a CSV
 * file, import one (replacing, or keeping, the stored examples) and reset (engineer level).
 *
 * Every command goes to the CellSession, whose worker holds the experience the cell learns from,
 * and returns at once; the answer comes back as jobFinished, which the panel shows on its status
 * line, so a refusal — a batch running, a bad file with its line, too low a level — is seen
 * where it was asked. One row, so that the plots keep their height.
 */
class ExperienceGroup : public QWidget
{
    Q_OBJECT
public:
    explicit ExperienceGroup(core::session::CellSession *cell, QWidget *parent = nullptr);

    /// @brief Who is logged in: the commands need the engineer level (core checks it again).
    void setSession(const core::access::Session &session);

    /// @brief Asks the cell to write the stored examples to @p path.
    void exportTo(const QString &path);
    /// @brief Asks the cell to store @p path's examples (keeping the stored ones when the
    /// "keep" box is ticked).
    void importFrom(const QString &path);
    /// @brief Asks the cell to forget the experience (the buttons' handler asks first).
    void resetNow();

Q_SIGNALS:
    /// The cell answered a command of this group.
    void jobFinished(bool ok, const QString &message);

private:
    void chooseExport();
    void chooseImport();
    void confirmReset();

    core::session::CellSession *m_cell = nullptr;
    core::access::Session m_session;
    QLabel *m_size = nullptr;
    QPushButton *m_export = nullptr;
    QPushButton *m_import = nullptr;
    QPushButton *m_reset = nullptr;
    QCheckBox *m_append = nullptr;
    LockedReasonLabel *m_lock = nullptr;
    bool m_asked = false; ///< a command of this group awaits its answer
};

} // namespace sc::ui
