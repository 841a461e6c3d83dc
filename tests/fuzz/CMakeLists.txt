# libFuzzer targets (clang only): configure with -DSPLINECELL_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++.
# Every fuzz_<name>.cpp becomes an executable; its seed corpus is corpus/<name>/.
# scripts/fuzz.sh builds them and runs each for a while (CI runs it briefly).
file(GLOB _fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(_src IN LISTS _fuzzers)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE splinecell_core splinecell_options)
  target_link_options(${_name} PRIVATE -fsanitize=fuzzer)
endforeach()
