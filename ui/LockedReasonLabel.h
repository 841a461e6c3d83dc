#pragma once

#include "core/access/Permission.h"
#include "core/access/Session.h"

#include <QLabel>
#include <QList>
#include <QPointer>

namespace sc::ui {

/**
 * @brief Says why a panel's controls are locked: for one permission, it disables the controls
 * added to it when the session's level does not hold the permission, and shows a line such as
 * "Accepting a calibration needs the technician level — log in (File → Log in)". It hides itself
 * when the level allows the permission. Core checks the level again on every change; this is
 * what the user sees before trying.
 */
class LockedReasonLabel : public QLabel
{
    Q_OBJECT
public:
    explicit LockedReasonLabel(core::access::Permission permission, QWidget *parent = nullptr);

    /// @brief A control that @p permission locks: disabled while the session does not allow it.
    void addControl(QWidget *control);
    /// @brief Enables or disables the controls for @p session and shows or hides the reason.
    void setSession(const core::access::Session &session);

    core::access::Permission permission() const { return m_permission; }
    /// @brief Whether the last session given allows the permission.
    bool allowed() const { return m_allowed; }

    /// @brief The reason shown to @p session for @p permission (empty when it is allowed).
    static QString reason(core::access::Permission permission, const core::access::Session &session);

private:
    core::access::Permission m_permission;
    bool m_allowed = true;
    struct Control
    {
        QPointer<QWidget> widget;
        QString toolTip; ///< its own tooltip, shown again when it is unlocked
    };
    QList<Control> m_controls;
};

} // namespace sc::ui
