# libalta's modules, lowest first (ARCHITECTURE.md says why in this order).
# Each module is libalta/include/alta/<module>/ (its public headers) and
# libalta/src/<module>/ (its sources and private headers), built as an
# object library that sees only its own headers and those of the modules it
# is allowed to use: an include of a module outside that list fails to
# compile ("No such file or directory"). Every module sees core's: the
# top-level alta/*.h headers and the private util/ headers. The modules'
# objects make one library, alta, which is what tools, tests and users link.
#
#   alta_module(NAME USES MODULE... [WIRE] [LINKS TARGET...])
#
# USES lists every module NAME may include, direct or not; WIRE gives it the
# generated schema headers (format/alta.capnp.h), which only the modules
# that read or write frames may see.

# The wire schema, compiled into libalta. Generated code stays private:
# Cap'n Proto types never appear in public headers.
# Debian's CapnProto config points its tool targets at /usr/lib/bin, where
# nothing is installed: find the compiler and its C++ plugin on PATH.
find_program(ALTA_CAPNP capnp REQUIRED)
find_program(ALTA_CAPNPC_CXX capnpc-c++ REQUIRED)
set(ALTA_SCHEMA ${PROJECT_SOURCE_DIR}/format/alta.capnp)
file(MAKE_DIRECTORY ${ALTA_SCHEMA_OUT}/format)
add_custom_command(
  OUTPUT ${ALTA_SCHEMA_OUT}/format/alta.capnp.h ${ALTA_SCHEMA_OUT}/format/alta.capnp.c++
  COMMAND ${ALTA_CAPNP} compile
          --src-prefix=${PROJECT_SOURCE_DIR}
          -o${ALTA_CAPNPC_CXX}:${ALTA_SCHEMA_OUT}
          ${ALTA_SCHEMA}
  DEPENDS ${ALTA_SCHEMA}
  COMMENT "Compiling format/alta.capnp")

set(ALTA_LAYER_ROOT ${CMAKE_CURRENT_BINARY_DIR}/layers)
# "module: modules it uses", one line each, for tests/layering/check.sh.
file(WRITE ${ALTA_LAYER_ROOT}/modules.txt "")
set(ALTA_MODULE_TARGETS "")
set(ALTA_MODULE_NAMES "")

function(alta_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "WIRE" "" "USES;LINKS")
  set(src ${CMAKE_CURRENT_SOURCE_DIR})
  set(layer ${ALTA_LAYER_ROOT}/${name})
  file(REMOVE_RECURSE ${layer})
  file(MAKE_DIRECTORY ${layer}/alta)
  foreach(header error.h version.h)
    file(CREATE_LINK ${src}/include/alta/${header} ${layer}/alta/${header} SYMBOLIC)
  endforeach()
  file(CREATE_LINK ${src}/src/util ${layer}/util SYMBOLIC)
  foreach(module ${name} ${arg_USES})
    if(NOT module IN_LIST ALTA_MODULE_NAMES AND NOT module STREQUAL name)
      message(FATAL_ERROR "alta_module(${name}): ${module} is not a module below it")
    endif()
    if(IS_DIRECTORY ${src}/include/alta/${module})
      file(CREATE_LINK ${src}/include/alta/${module} ${layer}/alta/${module} SYMBOLIC)
    endif()
    if(IS_DIRECTORY ${src}/src/${module})
      file(CREATE_LINK ${src}/src/${module} ${layer}/${module} SYMBOLIC)
    endif()
  endforeach()
  if(arg_WIRE)
    file(CREATE_LINK ${ALTA_SCHEMA_OUT}/format ${layer}/format SYMBOLIC)
  endif()

  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${src}/src/${name}/*.cpp)
  set(target alta_${name})
  add_library(${target} OBJECT ${sources})
  target_include_directories(${target} PRIVATE ${layer})
  target_compile_options(${target} PRIVATE ${ALTA_WARNINGS})
  target_compile_definitions(${target} PRIVATE ALTA_VERSION="${PROJECT_VERSION}")
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(arg_LINKS)
    target_link_libraries(${target} PRIVATE ${arg_LINKS})
  endif()
  if(arg_WIRE)
    # The generated header must exist before anything includes it.
    add_dependencies(${target} alta_schema)
  endif()
  string(JOIN " " uses ${arg_USES})
  file(APPEND ${ALTA_LAYER_ROOT}/modules.txt "${name}: ${uses}\n")
  set(ALTA_MODULE_NAMES ${ALTA_MODULE_NAMES} ${name} PARENT_SCOPE)
  set(ALTA_MODULE_TARGETS ${ALTA_MODULE_TARGETS} ${target} PARENT_SCOPE)
endfunction()

add_custom_target(alta_schema DEPENDS ${ALTA_SCHEMA_OUT}/format/alta.capnp.h)

alta_module(core WIRE LINKS CapnProto::capnp)
alta_module(param USES core LINKS Eigen3::Eigen)
alta_module(stream USES param WIRE LINKS CapnProto::capnp CapnProto::capnp-json CapnProto::kj)
target_sources(alta_stream PRIVATE ${ALTA_SCHEMA_OUT}/format/alta.capnp.c++)
alta_module(image)
alta_module(color)
alta_module(io USES image stream param LINKS OpenEXR::OpenEXR PNG::PNG)
alta_module(rational USES LINKS Eigen3::Eigen)
alta_module(model USES io image stream param rational WIRE
            LINKS Eigen3::Eigen Ceres::ceres CapnProto::capnp CapnProto::capnp-json CapnProto::kj)
alta_module(filter USES color model rational io image stream param
            LINKS Eigen3::Eigen Ceres::ceres flann::flann_cpp)
alta_module(export USES model rational io image stream param LINKS Eigen3::Eigen Ceres::ceres)
alta_module(stats USES filter color model rational io image stream param LINKS Eigen3::Eigen Ceres::ceres)
alta_module(fit USES stats filter color model rational io image stream param
            LINKS Eigen3::Eigen Ceres::ceres NLopt::nlopt PkgConfig::IPOPT PkgConfig::CLP CGAL::CGAL)
alta_module(cli USES io image stream param LINKS CLI11::CLI11 CapnProto::kj)

# The rational fitters' passes are loops over blocks of samples whose length
# is known only at run time; GCC 12's -O2 (RelWithDebInfo) vectorizes no
# loop that needs a remainder, so these files ask for the cost model that
# does (the same code, 2-wide).
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/src/rational/basis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/fit/normal_equations.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")

# Text files compiled into libalta as string literals:
#
#   alta_embed(SYMBOL FILE...)
#
# defines std::span<const alta::exporter::embedded::File> SYMBOL (declared
# in src/export/embedded.h), one {path, text} per FILE, in a generated
# source of alta_export. Editing a file re-runs the configuration, which
# regenerates the text.
function(alta_embed symbol)
  string(CONCAT cpp "// Generated by libalta/CMakeLists.txt (alta_embed).\n"
         "#include \"export/embedded.h\"\n\nnamespace alta::exporter::embedded {\n"
         "namespace {\nconst File kFiles[] = {\n")
  foreach(file ${ARGN})
    file(READ ${file} text)
    file(RELATIVE_PATH path ${PROJECT_SOURCE_DIR} ${file})
    string(APPEND cpp "{\"${path}\", R\"altaembed(${text})altaembed\"},\n")
  endforeach()
  string(APPEND cpp "};\n}  // namespace\nconst std::span<const File> ${symbol}(kFiles);\n}\n")
  set(out ${ALTA_SCHEMA_OUT}/export/${symbol}.cpp)
  file(CONFIGURE OUTPUT ${out} CONTENT "${cpp}" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARGN})
  target_sources(alta_export PRIVATE ${out})
endfunction()

# alta-export-cpp copies the components' own headers (and geometry.h) into
# the headers it writes, so that the export computes the very function
# libalta evaluates; alta-export-glsl and alta-export-matlab assemble their
# output from the components' translations (src/export/README.md).
file(GLOB ALTA_COMPONENT_HEADERS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/model/components/*.h)
alta_embed(kComponentHeaders
           ${CMAKE_CURRENT_SOURCE_DIR}/include/alta/model/geometry.h ${ALTA_COMPONENT_HEADERS})
file(GLOB ALTA_GLSL_TRANSLATIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/export/glsl/*.glsl)
alta_embed(kGlslTranslations ${ALTA_GLSL_TRANSLATIONS})
file(GLOB ALTA_MATLAB_TRANSLATIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/export/matlab/*.m)
alta_embed(kMatlabTranslations ${ALTA_MATLAB_TRANSLATIONS})

set(objects "")
foreach(target ${ALTA_MODULE_TARGETS})
  list(APPEND objects $<TARGET_OBJECTS:${target}>)
endforeach()
add_library(alta ${objects})
add_library(alta::alta ALIAS alta)
target_include_directories(alta
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(alta
  PUBLIC Eigen3::Eigen CLI11::CLI11 Ceres::ceres
  PRIVATE CapnProto::capnp CapnProto::capnp-json CapnProto::kj NLopt::nlopt PkgConfig::IPOPT
          PkgConfig::CLP CGAL::CGAL OpenEXR::OpenEXR PNG::PNG PkgConfig::LZ4)
set_target_properties(alta PROPERTIES POSITION_INDEPENDENT_CODE ON)
