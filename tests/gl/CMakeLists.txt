# The GLSL shaders of shaders/ and shaders/gl/ (docs/GLSL.md, docs/GL.md): added from tests/CMakeLists.txt, whose
# glance_test() this uses.

# a. glslangValidator on every shader file, concatenated as docs/GLSL.md says, as GLSL 3.30 core
#    and as GLSL ES 3.00 (Debian: glslang-tools).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_test(NAME gl.shaders_pass_glslang_validator
  COMMAND ${CMAKE_COMMAND}
    -DVALIDATOR=${GLSLANG_VALIDATOR}
    -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DGENERATED_DIR=${GLANCE_GLSL_GENERATED}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/glslang
    -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_shaders.cmake)

# b. The shaders evaluated by OpenGL 3.3 core in a headless EGL context (libepoxy for EGL and GL;
#    Mesa's llvmpipe where there is no GPU) against the C++ they mirror. Without a context a test
#    skips, or fails where the environment variable CI is set.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
glance_test(test_gl LINK glance_gl_internal gl_harness.cpp test_glsl_fresnel.cpp test_glsl_shading.cpp
  test_glsl_tonemap.cpp test_glsl_frame_block.cpp)
target_compile_definitions(test_gl PRIVATE GLANCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  GLANCE_GENERATED_SHADER_DIR="${GLANCE_GLSL_GENERATED}")

# c. The OpenGL backend (glance_gl, docs/GL.md) against the CPU's render, and through the CLI.
glance_test(test_gl_render LINK glance_gl test_gl_render.cpp)

# d. GlRenderer's strong guarantee: refused scenes, maps and films leave the picture as it was
#    (byte for byte), and a property test over random sequences of good and bad calls. Linked to
#    the internal copy for the headless context of gl_harness.h.
glance_test(test_gl_renderer LINK glance_gl_internal gl_harness.cpp test_gl_renderer.cpp)
target_compile_definitions(test_gl_renderer PRIVATE GLANCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  GLANCE_GENERATED_SHADER_DIR="${GLANCE_GLSL_GENERATED}")
