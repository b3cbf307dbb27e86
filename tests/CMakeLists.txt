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

# Every tracked C++ file as .clang-format writes it (tests/format/check.sh,
# which skips .clang-format-ignore's files). Off until the tree has been
# reformatted: today most files drift.
option(ALTA_CHECK_FORMAT "Test that every C++ file is formatted as .clang-format says" OFF)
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
