# Run as a script (cmake -DCL_DIR=<dir> -DMODULE=<name> -DOUTPUT=<file.cpp> -P embed_opencl.cmake):
# writes <file.cpp> and <file.hpp> holding every <dir>/*.cl as a cv::ocl::internal::ProgramEntry
# named cv::ocl::<name>::<file>_oclsrc, the names OpenCV's own build gives the kernels of a
# module's src/opencl folder, so that the sources use the kernels the same way in both builds.
file(GLOB cl_files "${CL_DIR}/*.cl")
list(SORT cl_files)
if(NOT cl_files)
  message(FATAL_ERROR "no .cl files in ${CL_DIR}")
endif()
string(REGEX REPLACE "\\.cpp$" ".hpp" output_hpp "${OUTPUT}")
get_filename_component(hpp_name "${output_hpp}" NAME)

set(decls "")
set(defs "")
foreach(cl ${cl_files})
  get_filename_component(name "${cl}" NAME_WE)
  file(READ "${cl}" code)
  # One C string literal per line of the source, escaped.
  string(REPLACE "\\" "\\\\" code "${code}")
  string(REPLACE "\"" "\\\"" code "${code}")
  string(REPLACE "\n" "\\n\"\n\"" code "${code}")
  string(MD5 hash "${code}")
  string(APPEND decls "extern struct cv::ocl::internal::ProgramEntry ${name}_oclsrc;\n")
  string(APPEND defs "struct cv::ocl::internal::ProgramEntry ${name}_oclsrc = {moduleName, \"${name}\",\n\"${code}\", \"${hash}\", NULL};\n")
endforeach()

set(guard_begin "#include \"opencv2/core/ocl.hpp\"\n#include \"opencv2/core/ocl_genbase.hpp\"\n\n#ifdef HAVE_OPENCL\nnamespace cv { namespace ocl { namespace ${MODULE} {\n")
set(guard_end "}}} // namespace cv::ocl::${MODULE}\n#endif\n")
set(hpp "// Generated from ${CL_DIR} by embed_opencl.cmake. Do not edit.\n${guard_begin}${decls}${guard_end}")
set(cpp "// Generated from ${CL_DIR} by embed_opencl.cmake. Do not edit.\n#include \"opencv2/core/opencl/ocl_defs.hpp\"\n#include \"${hpp_name}\"\n${guard_begin}static const char* const moduleName = \"${MODULE}\";\n${defs}${guard_end}")
file(WRITE "${OUTPUT}" "${cpp}")
# Rewritten only when it changes, so that the sources including it are not rebuilt for nothing.
if(EXISTS "${output_hpp}")
  file(READ "${output_hpp}" old)
endif()
if(NOT "${old}" STREQUAL "${hpp}")
  file(WRITE "${output_hpp}" "${hpp}")
endif()
