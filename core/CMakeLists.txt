# splinecell_core: cell links, simulation, device protocols, assembly control, learning, storage,
# the worker and the command-line commands. Never QtWidgets.
splinecell_add_library(splinecell_core
  LIBS splinecell_calibration Qt6::Core Qt6::SerialPort Qt6::Sql SQLite::SQLite3 Eigen3::Eigen)
