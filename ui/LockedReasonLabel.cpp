#include "ui/LockedReasonLabel.h"

#include "core/access/AccessLevel.h"

namespace sc::ui {

using core::access::Permission;
using core::access::Session;

namespace {

/// The permission as the subject of a sentence ("Accepting a calibration needs …").
QString gerund(Permission permission)
{
    switch (permission) {
    case Permission::RunProduction:
        return LockedReasonLabel::tr("Running production");
    case Permission::AcceptCalibration:
        return LockedReasonLabel::tr("Accepting a calibration");
    case Permission::EditProfile:
        return LockedReasonLabel::tr("Changing a tuning profile");
    case Permission::ActivateProfile:
        return LockedReasonLabel::tr("Activating a tuning profile");
    case Permission::ManageExperience:
        return LockedReasonLabel::tr("Changing the experience database");
    case Permission::EditPayload:
        return LockedReasonLabel::tr("Changing the payload");
    case Permission::ManageAccounts:
        return LockedReasonLabel::tr("Managing accounts");
    }
    return LockedReasonLabel::tr("This");
}

} // namespace

LockedReasonLabel::LockedReasonLabel(Permission permission, QWidget *parent)
    : QLabel(parent)
    , m_permission(permission)
{
    setWordWrap(true);
    setTextFormat(Qt::PlainText);
    // The colour of a warning, not of an error: nothing went wrong, the level is too low.
    setStyleSheet(QStringLiteral("color: #8a5a00;"));
    hide();
}

void LockedReasonLabel::addControl(QWidget *control)
{
    m_controls.append({control, control->toolTip()});
    control->setEnabled(m_allowed);
    if (!m_allowed)
        control->setToolTip(text());
}

void LockedReasonLabel::setSession(const Session &session)
{
    m_allowed = session.allows(m_permission);
    const QString why = reason(m_permission, session);
    setText(why);
    setVisible(!m_allowed);
    for (const Control &control : std::as_const(m_controls)) {
        if (!control.widget)
            continue;
        control.widget->setEnabled(m_allowed);
        // A disabled control still shows its tooltip: the reason is also where the pointer is.
        control.widget->setToolTip(m_allowed ? control.toolTip : why);
    }
}

QString LockedReasonLabel::reason(Permission permission, const Session &session)
{
    if (session.allows(permission))
        return {};
    const QString level = core::access::toString(core::access::requiredLevel(permission));
    if (session.user.isEmpty())
        return tr("%1 needs the %2 level — log in (File → Log in).").arg(gerund(permission), level);
    const bool vowel = QStringLiteral("aeiou").contains(level.front());
    return tr("%1 needs the %2 level; %3 — log in as %4 %2 or higher (File → Log in).")
        .arg(gerund(permission), level, session.describe(),
             vowel ? QStringLiteral("an") : QStringLiteral("a"));
}

} // namespace sc::ui
