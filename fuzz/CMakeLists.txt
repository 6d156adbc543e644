# libFuzzer harnesses: configure a separate build with clang and GLANCE_FUZZ=ON (see
# docs/RELIABILITY.md). The library is built with ASan + UBSan and coverage instrumentation.
foreach(h fuzz_image fuzz_obj fuzz_gltf fuzz_cli_values)
  add_executable(${h} ${h}.cpp)
  target_link_libraries(${h} PRIVATE glance)
  target_compile_options(${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
endforeach()
