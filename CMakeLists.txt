cmake_minimum_required(VERSION 3.25)
# Debian's CapnProto config needs the C language enabled.
project(alta VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ALTA_BUILD_TOOLS "Build the tools" ON)
option(ALTA_BUILD_TESTS "Build the test suite (needs the tools)" ON)
option(ALTA_BUILD_BENCHMARKS "Build the benchmarks" ON)
# The libFuzzer targets of tests/fuzz, with clang: the fuzz preset, which
# builds nothing else (scripts/fuzz.sh).
option(ALTA_BUILD_FUZZERS "Build the fuzz targets" OFF)
if(ALTA_BUILD_TESTS AND NOT ALTA_BUILD_TOOLS)
  message(FATAL_ERROR "ALTA_BUILD_TESTS needs ALTA_BUILD_TOOLS: the tests run the tools")
endif()

include(GNUInstallDirs)

# Every dependency is a Debian 12 package found through its CMake config.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(CapnProto REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Ceres REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(CGAL REQUIRED CONFIG)
find_package(flann REQUIRED CONFIG)
find_package(OpenEXR REQUIRED CONFIG)
# libpng-dev ships no CMake config: CMake's own FindPNG finds it (PNG::PNG).
find_package(PNG REQUIRED)
# Debian's coinor-libipopt-dev ships a pkg-config file, no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# coinor-libclp-dev likewise: CLP, the interval fitters' double-precision
# QP and LP solver.
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
# FLANN is used through its headers, whose serialization code calls LZ4;
# flann's CMake config names no link dependency for it, liblz4-dev's
# pkg-config file does.
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

set(ALTA_WARNINGS -Wall -Wextra -Werror)
# GCC 12 at -O3 reports overlapping or null memcpy arguments inside
# std::string and std::vector code that cannot reach them (its known false
# positives); they stay warnings so that a Release build is not refused.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND ALTA_WARNINGS -Wno-error=restrict -Wno-error=nonnull -Wno-error=stringop-overflow)
endif()

# The wire schema's generated code (libalta/CMakeLists.txt compiles it).
set(ALTA_SCHEMA_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)

# libalta: one library for users, built as modules in one order, each of
# which sees only the headers of the modules below it (libalta/CMakeLists.txt).
add_subdirectory(libalta)

# One executable per directory of tools/.
set(ALTA_TOOL_DIRS "")
if(ALTA_BUILD_TOOLS)
  file(GLOB ALTA_TOOL_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/tools/alta-*)
endif()
set(ALTA_TOOLS "")
foreach(dir ${ALTA_TOOL_DIRS})
  get_filename_component(tool ${dir} NAME)
  file(GLOB tool_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_executable(${tool} ${tool_sources})
  target_link_libraries(${tool} PRIVATE alta)
  target_compile_options(${tool} PRIVATE ${ALTA_WARNINGS})
  set_target_properties(${tool} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  list(APPEND ALTA_TOOLS ${tool})
endforeach()

install(TARGETS alta ${ALTA_TOOLS}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY libalta/include/alta DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES format/alta.capnp format/SPEC.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/alta)
file(GLOB ALTA_MAN1 CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/*.1)
file(GLOB ALTA_MAN7 CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/*.7)
install(FILES ${ALTA_MAN1} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${ALTA_MAN7} DESTINATION ${CMAKE_INSTALL_MANDIR}/man7)
# bash-completion loads completions by command name: one copy per tool.
foreach(tool ${ALTA_TOOLS})
  install(FILES completions/alta.bash
    DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
    RENAME ${tool})
endforeach()
install(FILES completions/_alta DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)

if(ALTA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ALTA_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(ALTA_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
