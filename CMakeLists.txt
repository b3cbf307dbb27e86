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

option(ALTA_BUILD_TESTS "Build the test suite" ON)
option(ALTA_BUILD_BENCHMARKS "Build the benchmarks" ON)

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

set(ALTA_WARNINGS -Wall -Wextra -Werror)

# The wire schema, compiled into libalta. Generated code stays private:
# Cap'n Proto types never appear in public headers.
# Debian's CapnProto config points its tool targets at /usr/lib/bin, where
# nothing is installed: find the compiler and its C++ plugin on PATH.
find_program(ALTA_CAPNP capnp REQUIRED)
find_program(ALTA_CAPNPC_CXX capnpc-c++ REQUIRED)
set(ALTA_SCHEMA ${CMAKE_CURRENT_SOURCE_DIR}/format/alta.capnp)
set(ALTA_SCHEMA_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${ALTA_SCHEMA_OUT}/format)
add_custom_command(
  OUTPUT ${ALTA_SCHEMA_OUT}/format/alta.capnp.h ${ALTA_SCHEMA_OUT}/format/alta.capnp.c++
  COMMAND ${ALTA_CAPNP} compile
          --src-prefix=${CMAKE_CURRENT_SOURCE_DIR}
          -o${ALTA_CAPNPC_CXX}:${ALTA_SCHEMA_OUT}
          ${ALTA_SCHEMA}
  DEPENDS ${ALTA_SCHEMA}
  COMMENT "Compiling format/alta.capnp")

file(GLOB_RECURSE ALTA_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/libalta/src/*.cpp)
add_library(alta
  ${ALTA_LIB_SOURCES}
  ${ALTA_SCHEMA_OUT}/format/alta.capnp.c++)
add_library(alta::alta ALIAS alta)
target_include_directories(alta
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/libalta/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${ALTA_SCHEMA_OUT} ${CMAKE_CURRENT_SOURCE_DIR}/libalta/src)
target_compile_definitions(alta PRIVATE
  ALTA_VERSION="${PROJECT_VERSION}")
target_link_libraries(alta
  PUBLIC Eigen3::Eigen CLI11::CLI11 Ceres::ceres
  PRIVATE CapnProto::capnp CapnProto::capnp-json CapnProto::kj)
target_compile_options(alta PRIVATE ${ALTA_WARNINGS})
set_target_properties(alta PROPERTIES POSITION_INDEPENDENT_CODE ON)

# One executable per directory of tools/.
file(GLOB ALTA_TOOL_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/tools/alta-*)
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
