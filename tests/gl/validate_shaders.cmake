# Runs glslangValidator on every file of shaders/ and shaders/gl/, concatenated as docs/GLSL.md
# and docs/GL.md say, once after version_330.glsl (GLSL 3.30 core) and once after
# version_300es.glsl (GLSL ES 3.00, WebGL2). constants.glsl and gl/constants.glsl are the build's
# (GENERATED_DIR). The library files have no main(), so each is checked followed by an empty
# one, as a vertex and as a fragment shader. Fails on any error, on a shader file no unit below
# covers, and on a byte outside ASCII (GLSL 3.30's source character set; WebGL is as strict).
#   cmake -DVALIDATOR=glslangValidator -DSHADER_DIR=shaders -DGENERATED_DIR=build/shaders -DWORK_DIR=scratch -P validate_shaders.cmake

cmake_minimum_required(VERSION 3.25)

# name | stages | files, in concatenation order ("main" is the empty main()); commas inside a field
set(library constants.glsl,fresnel.glsl,envmap.glsl,shading.glsl)
set(surface ${library},gl/constants.glsl,gl/render.glsl)
set(units
  "fresnel|vert,frag|constants.glsl,fresnel.glsl,main"
  "envmap|vert,frag|constants.glsl,envmap.glsl,main"
  "shading|vert,frag|${library},main"
  "example|frag|${library},example.frag"
  "example|vert|example.vert"
  "tonemap|vert,frag|constants.glsl,tonemap.glsl,main"
  "render_mesh|frag|gl/render_mesh.frag"
  "render_sphere|frag|${surface},gl/render_sphere.frag"
  "render_background|frag|${surface},gl/render_background.frag"
  "shadow_sphere|frag|${surface},gl/shadow_sphere.frag"
  "render_mesh|vert|gl/render_mesh.vert"
  "render_fullscreen|vert|gl/render_fullscreen.vert"
  "render_shade|frag|${surface},gl/render_shade.frag"
  "shadow_depth|frag|gl/shadow_depth.frag"
  "present|frag|constants.glsl,tonemap.glsl,gl/present.frag")
set(versions version_330.glsl version_300es.glsl)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(failed "")
set(covered ${versions})

file(GLOB shader_files LIST_DIRECTORIES false RELATIVE "${SHADER_DIR}" "${SHADER_DIR}/*" "${SHADER_DIR}/gl/*")
file(GLOB generated_files LIST_DIRECTORIES false RELATIVE "${GENERATED_DIR}" "${GENERATED_DIR}/*" "${GENERATED_DIR}/gl/*")
if(NOT "constants.glsl" IN_LIST generated_files OR NOT "gl/constants.glsl" IN_LIST generated_files)
  message(FATAL_ERROR "no constants.glsl or gl/constants.glsl in ${GENERATED_DIR}: build glance_gl first")
endif()
# A file is read from the source tree, else from the build's.
function(shader_path name out)
  if(EXISTS "${SHADER_DIR}/${name}")
    set(${out} "${SHADER_DIR}/${name}" PARENT_SCOPE)
  else()
    set(${out} "${GENERATED_DIR}/${name}" PARENT_SCOPE)
  endif()
endfunction()
list(APPEND shader_files ${generated_files})
foreach(f IN LISTS shader_files)
  shader_path("${f}" path)
  file(READ "${path}" bytes HEX)
  if(bytes MATCHES "^(..)*[89a-f].")
    list(APPEND failed "${f}: a byte outside ASCII")
  endif()
endforeach()

foreach(unit IN LISTS units)
  string(REPLACE "|" ";" fields "${unit}")
  list(GET fields 0 name)
  list(GET fields 1 stages)
  list(GET fields 2 files)
  string(REPLACE "," ";" stages "${stages}")
  string(REPLACE "," ";" files "${files}")
  foreach(version IN LISTS versions)
    string(REGEX REPLACE "^version_(.*)\\.glsl$" "\\1" tag "${version}")
    file(READ "${SHADER_DIR}/${version}" text)
    foreach(f IN LISTS files)
      if(f STREQUAL "main")
        string(APPEND text "void main() {}\n")
      else()
        list(APPEND covered "${f}")
        shader_path("${f}" path)
        file(READ "${path}" body)
        string(APPEND text "${body}")
      endif()
    endforeach()
    foreach(stage IN LISTS stages)
      set(path "${WORK_DIR}/${name}_${tag}.${stage}")
      file(WRITE "${path}" "${text}")
      execute_process(COMMAND "${VALIDATOR}" "${path}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        list(APPEND failed "${name}_${tag}.${stage}")
        message("${path}:\n${out}${err}")
      else()
        message(STATUS "ok  ${name}_${tag}.${stage}")
      endif()
    endforeach()
  endforeach()
endforeach()

foreach(f IN LISTS shader_files)
  if(NOT f IN_LIST covered)
    list(APPEND failed "${f}: in no unit of tests/gl/validate_shaders.cmake")
  endif()
endforeach()

if(failed)
  list(JOIN failed "\n  " list)
  message(FATAL_ERROR "shaders failed validation:\n  ${list}")
endif()
