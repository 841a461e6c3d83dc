# Tests register themselves: every tests/<kind>/**/tst_<thing>.cpp becomes one QTest program and
# one ctest entry named <kind>/<area>/<thing>, labelled with its kind. UI tests run with
# `-platform offscreen` on their own command line. Tests link the libraries, never sources.

set(SPLINECELL_TEST_ENV
  "QT_QPA_PLATFORM=offscreen"
  "SPLINECELL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "SPLINECELL_CLI=$<TARGET_FILE:splinecell-cli>"
  "SPLINECELL_GUI=$<TARGET_FILE:splinecell>"
  "QT_LOGGING_RULES=qt.qpa.*=false")

function(splinecell_register_tests kind libs)
  file(GLOB_RECURSE _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/tst_*.cpp)
  foreach(_src IN LISTS _tests)
    file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR} ${_src})
    get_filename_component(_dir ${_rel} DIRECTORY)
    get_filename_component(_stem ${_src} NAME_WE)
    string(REGEX REPLACE "^tst_" "" _thing ${_stem})
    string(REPLACE "/" "_" _prefix ${_dir})
    set(_exe tst_${_prefix}_${_thing})
    add_executable(${_exe} ${_src})
    target_link_libraries(${_exe} PRIVATE ${libs} Qt6::Test splinecell_options)
    target_compile_definitions(${_exe} PRIVATE
      SPLINECELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SPLINECELL_CLI_PATH="$<TARGET_FILE:splinecell-cli>"
      SPLINECELL_GUI_PATH="$<TARGET_FILE:splinecell>")
    if(kind STREQUAL "integration" OR kind STREQUAL "fault")
      add_dependencies(${_exe} splinecell-cli splinecell)
    endif()
    set(_args)
    if(kind STREQUAL "ui")
      set(_args -platform offscreen)
    endif()
    add_test(NAME ${_dir}/${_thing} COMMAND ${_exe} ${_args})
    set_tests_properties(${_dir}/${_thing} PROPERTIES
      LABELS ${kind} ENVIRONMENT "${SPLINECELL_TEST_ENV}" TIMEOUT 600)
  endforeach()
endfunction()

splinecell_register_tests(unit "splinecell_core")
splinecell_register_tests(integration "splinecell_core")
splinecell_register_tests(fault "splinecell_core")
if(SPLINECELL_BUILD_UI_TESTS)
  splinecell_register_tests(ui "splinecell_ui")
endif()

if(SPLINECELL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The Debian package: built with CPack, inspected, its programs run from an extracted copy.
add_test(NAME integration/packaging/deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/packaging/check_package.sh ${PROJECT_BINARY_DIR})
set_tests_properties(integration/packaging/deb PROPERTIES LABELS integration TIMEOUT 600)
