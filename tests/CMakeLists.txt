find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Unit tests: one executable per module (tests/unit/<module>_*.cpp).
file(GLOB ALTA_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(alta_unit_tests ${ALTA_UNIT_SOURCES})
# The EXR tests make and read images with OpenEXR's own API, apart from
# alta's; the PNG tests read pictures with libpng's.
target_link_libraries(alta_unit_tests PRIVATE alta GTest::gtest_main CapnProto::capnp
                      OpenEXR::OpenEXR PNG::PNG)
# Stream tests craft frames by hand, so they see the generated schema.
target_include_directories(alta_unit_tests PRIVATE ${ALTA_SCHEMA_OUT})
target_compile_options(alta_unit_tests PRIVATE ${ALTA_WARNINGS})
target_compile_definitions(alta_unit_tests PRIVATE
  ALTA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ALTA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
# One ctest test per GoogleTest test, or, with ALTA_UNIT_SHARDS=N, N tests
# that each run a shard of them in one process: the sanitizer build (the
# debug preset) starts a process in about a second, which over some 500
# tests is most of the time its unit tests take.
set(ALTA_UNIT_SHARDS 0 CACHE STRING "Run the unit tests as this many ctest tests (0: one per test)")
if(ALTA_UNIT_SHARDS GREATER 0)
  math(EXPR last "${ALTA_UNIT_SHARDS} - 1")
  foreach(i RANGE ${last})
    math(EXPR n "${i} + 1")
    add_test(NAME unit-shard-${n}-of-${ALTA_UNIT_SHARDS} COMMAND alta_unit_tests --gtest_brief=1)
    set_tests_properties(unit-shard-${n}-of-${ALTA_UNIT_SHARDS} PROPERTIES LABELS unit
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${ALTA_UNIT_SHARDS};GTEST_SHARD_INDEX=${i}")
  endforeach()
else()
  gtest_discover_tests(alta_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

# An independent reading of images' pixels through OpenEXR's RGBA
# interface, for working out the expected outputs of the cases that read
# images (tests/tools/exr_pixels.cpp says how).
add_executable(exr-pixels tools/exr_pixels.cpp)
target_link_libraries(exr-pixels PRIVATE OpenEXR::OpenEXR)
target_compile_options(exr-pixels PRIVATE ${ALTA_WARNINGS})
set_target_properties(exr-pixels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# The same for PNG pictures, through libpng's reading interface
# (tests/tools/png_pixels.cpp).
add_executable(png-pixels tools/png_pixels.cpp)
target_link_libraries(png-pixels PRIVATE PNG::PNG)
target_compile_options(png-pixels PRIVATE ${ALTA_WARNINGS})
set_target_properties(png-pixels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# CLI tests and pipeline cases run the installed-layout binaries.
set(ALTA_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run.sh ${ALTA_BIN_DIR})
add_test(NAME cases COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/run.sh ${ALTA_BIN_DIR})
add_test(NAME docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs.sh ${ALTA_BIN_DIR}
         ${PROJECT_SOURCE_DIR})
set_tests_properties(cli cases docs PROPERTIES
  ENVIRONMENT "ALTA_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
# Labels select tests by kind (ctest -L cli); scripts/test-sanitizers.sh
# runs the unit and CLI tests under the debug preset's sanitizers.
set_tests_properties(cli PROPERTIES LABELS cli)
set_tests_properties(cases PROPERTIES LABELS cases)
set_tests_properties(docs PROPERTIES LABELS docs)
# The longest tests start first, so that parallel jobs end together.
set_tests_properties(cases PROPERTIES COST 1000)
set_tests_properties(cli PROPERTIES COST 500)
# What users get stays what it was when tests/compat/manifest.sha256 was
# recorded (tests/compat/check.sh).
# The README's pictures are what its command block makes.
add_test(NAME readme-images COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/readme-images.sh
                                    ${ALTA_BIN_DIR} --check)
add_test(NAME compat COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat/check.sh ${ALTA_BIN_DIR})
set_tests_properties(compat PROPERTIES LABELS compat
  ENVIRONMENT "ALTA_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
# The module order: no module's include path reaches a module above it, and
# a wrong include fails to compile.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check.sh
         ${CMAKE_BINARY_DIR} ${CMAKE_CXX_COMPILER})
# The components' GLSL and Octave translations, each file compiled by
# glslangValidator or run by GNU Octave (tests/export/check-translations.sh).
foreach(language glsl matlab)
  add_test(NAME export-translations-${language}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export/check-translations.sh ${language}
                   ${PROJECT_SOURCE_DIR})
endforeach()

# Every tracked C++ file as .clang-format writes it (tests/format/check.sh,
# which skips .clang-format-ignore's files).
option(ALTA_CHECK_FORMAT "Test that every C++ file is formatted as .clang-format says" ON)
find_program(ALTA_CLANG_FORMAT clang-format)
if(ALTA_CHECK_FORMAT)
  if(NOT ALTA_CLANG_FORMAT)
    message(FATAL_ERROR "ALTA_CHECK_FORMAT needs clang-format")
  endif()
  add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(format PROPERTIES LABELS format
    ENVIRONMENT "CLANG_FORMAT=${ALTA_CLANG_FORMAT}")
endif()
# The check itself, on a small tree of its own, whether or not it is on
# (skipped without clang-format).
add_test(NAME format-selftest COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/selftest.sh)
set_tests_properties(format-selftest PROPERTIES LABELS format SKIP_RETURN_CODE 77)
if(ALTA_CLANG_FORMAT)
  set_tests_properties(format-selftest PROPERTIES ENVIRONMENT "CLANG_FORMAT=${ALTA_CLANG_FORMAT}")
endif()
