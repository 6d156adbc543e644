# libFuzzer harnesses: configure a separate build with clang and GLANCE_FUZZ=ON (see
# docs/RELIABILITY.md). The library is built with ASan + UBSan and coverage instrumentation.
foreach(h fuzz_image fuzz_obj fuzz_gltf fuzz_cli_values fuzz_encode fuzz_render_options)
  add_executable(${h} ${h}.cpp)
  target_link_libraries(${h} PRIVATE glance)
  target_compile_options(${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
endforeach()
# The render path goes through the CLI's own parse_render_args and place_camera (internal to the
# library: src/cli/commands.h, which includes CLI11 and fmt).
target_include_directories(fuzz_render_options PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_render_options PRIVATE CLI11::CLI11 fmt::fmt)
