# libFuzzer targets (clang only): ./test.sh builds them into build-fuzz/ and runs each briefly.
foreach(target FuzzBinFile FuzzScene FuzzColorMaps)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE ISR::Core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# The checkpoint reader is the isr tool's (tools/), compiled in.
add_executable(FuzzISR3DCheckpoint FuzzISR3DCheckpoint.cxx ${CMAKE_SOURCE_DIR}/tools/isrISR3DCheckpoint.cxx)
target_include_directories(FuzzISR3DCheckpoint PRIVATE ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(FuzzISR3DCheckpoint PRIVATE VTK::CommonCore VTK::CommonDataModel)
target_compile_options(FuzzISR3DCheckpoint PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(FuzzISR3DCheckpoint PRIVATE -fsanitize=fuzzer,address,undefined)
