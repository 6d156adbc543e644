# libFuzzer harnesses: configure a separate build with clang and GLANCE_FUZZ=ON (see
# docs/RELIABILITY.md). The library is built with ASan + UBSan and coverage instrumentation.
foreach(h fuzz_image fuzz_obj fuzz_gltf fuzz_cli_values fuzz_encode fuzz_render_options fuzz_texture)
  add_executable(${h} ${h}.cpp)
  if(h STREQUAL fuzz_obj OR h STREQUAL fuzz_texture) # internals of the scene module: the parse in pieces, the texture budget
    target_link_libraries(${h} PRIVATE glance_internal)
  else()
    target_link_libraries(${h} PRIVATE glance)
  endif()
  target_compile_options(${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
endforeach()
# The option values and the render path go through the CLI's own parsers, parse_render_args and
# place_camera (the glance_cli library: src/cli/).
target_link_libraries(fuzz_cli_values PRIVATE glance_cli)
target_link_libraries(fuzz_render_options PRIVATE glance_cli)
