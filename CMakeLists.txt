cmake_minimum_required(VERSION 3.25)
project(glance VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Fresnel-modulated environment reflections (after Olano 2010)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GLANCE_WERROR "Treat compiler warnings as errors" OFF)
option(GLANCE_BUILD_TESTS "Build the test suite" ON)
option(GLANCE_BUILD_BENCH "Build the benchmarks" ON)
option(GLANCE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GLANCE_FUZZ "Build the libFuzzer harnesses (clang; implies ASan + UBSan)" OFF)
option(GLANCE_PYTHON "Build the Python module (python/, docs/PYTHON.md) when pybind11 and Python 3 are found" ON)
# libglance and libglance_gl: shared (the default, and the Debian package) or static archives
# (-DBUILD_SHARED_LIBS=OFF; glanceConfig.cmake and glance.pc then name their dependencies).
option(BUILD_SHARED_LIBS "Build libglance and libglance_gl as shared libraries" ON)

include(GNUInstallDirs)

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # glTF: glance checks the JSON before tinygltf reads it; the batch manifest
find_package(tomlplusplus 3 REQUIRED)  # batch job files (Debian 12's libtomlplusplus-dev: a shared library, not header-only)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate) # PNG output (src/image/png_writer.cpp)

set(GLANCE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
# glance never reads errno or floating-point exception flags; without these promises the
# compiler will not vectorise sqrt or if-convert selects (include/glance/fresnel/fresnel.h, glance/fresnel/simd.h).
add_compile_options(-fno-math-errno -fno-trapping-math)
# One rounding per operation everywhere (no fused multiply-add on FMA targets), so every build
# computes the same bits on every target: the scalar and SIMD forms agree, and so do two machines.
add_compile_options(-ffp-contract=off)
if(GLANCE_WERROR)
  list(APPEND GLANCE_WARNINGS -Werror)
endif()
if(GLANCE_SANITIZE OR GLANCE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GLANCE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(GLANCE_BUILD_TESTS OFF)
  set(GLANCE_BUILD_BENCH OFF)
endif()

# The library's sources, compiled once (position-independent, symbols hidden unless GLANCE_API):
# linked into libglance.so, and into glance_internal, a static copy for the tests and
# benchmarks that reach the modules' internals (src/<module>/*.h).
add_library(glance_objects OBJECT
  src/io/file_access.cpp
  src/io/printable.cpp
  src/io/sha256.cpp
  src/fresnel/fresnel_model.cpp
  src/fresnel/materials.cpp
  src/image/image.cpp
  src/image/radiance_hdr.cpp
  src/image/pfm.cpp
  src/image/ldr.cpp
  src/image/png_writer.cpp
  src/image/exr.cpp
  src/image/tonemap.cpp
  src/image/atomic_file.cpp
  src/env/envmap.cpp
  src/env/light.cpp
  src/env/sh.cpp
  src/env/default_env.cpp
  src/scene/mesh.cpp
  src/scene/obj.cpp
  src/scene/obj_parser.cpp
  src/scene/obj_pieces.cpp
  src/scene/obj_build.cpp
  src/scene/polygon.cpp
  src/scene/mtl.cpp
  src/scene/texture.cpp
  src/scene/gltf.cpp
  src/scene/builtin.cpp
  src/scene/camera.cpp
  src/render/embree_scene.cpp
  src/render/sampling.cpp
  src/render/settings.cpp
  src/render/plan.cpp
  src/render/film.cpp
  src/render/integrator.cpp
  src/render/surface.cpp
  src/render/note_panels.cpp
  src/options/values.cpp
  src/options/render_options.cpp
  src/options/camera_choice.cpp
  src/options/fresnel_request.cpp
  src/plot/canvas.cpp
  src/batch/job_file.cpp
  src/batch/items.cpp
  src/batch/cameras.cpp
  src/batch/manifest.cpp
  src/version/version.cpp
)
# glance/core/version.h, generated: the headers' version, installed with them.
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/glance/core/version.h @ONLY)
set_target_properties(glance_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The library's calls to its own exported functions may be inlined: GCC otherwise keeps each call
# through the PLT in case another library interposes the symbol (clang already assumes not).
target_compile_options(glance_objects PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
target_include_directories(glance_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(glance_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src) # "io/checked.h"
target_compile_definitions(glance_objects PUBLIC GLM_FORCE_XYZW_ONLY)
target_compile_options(glance_objects PRIVATE ${GLANCE_WARNINGS})
set(GLANCE_PRIVATE_DEPS embree TBB::tbb OpenEXR::OpenEXR OpenEXR::OpenEXRCore PkgConfig::PNG PkgConfig::TURBOJPEG PkgConfig::DEFLATE fmt::fmt
    nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_link_libraries(glance_objects PUBLIC glm::glm PRIVATE ${GLANCE_PRIVATE_DEPS})
if(GLANCE_FUZZ)
  # Instrumented copies of the header-only parsers instead of Debian's shared builds.
  target_sources(glance_objects PRIVATE fuzz/third_party_impl.cpp fuzz/third_party_gltf.cpp)
  target_include_directories(glance_objects PRIVATE ${STB_INCLUDE_DIRS})
else()
  target_link_libraries(glance_objects PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
  list(APPEND GLANCE_PRIVATE_DEPS TinyGLTF::TinyGLTF PkgConfig::STB)
endif()

add_library(glance $<TARGET_OBJECTS:glance_objects>) # shared or static: BUILD_SHARED_LIBS
add_library(glance::glance ALIAS glance)
set_target_properties(glance PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(glance PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Consumers get C++20 (glance's headers use std::span and concepts) and no GLM configuration:
# GLM_FORCE_XYZW_ONLY, which glance's own sources use, leaves glm::vec3's layout as it is.
target_compile_features(glance PUBLIC cxx_std_20)
target_link_libraries(glance PUBLIC glm::glm PRIVATE ${GLANCE_PRIVATE_DEPS})
if(BUILD_SHARED_LIBS)
  target_link_options(glance PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/libglance.map")
  set_target_properties(glance PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/libglance.map)
endif()

add_library(glance_internal STATIC $<TARGET_OBJECTS:glance_objects>)
target_include_directories(glance_internal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(glance_internal PUBLIC GLM_FORCE_XYZW_ONLY GLANCE_STATIC)
target_link_libraries(glance_internal PUBLIC glm::glm ${GLANCE_PRIVATE_DEPS})

# The command-line front end: the option grammar, the flag names, the commands. Not part of
# libglance, which speaks no CLI.
add_library(glance_cli STATIC
  src/cli/parse.cpp
  src/cli/flags.cpp
  src/cli/cli.cpp
  src/cli/options.cpp
  src/cli/inputs.cpp
  src/cli/render.cpp
  src/cli/compare.cpp
  src/cli/info.cpp
  src/cli/fresnel_command.cpp
  src/cli/plot_command.cpp
  src/cli/view_command.cpp
  src/cli/batch.cpp
  src/cli/batch_run.cpp
)
target_include_directories(glance_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(glance_cli PRIVATE ${GLANCE_WARNINGS})
target_link_libraries(glance_cli PUBLIC glance CLI11::CLI11 fmt::fmt PRIVATE TBB::tbb) # TBB: the inputs load side by side

add_executable(glance_program app/main.cpp app/huge_pages.cpp)
set_target_properties(glance_program PROPERTIES OUTPUT_NAME glance)
# Installed anywhere but a system prefix, the program finds its libraries beside it; in /usr
# (the Debian package) the dynamic linker does, and Debian policy wants no RUNPATH there.
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set_target_properties(glance_program PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
target_compile_options(glance_program PRIVATE ${GLANCE_WARNINGS})
target_link_libraries(glance_program PRIVATE glance_cli)

# The OpenGL backend (include/glance/gl/gl.h, docs/GL.md): OpenGL 3.3 core through libepoxy,
# headless through EGL, with the files of shaders/ (the take-away GLSL) and shaders/gl/ (the
# backend's stages) built in (src/gl/embed_shaders.cmake).
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# The GLSL headers of the ids and array sizes shared with the C++ (FRESNEL_MODEL_*, TONE_MAP_*,
# AOV_*, ...), printed at build time from the C++'s enums by a host program: no number is
# written on both sides. A cross build runs it through CMAKE_CROSSCOMPILING_EMULATOR.
add_executable(glance_glsl_constants src/gl/glsl_constants.cpp)
target_include_directories(glance_glsl_constants PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(glance_glsl_constants PRIVATE ${GLANCE_WARNINGS})
target_link_libraries(glance_glsl_constants PRIVATE glance) # fresnel_models(): the registry's names
set(GLANCE_GLSL_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/shaders)
add_custom_command(OUTPUT ${GLANCE_GLSL_GENERATED}/constants.glsl ${GLANCE_GLSL_GENERATED}/gl/constants.glsl
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GLANCE_GLSL_GENERATED}/gl
  COMMAND glance_glsl_constants library > ${GLANCE_GLSL_GENERATED}/constants.glsl
  COMMAND glance_glsl_constants backend > ${GLANCE_GLSL_GENERATED}/gl/constants.glsl
  DEPENDS glance_glsl_constants
  COMMENT "Printing the GLSL constants from the C++" VERBATIM)
set(GLANCE_GL_SHADERS version_330.glsl constants.glsl fresnel.glsl envmap.glsl shading.glsl tonemap.glsl
    gl/constants.glsl gl/render.glsl gl/render_mesh.vert gl/render_mesh.frag gl/render_sphere.frag
    gl/render_background.frag gl/render_fullscreen.vert gl/render_shade.frag gl/shadow_depth.frag
    gl/shadow_sphere.frag gl/present.frag)
set(GLANCE_GL_SHADER_PATHS "")
foreach(f IN LISTS GLANCE_GL_SHADERS)
  if(f MATCHES "constants\\.glsl$")
    list(APPEND GLANCE_GL_SHADER_PATHS ${GLANCE_GLSL_GENERATED}/${f})
  else()
    list(APPEND GLANCE_GL_SHADER_PATHS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${f})
  endif()
endforeach()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gl/embedded_shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders -DGENERATED_DIR=${GLANCE_GLSL_GENERATED}
    -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/gl/embedded_shaders.cpp "-DFILES=${GLANCE_GL_SHADERS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/src/gl/embed_shaders.cmake
  DEPENDS ${GLANCE_GL_SHADER_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/src/gl/embed_shaders.cmake
  COMMENT "Embedding shaders/ in glance_gl" VERBATIM)
# Compiled once, as libglance's objects are: libglance_gl.so, and glance_gl_internal, a static
# copy for the tests that reach its internals (src/gl/context.h).
add_library(glance_gl_objects OBJECT src/gl/context.cpp src/gl/objects.cpp src/gl/allocation.cpp src/gl/camera.cpp
  src/gl/scene.cpp src/gl/targets.cpp src/gl/programs.cpp src/gl/uniform_blocks.cpp src/gl/passes.cpp
  src/gl/renderer.cpp src/gl/render_gl.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/gl/embedded_shaders.cpp)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/gl/embedded_shaders.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-overlength-strings) # the shader files, one literal each
set_target_properties(glance_gl_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(glance_gl_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/src) # "gl/shaders.h"
target_compile_definitions(glance_gl_objects PRIVATE GLM_FORCE_XYZW_ONLY)
target_compile_options(glance_gl_objects PRIVATE ${GLANCE_WARNINGS})
target_link_libraries(glance_gl_objects PRIVATE glm::glm PkgConfig::EPOXY)
add_library(glance_gl $<TARGET_OBJECTS:glance_gl_objects>) # shared or static: BUILD_SHARED_LIBS
add_library(glance::glance_gl ALIAS glance_gl)
set_target_properties(glance_gl PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set_target_properties(glance_gl PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()
target_include_directories(glance_gl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(glance_gl PUBLIC glance PRIVATE PkgConfig::EPOXY)
if(BUILD_SHARED_LIBS)
  target_link_options(glance_gl PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/libglance.map")
endif()
add_library(glance_gl_internal STATIC $<TARGET_OBJECTS:glance_gl_objects>)
target_include_directories(glance_gl_internal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(glance_gl_internal PUBLIC glance_internal PkgConfig::EPOXY)
target_link_libraries(glance_cli PUBLIC glance_gl) # glance render --backend gl

# The viewer (src/view, docs/VIEWER.md): a GLFW 3.3 window drawn by GlRenderer, with Dear ImGui
# (Debian's libimgui-dev: the library, and its GLFW and OpenGL 3 backends as sources in the
# package's examples, compiled here with libepoxy as the GL loader).
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
find_file(IMGUI_IMPL_GLFW imgui_impl_glfw.cpp PATHS ${IMGUI_BACKENDS} NO_DEFAULT_PATH REQUIRED)
find_file(IMGUI_IMPL_OPENGL3 imgui_impl_opengl3.cpp PATHS ${IMGUI_BACKENDS} NO_DEFAULT_PATH REQUIRED)
set(GLANCE_VIEW_SOURCES src/view/orbit.cpp src/view/state.cpp src/view/panel.cpp src/view/script.cpp src/view/app.cpp)
add_library(glance_view STATIC ${GLANCE_VIEW_SOURCES} ${IMGUI_IMPL_GLFW} ${IMGUI_IMPL_OPENGL3})
set_source_files_properties(${IMGUI_IMPL_GLFW} ${IMGUI_IMPL_OPENGL3} PROPERTIES COMPILE_OPTIONS "-w") # not glance's code
set_source_files_properties(${IMGUI_IMPL_OPENGL3} PROPERTIES COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-w;-include;epoxy/gl.h")
target_include_directories(glance_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src PRIVATE ${IMGUI_INCLUDEDIR}/backends)
set_source_files_properties(${GLANCE_VIEW_SOURCES} PROPERTIES COMPILE_OPTIONS "${GLANCE_WARNINGS}")
target_link_libraries(glance_view PUBLIC glance glance_gl PRIVATE glfw PkgConfig::IMGUI PkgConfig::EPOXY fmt::fmt)
target_link_libraries(glance_cli PUBLIC glance_view) # glance view
install(TARGETS glance_gl EXPORT glanceTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# --- install: library, headers, CMake package, program ---------------------------------
install(TARGETS glance EXPORT glanceTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS glance_program RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# glance(1), from the program's own help (packaging/make-manpage.sh, Debian's help2man), and the
# bash completion (packaging/glance.bash-completion).
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/glance.1
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/make-manpage.sh $<TARGET_FILE:glance_program> ${CMAKE_CURRENT_BINARY_DIR}/glance.1
    DEPENDS glance_program ${CMAKE_CURRENT_SOURCE_DIR}/packaging/make-manpage.sh
    COMMENT "Writing the man page glance(1)" VERBATIM)
  add_custom_target(glance_man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/glance.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glance.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no man page (tools/install-deps.sh installs it)")
endif()
install(FILES packaging/glance.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME glance)
install(DIRECTORY include/glance DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/glance/core/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glance/core)
# The GLSL mirror (docs/GLSL.md) with its generated constants.glsl; not the backend's stages (shaders/gl/).
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/glance/shaders PATTERN gl EXCLUDE)
install(FILES ${GLANCE_GLSL_GENERATED}/constants.glsl DESTINATION ${CMAKE_INSTALL_DATADIR}/glance/shaders)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# pkg-config: glance.pc beside the libraries (cmake/glance.pc.in), paths relative to itself.
file(RELATIVE_PATH GLANCE_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
# A static libglance.a needs its dependencies on the consumer's link line (pkg-config --static,
# and find_dependency in glanceConfig.cmake); a shared one hides them.
if(BUILD_SHARED_LIBS)
  set(GLANCE_PC_REQUIRES_PRIVATE "")
  set(GLANCE_PC_LIBS_PRIVATE "")
  set(GLANCE_STATIC_DEPENDENCIES "")
else()
  set(GLANCE_PC_REQUIRES_PRIVATE "Requires.private: tbb OpenEXR libpng libturbojpeg libdeflate fmt stb tinygltf tomlplusplus")
  set(GLANCE_PC_LIBS_PRIVATE "Libs.private: -lembree3")
  set(GLANCE_STATIC_DEPENDENCIES [=[
find_dependency(embree 3)
find_dependency(TBB)
find_dependency(OpenEXR 3)
find_dependency(TinyGLTF)
find_dependency(fmt)
find_dependency(nlohmann_json 3)
find_dependency(tomlplusplus 3)
find_dependency(PkgConfig)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)]=])
endif()
configure_file(cmake/glance.pc.in ${CMAKE_CURRENT_BINARY_DIR}/glance.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glance.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(EXPORT glanceTargets NAMESPACE glance:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glance)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/glanceConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/glanceConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glance)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glanceConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glanceConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/glanceConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glance)

# --- the Debian package: `cmake -S . -B build -DCMAKE_INSTALL_PREFIX=/usr && cmake --build build
# && (cd build && cpack -G DEB)` (README, "Debian package"); dependencies by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME glance)
set(CPACK_PACKAGE_VENDOR "glance")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Fresnel-modulated environment reflections (after Olano 2010): renderer, viewer, library, shaders")
set(CPACK_PACKAGE_DESCRIPTION "glance renders a model under an HDR environment map with Olano's Fresnel environment trick\n(Blinn-Phong blended with a mirror reflection by the Fresnel reflectance) on the CPU (Embree)\nor with OpenGL, shows it live in a window (glance view), and ships the library, its headers,\nCMake and pkg-config files, and the GLSL shaders.")
set(CPACK_PACKAGE_CONTACT "glance developers")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libglm-dev") # glm is header-only: what glance's headers include
# OpenGL is loaded at run time (libepoxy dlopens libEGL and libGL), so shlibdeps cannot see it.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl1, libgl1, libegl-mesa0, libgl1-mesa-dri, python3, python3-numpy") # GL; import glance
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
include(CPack)

if(GLANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLANCE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GLANCE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(GLANCE_PYTHON AND NOT GLANCE_FUZZ)
  add_subdirectory(python)
endif()
