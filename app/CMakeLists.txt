# Thin mains over the libraries.
add_executable(splinecell splinecell_main.cpp)
target_link_libraries(splinecell PRIVATE splinecell_ui)

add_executable(splinecell-cli splinecell_cli_main.cpp)
target_link_libraries(splinecell-cli PRIVATE splinecell_core)

install(TARGETS splinecell splinecell-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
