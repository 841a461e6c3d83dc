# Icons, default settings and styles, compiled into the binaries (Qt resource system). An OBJECT
# library, so that the resource initialiser is always linked in.
add_library(splinecell_resources OBJECT splinecell.qrc)
set_target_properties(splinecell_resources PROPERTIES AUTORCC ON POSITION_INDEPENDENT_CODE ON)
target_link_libraries(splinecell_resources PUBLIC Qt6::Core)
add_library(splinecell_resource_objects INTERFACE)
target_sources(splinecell_resource_objects INTERFACE $<TARGET_OBJECTS:splinecell_resources>)

install(FILES icons/splinecell.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
  RENAME io.github.splinecell.SplineCell.svg)
