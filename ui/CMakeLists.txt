# splinecell_ui: main window, one class per panel, plots, item models.
splinecell_add_library(splinecell_ui
  LIBS splinecell_core splinecell_resource_objects Qt6::Gui Qt6::Widgets Qt6::Charts Qt6::Svg)
# A program run from its build folder finds the shipped calibration tables in the source tree
# (an absolute path: __FILE__ can be relative under ccache's base_dir or -ffile-prefix-map).
set_property(SOURCE CalibrationDataDirectory.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  SPLINECELL_SOURCE_CALIBRATION_DATA="${PROJECT_SOURCE_DIR}/calibration/data")
