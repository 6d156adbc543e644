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
# The command line's value parsers, some of them the CLI's own (split_model_list: src/cli/); the
# render path goes through the library's options table (glance/options/options.h) and needs no CLI.
target_link_libraries(fuzz_cli_values PRIVATE glance_cli)
