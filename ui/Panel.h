#pragma once

#include "core/access/Session.h"

#include <QIcon>
#include <QString>
#include <QWidget>

namespace sc::ui {

/**
 * @brief A page of the main window (one class per panel). The MainWindow lists panels in its
 * navigation and the screenshot mode renders each of them.
 */
class Panel : public QWidget
{
    Q_OBJECT
public:
    using QWidget::QWidget;

    /// Stable identifier: objectName of the panel, file name of its screenshot.
    virtual QString panelId() const = 0;
    /// Navigation text.
    virtual QString title() const = 0;
    /// Navigation icon from the application's resources; none by default. The desktop theme's
    /// icons are not used: a touch panel PC has no theme, and half a set of icons reads worse than none.
    virtual QIcon icon() const { return {}; }

    /// Called by the screenshot mode before the panel is rendered: load or compute whatever the
    /// panel shows so that the picture shows real data. Returns when the panel is ready.
    virtual void prepareScreenshot() { }

    /// The session changed (log-in, log-out, idle log-out): enable what the level allows and
    /// say why the rest is locked. Core checks again on every change.
    virtual void setSession(const core::access::Session &session) { Q_UNUSED(session) }

Q_SIGNALS:
    /// A short message for the status bar.
    void statusMessage(const QString &message);
};

} // namespace sc::ui
