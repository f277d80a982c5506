# Sample apps, built into build/bin.
function(trilateral_add_sample name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE opencv_trilateral opencv_imgcodecs opencv_imgproc opencv_photo opencv_core)
endfunction()

trilateral_add_sample(trilateral_filter)
trilateral_add_sample(trilateral_tonemap)
