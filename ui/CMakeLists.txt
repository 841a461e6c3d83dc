# splinecell_ui: main window, one class per panel, plots, item models.
splinecell_add_library(splinecell_ui
  LIBS splinecell_core splinecell_resource_objects Qt6::Gui Qt6::Widgets Qt6::Charts Qt6::Svg)
