# libFuzzer targets, one per reader of outside data (tests/fuzz/README.md):
# built by the fuzz preset, run by scripts/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ALTA_BUILD_FUZZERS needs clang, whose libFuzzer the targets link: "
                      "cmake --preset fuzz")
endif()

# The readers are in these modules, which the module order keeps from
# needing any above them: linking their objects instead of the whole of
# libalta leaves the fitters, the exporters and their dependencies out of
# the fuzz build.
set(ALTA_FUZZ_MODULES core param stream io rational model)
add_library(alta_fuzz_readers STATIC)
foreach(module ${ALTA_FUZZ_MODULES})
  target_sources(alta_fuzz_readers PRIVATE $<TARGET_OBJECTS:alta_${module}>)
endforeach()
target_include_directories(alta_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/libalta/include)
target_link_libraries(alta_fuzz_readers
  PUBLIC Eigen3::Eigen Ceres::ceres CapnProto::capnp CapnProto::capnp-json CapnProto::kj
         OpenEXR::OpenEXR)

set(ALTA_FUZZ_TARGETS stream alta_data merl model_frame model_json alta_function exr astm table rgl)
set(ALTA_FUZZ_EXECUTABLES "")
foreach(name ${ALTA_FUZZ_TARGETS})
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE alta_fuzz_readers)
  target_compile_options(fuzz_${name} PRIVATE ${ALTA_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  list(APPEND ALTA_FUZZ_EXECUTABLES fuzz_${name})
endforeach()
# What the fuzz build preset builds: the targets and what they link.
add_custom_target(alta_fuzzers DEPENDS ${ALTA_FUZZ_EXECUTABLES})
