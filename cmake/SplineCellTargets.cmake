# Shared settings for SplineCell's own targets: warnings (as errors), include root, sanitizers.

add_library(splinecell_options INTERFACE)
target_compile_options(splinecell_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
  $<$<BOOL:${SPLINECELL_WERROR}>:-Werror>)
target_compile_definitions(splinecell_options INTERFACE
  QT_NO_KEYWORDS QT_NO_URL_CAST_FROM_STRING
  $<$<CONFIG:Debug>:SPLINECELL_DEBUG>)
target_include_directories(splinecell_options INTERFACE
  ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)

# Debug information is most of a Debug or sanitizer build's size, and every test program carries
# its own copy of the static libraries' share: compressed, the CI run (two such trees and the
# fuzz build) fits in about a third of the disk. gdb, ASan's symbolizer and llvm-symbolizer all
# read compressed sections.
if(SPLINECELL_COMPRESS_DEBUG_INFO AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(splinecell_options INTERFACE -gz)
  target_link_options(splinecell_options INTERFACE -gz)
endif()

if(SPLINECELL_SANITIZE)
  # ThreadSanitizer and AddressSanitizer each take over the allocator and the shadow memory;
  # the compilers refuse the pair, so say which option is wrong before the first compile does.
  string(REPLACE "," ";" _sanitizers "${SPLINECELL_SANITIZE}")
  if("thread" IN_LIST _sanitizers AND ("address" IN_LIST _sanitizers OR "leak" IN_LIST _sanitizers))
    message(FATAL_ERROR "SPLINECELL_SANITIZE='${SPLINECELL_SANITIZE}': 'thread' cannot be combined with 'address' or 'leak'")
  endif()
  target_compile_options(splinecell_options INTERFACE -fsanitize=${SPLINECELL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(splinecell_options INTERFACE -fsanitize=${SPLINECELL_SANITIZE})
endif()

# splinecell_add_library(NAME DIR LIBS...) — a static library from every .cpp/.h under DIR.
# Sources are globbed (CONFIGURE_DEPENDS) so that a new class is one new file pair; data/ and
# fuzz/ sub-folders are excluded.
function(splinecell_add_library name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  list(FILTER _sources EXCLUDE REGEX "/(data|fuzz)/")
  add_library(${name} STATIC ${_sources})
  target_link_libraries(${name} PUBLIC splinecell_options ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
