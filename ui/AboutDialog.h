#pragma once

#include <QDialog>

namespace sc::ui {

/**
 * @brief Help → About: SplineCell's version, the Qt version it runs on, the database in use.
 */
class AboutDialog : public QDialog
{
    Q_OBJECT
public:
    AboutDialog(const QString &databasePath, QWidget *parent = nullptr);
};

} // namespace sc::ui
