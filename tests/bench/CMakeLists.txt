# Benchmarks: see README.md in this folder. They are not tests: nothing here
# is run by ctest, and no figure here is asserted anywhere.

# The generator of the benchmarks' MERL file, written apart from libalta so
# that the MERL round trip is checked against code it does not share.
add_executable(alta-bench-make-merl make_merl.cpp)
target_link_libraries(alta-bench-make-merl PRIVATE CLI11::CLI11)
target_compile_options(alta-bench-make-merl PRIVATE ${ALTA_WARNINGS})
set_target_properties(alta-bench-make-merl PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# `cmake --build build --target bench` builds what run.sh needs and runs it.
add_custom_target(bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
  DEPENDS alta-bench-make-merl ${ALTA_TOOLS}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Running the benchmarks (tests/bench/run.sh)")

# rational-ls on ALTA's timed case (np = 100, nq = 50, 68,579 3-D samples).
add_executable(alta-bench-rational-ls rational_ls.cpp)
target_link_libraries(alta-bench-rational-ls PRIVATE alta::alta CLI11::CLI11)
target_compile_options(alta-bench-rational-ls PRIVATE ${ALTA_WARNINGS})
set_target_properties(alta-bench-rational-ls PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The vertical-segment fitters (rational-qp, rational-parallel, rational-dca)
# with each QP/LP backend, on Kirby2 or a MERL-like 3-D dataset.
add_executable(alta-bench-rational-qp rational_qp.cpp)
target_link_libraries(alta-bench-rational-qp PRIVATE alta::alta CLI11::CLI11)
target_compile_options(alta-bench-rational-qp PRIVATE ${ALTA_WARNINGS})
target_compile_definitions(alta-bench-rational-qp PRIVATE
  ALTA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
set_target_properties(alta-bench-rational-qp PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
