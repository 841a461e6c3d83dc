# Desktop integration and the Debian package: `cpack -G DEB` in the build folder.
install(FILES io.github.splinecell.SplineCell.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES io.github.splinecell.SplineCell.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# Manual pages (written by hand from the programs' --help), compressed at build time as Debian
# policy wants them: gzip -9n stores no name and no time stamp, so the package is reproducible.
find_program(SPLINECELL_GZIP gzip REQUIRED)
set(_splinecell_man_gz)
foreach(_page splinecell.1 splinecell-cli.1)
  set(_copy ${CMAKE_CURRENT_BINARY_DIR}/man/${_page})
  add_custom_command(OUTPUT ${_copy}.gz
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/man/${_page} ${_copy}
    COMMAND ${SPLINECELL_GZIP} -9nf ${_copy}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/${_page}
    COMMENT "Compressing the manual page ${_page}"
    VERBATIM)
  list(APPEND _splinecell_man_gz ${_copy}.gz)
endforeach()
add_custom_target(splinecell_man ALL DEPENDS ${_splinecell_man_gz})
install(FILES ${_splinecell_man_gz} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/splinecell RENAME copyright)

set(CPACK_PACKAGE_NAME "splinecell")
set(CPACK_PACKAGE_VENDOR "SplineCell")
set(CPACK_PACKAGE_CONTACT "SplineCell maintainers <maintainers@splinecell.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Robotic splined shaft-hole assembly: calibration, simulation, learning control")
set(CPACK_PACKAGE_DESCRIPTION
  "SplineCell runs and calibrates a robotic cell that assembles splined shafts into splined holes\n"
  "with a six-axis strain-gauge wrist sensor, a passive compliance device and a learning algorithm.\n"
  "It works on a simulated cell with no hardware, or on a real cell over serial ports.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
# Shared-library dependencies come from dpkg-shlibdeps; the plugins Qt loads at run time (SQLite
# driver, platform and SVG plugins) are not linked, so they are named here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, qt6-qpa-plugins, libqt6svg6")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "socat")
set(CPACK_GENERATOR "DEB")
include(CPack)
