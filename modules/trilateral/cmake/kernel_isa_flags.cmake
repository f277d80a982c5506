# Per-file compiler flags for the kernels compiled once per instruction set
# (src/kernels_<isa>.cpp); the right one is chosen at run time by src/kernels_dispatch.cpp.
# Used by both builds: standalone and inside OpenCV's build.
include(CheckCXXCompilerFlag)

function(trilateral_set_kernel_isa_flags src_dir)
  # Without -fno-trapping-math GCC keeps the clamp of the exp() argument as a branch and leaves
  # the tap loops scalar; the kernels never rely on floating-point exceptions.
  set(common_flags "")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(common_flags -fno-trapping-math)
  endif()
  set_source_files_properties("${src_dir}/kernels_baseline.cpp" PROPERTIES COMPILE_OPTIONS "${common_flags}")
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i.86)$")
    return()   # the files compile as generic code and are never selected
  endif()
  set(avx2_flags -mavx2 -mfma -mf16c)
  set(avx512_flags -mavx2 -mfma -mf16c -mavx512f -mavx512bw -mavx512dq -mavx512vl -mprefer-vector-width=512)
  foreach(isa avx2 avx512)
    string(REPLACE ";" " " flags_str "${${isa}_flags}")
    check_cxx_compiler_flag("${flags_str}" TRILATERAL_COMPILER_HAS_${isa})
    if(TRILATERAL_COMPILER_HAS_${isa})
      set_source_files_properties("${src_dir}/kernels_${isa}.cpp" PROPERTIES COMPILE_OPTIONS "${common_flags};${${isa}_flags}")
    endif()
  endforeach()
endfunction()
