# splinecell_calibration: element fits, coupling matrix, assembled-sensor check, file formats.
# Qt Core and Eigen only.
splinecell_add_library(splinecell_calibration LIBS Qt6::Core Eigen3::Eigen)

# Reference tables and geometries from the thesis (App. E, Tables I, IA, II, IIA).
if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/data)
  install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/splinecell/calibration)
endif()
