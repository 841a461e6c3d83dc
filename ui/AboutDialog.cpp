#include "ui/AboutDialog.h"

#include "splinecell/Version.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>

namespace sc::ui {

AboutDialog::AboutDialog(const QString &databasePath, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("aboutDialog"));
    setWindowTitle(tr("About SplineCell"));

    auto *icon = new QLabel(this);
    icon->setPixmap(QIcon(QStringLiteral(":/splinecell/icons/splinecell.svg")).pixmap(64, 64));

    auto *text = new QLabel(this);
    text->setObjectName(QStringLiteral("aboutText"));
    text->setTextFormat(Qt::RichText);
    text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    text->setText(tr("<h3>SplineCell %1</h3>"
                     "<p>Calibration, simulation and learning control for a robotic cell that "
                     "assembles splined shafts into splined holes.</p>"
                     "<p>Qt %2 (built with %3)<br/>Database: %4</p>")
                      .arg(QString::fromLatin1(sc::kVersion), QString::fromLatin1(qVersion()),
                           QStringLiteral(QT_VERSION_STR), databasePath.toHtmlEscaped()));

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(icon, 0, Qt::AlignHCenter);
    layout->addWidget(text);
    layout->addWidget(buttons);
}

} // namespace sc::ui
