# libFuzzer targets (clang only), built when TRILATERAL_BUILD_FUZZERS is ON: scripts/run_sanitized.sh
# builds them under AddressSanitizer and UndefinedBehaviorSanitizer and fuzzes each for a bounded
# time from its seed corpus in corpus/<target>. Each target also runs once over its corpus as a
# CTest test, so that what fuzzing found stays fixed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TRILATERAL_BUILD_FUZZERS needs clang (libFuzzer); see scripts/run_sanitized.sh")
endif()

function(trilateral_add_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE opencv_trilateral opencv_photo opencv_imgproc opencv_core)
  if(BUILD_TESTING)
    add_test(NAME fuzz_corpus_${name} COMMAND ${name} -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  endif()
endfunction()

trilateral_add_fuzzer(fuzz_trilateral_filter)
trilateral_add_fuzzer(fuzz_tonemap)
trilateral_add_fuzzer(fuzz_mesh_filter)
find_package(OpenMesh QUIET)
if(TARGET OpenMeshCore)
  trilateral_add_fuzzer(fuzz_mesh_reader "${PROJECT_SOURCE_DIR}/samples/mesh_io.cpp")
  target_include_directories(fuzz_mesh_reader PRIVATE "${PROJECT_SOURCE_DIR}/samples")
  target_link_libraries(fuzz_mesh_reader PRIVATE OpenMeshCore)
endif()
