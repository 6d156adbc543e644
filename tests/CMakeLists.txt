find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)
include(GoogleTest)

# Real maps and meshes live in ../shared/data beside the clone; tests that use them have
# "SharedData" in their name and skip themselves when it is absent.
get_filename_component(GLANCE_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# glance_test(NAME [LINK library] sources...): links libglance unless another library is named
# (glance_cli for the front end, glance_internal for a module's internals).
function(glance_test name)
  cmake_parse_arguments(T "" "LINK" "" ${ARGN})
  if(NOT T_LINK)
    set(T_LINK glance)
  endif()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LINK} GTest::gtest_main nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${GLANCE_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    GLANCE_SHARED_DATA="${GLANCE_SHARED_DATA}"
    GLANCE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    GLANCE_EXE="$<TARGET_FILE:glance_program>")
  add_dependencies(${name} glance_program)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

glance_test(test_io io/test_file_access.cpp)
glance_test(test_fresnel fresnel/test_fresnel.cpp fresnel/test_fresnel_range.cpp fresnel/test_fresnel_model.cpp fresnel/test_fresnel_registry.cpp
  fresnel/test_simd.cpp)
glance_test(test_background_kinds options/test_background_kinds.cpp) # glance/render/render.h's kBackgroundKinds, parse_background
glance_test(test_image LINK glance_internal image/test_image.cpp image/test_exr_metadata.cpp image/test_finite_image.cpp image/test_writer.cpp image/test_allocation.cpp
  image/test_png_writer.cpp image/test_tone_map_table.cpp)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
target_link_libraries(test_image PRIVATE PkgConfig::ZLIB) # an independent CRC-32 for the PNG writer's chunks
glance_test(test_env env/test_env.cpp env/test_env_finite.cpp)
target_link_libraries(test_env PRIVATE TBB::tbb) # one-thread arenas: the analysis is the same on any number
glance_test(test_scene scene/test_scene.cpp scene/test_obj.cpp scene/test_gltf.cpp scene/test_obj_materials.cpp
  scene/test_gltf_materials.cpp scene/test_builtin_models.cpp)
target_link_libraries(test_scene PRIVATE PkgConfig::ZLIB) # PNG files of known bytes (scene/texture_support.h)
glance_test(test_texture_budget LINK glance_internal scene/test_texture_budget.cpp) # texture.h is internal
glance_test(test_obj_pieces LINK glance_internal scene/test_obj_pieces.cpp) # obj.h is internal
target_link_libraries(test_texture_budget PRIVATE PkgConfig::ZLIB)
glance_test(test_render render/test_render.cpp render/test_analytic_sphere.cpp render/test_polarizer.cpp
            render/test_layers.cpp)
glance_test(test_surface render/test_surface_materials.cpp)
# The options table (glance/options/options.h): defaults, ranges and fields against the library's checks.
glance_test(test_options options/test_options.cpp)
glance_test(test_cli LINK glance_cli cli/test_parse.cpp cli/test_bad_input.cpp cli/test_interrupt.cpp
  cli/test_fresnel_command.cpp cli/test_compare_plot.cpp cli/test_finite.cpp cli/test_aov.cpp cli/test_camera_choice.cpp
  cli/test_named_inputs.cpp cli/test_batch.cpp)
target_link_libraries(test_cli PRIVATE PkgConfig::ZLIB) # PNG files of known bytes (scene/texture_support.h)
glance_test(test_materials fresnel/test_materials.cpp)
# glance batch's library half (glance/batch/, glance/io/sha256.h): the job file, its items, the manifest.
glance_test(test_batch batch/test_sha256.cpp batch/test_job.cpp batch/test_manifest.cpp)
glance_test(test_version version/test_version.cpp)
glance_test(test_plot LINK glance_internal plot/test_canvas.cpp)
target_link_libraries(test_plot PRIVATE PkgConfig::STB) # stb_easy_font, the reference count

# Installs into a scratch prefix and builds a small program against find_package(glance).
add_test(NAME install.consumer_builds_against_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    "-DCONSUMER_FLAGS=$<$<BOOL:${GLANCE_SANITIZE}>:-fsanitize=address,undefined>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES TIMEOUT 300)

# docs/RELIABILITY.md's results section is generated from these binaries; this fails when it is
# stale or when the document cites a test that does not exist.
add_test(NAME docs.reliability_results_are_current
  COMMAND ${PROJECT_SOURCE_DIR}/tools/reliability-results.sh ${PROJECT_BINARY_DIR} --check)
# Every sh and python block of README.md and docs/*.md runs (tools/run-doc-blocks.py), or says on
# the line before it why it cannot run here; blocks that use ../shared/data in their own test.
find_program(GLANCE_DOCS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH) # Debian's, with numpy, as the module's
# Not under the sanitizers: the python blocks would load an instrumented module into an
# uninstrumented Python (python.pytest does that with its own preload).
foreach(shared "" "_SharedData")
  if(GLANCE_SANITIZE)
    break()
  endif()
  add_test(NAME docs.commands_run${shared}
    COMMAND ${GLANCE_DOCS_PYTHON} ${PROJECT_SOURCE_DIR}/tools/run-doc-blocks.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            $<$<BOOL:${shared}>:--shared>)
  set_tests_properties(docs.commands_run${shared} PROPERTIES TIMEOUT 900)
endforeach()
target_link_libraries(test_render PRIVATE TBB::tbb) # this_task_arena, to see the render's arena

# libglance exports its API only: no standard-library instances, no CLI (cmake/libglance.map).
add_test(NAME install.library_exports_only_the_api COMMAND ${PROJECT_SOURCE_DIR}/tools/check-exports.sh $<TARGET_FILE:glance>)
# No library message names a command-line flag: the library names fields (docs/OPTIONS.md).
add_test(NAME install.library_messages_name_no_flags COMMAND ${PROJECT_SOURCE_DIR}/tools/check-library-words.sh ${PROJECT_SOURCE_DIR})
add_test(NAME install.gl_library_exports_only_the_api
  COMMAND ${PROJECT_SOURCE_DIR}/tools/check-exports.sh $<TARGET_FILE:glance_gl> "glance::render_gl(")
add_subdirectory(gl)

# glance view (src/view, docs/VIEWER.md): the orbit camera's arithmetic, and the window under a
# private Xvfb against the headless render.
glance_test(test_view LINK glance_view view/test_orbit.cpp view/test_view.cpp)
# The view's state (keys, drags, drops, framing, passes) without a window or OpenGL: no Xvfb.
glance_test(test_view_state LINK glance_view view/test_view_state.cpp)

# The man page (packaging/make-manpage.sh) documents every command, and renders; the bash
# completion completes commands, options and values against the built program.
add_test(NAME packaging.man_page_documents_every_command
  COMMAND bash -c "test -s glance.1 && for c in render compare view fresnel plot info batch; do grep -q \"^.SS glance $c\" glance.1 || { echo \"no section for $c\"; exit 1; }; done && man -l -Tutf8 glance.1 | grep -q -- --screenshot"
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
add_test(NAME packaging.bash_completion_completes_commands_options_and_values
  COMMAND ${PROJECT_SOURCE_DIR}/packaging/check-completion.sh $<TARGET_FILE:glance_program>)
