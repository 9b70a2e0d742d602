# libFuzzer targets (clang only): ./test.sh builds them into build-fuzz/ and runs each briefly.
foreach(target FuzzBinFile FuzzScene FuzzColorMaps)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE ISR::Core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
