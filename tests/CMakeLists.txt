find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Unit tests: one executable per module (tests/unit/<module>_*.cpp).
file(GLOB ALTA_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(alta_unit_tests ${ALTA_UNIT_SOURCES})
target_link_libraries(alta_unit_tests PRIVATE alta GTest::gtest_main CapnProto::capnp)
# Stream tests craft frames by hand, so they see the generated schema.
target_include_directories(alta_unit_tests PRIVATE ${ALTA_SCHEMA_OUT})
target_compile_options(alta_unit_tests PRIVATE ${ALTA_WARNINGS})
target_compile_definitions(alta_unit_tests PRIVATE
  ALTA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ALTA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(alta_unit_tests DISCOVERY_TIMEOUT 60)

# CLI tests and pipeline cases run the installed-layout binaries.
set(ALTA_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run.sh ${ALTA_BIN_DIR})
add_test(NAME cases COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/run.sh ${ALTA_BIN_DIR})
add_test(NAME docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs.sh ${ALTA_BIN_DIR}
         ${PROJECT_SOURCE_DIR})
set_tests_properties(cli cases docs PROPERTIES
  ENVIRONMENT "ALTA_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
# What users get stays what it was when tests/compat/manifest.sha256 was
# recorded (tests/compat/check.sh).
add_test(NAME compat COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compat/check.sh ${ALTA_BIN_DIR})
set_tests_properties(compat PROPERTIES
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
