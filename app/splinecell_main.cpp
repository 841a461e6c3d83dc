// splinecell: the SplineCell GUI. Everything lives in the ui and core libraries.
#include "ui/GuiApplication.h"

int main(int argc, char *argv[])
{
    return sc::ui::GuiApplication::run(argc, argv);
}
