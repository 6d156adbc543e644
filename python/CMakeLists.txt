# The Python module (docs/PYTHON.md): pybind11 from Debian, built for Debian's own interpreter,
# /usr/bin/python3, whatever else comes first on PATH, unless -DPython_EXECUTABLE=... names one.
# In the build tree the package is build/python/glance (PYTHONPATH=build/python).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(WARNING "pybind11 or the Python development files not found: no Python module (tools/install-deps.sh installs them)")
  return()
endif()

set(GLANCE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/glance)
pybind11_add_module(glance_python MODULE NO_EXTRAS src/module.cpp) # no LTO: it serialises the link
set_target_properties(glance_python PROPERTIES OUTPUT_NAME _glance LIBRARY_OUTPUT_DIRECTORY ${GLANCE_PYTHON_DIR})
target_compile_options(glance_python PRIVATE ${GLANCE_WARNINGS})
# The library and its OpenGL backend only: the options table is libglance's (glance/options/options.h), so
# the module links neither the program's front end (CLI11) nor the viewer (GLFW, ImGui).
target_link_libraries(glance_python PRIVATE glance glance_gl)
foreach(f __init__.py fresnel.py __init__.pyi fresnel.pyi py.typed)
  configure_file(glance/${f} ${GLANCE_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# Installed into the prefix's site-packages: Debian's dist-packages under /usr, the usual
# lib/pythonX.Y/site-packages elsewhere; the module finds libglance through its RUNPATH.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(GLANCE_PYTHON_INSTALL lib/python3/dist-packages/glance)
else()
  set(GLANCE_PYTHON_INSTALL lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages/glance)
  file(RELATIVE_PATH to_lib /prefix/${GLANCE_PYTHON_INSTALL} /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(glance_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_lib}")
endif()
set(GLANCE_PYTHON_INSTALL ${GLANCE_PYTHON_INSTALL} PARENT_SCOPE)
install(TARGETS glance_python LIBRARY DESTINATION ${GLANCE_PYTHON_INSTALL})
install(FILES glance/__init__.py glance/fresnel.py glance/__init__.pyi glance/fresnel.pyi glance/py.typed
        DESTINATION ${GLANCE_PYTHON_INSTALL})

if(GLANCE_BUILD_TESTS)
  set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "GLANCE=$<TARGET_FILE:glance_program>" "PYTHONDONTWRITEBYTECODE=1" "PYTHON=${Python_EXECUTABLE}")
  if(GLANCE_SANITIZE)
    # Python itself is not instrumented: the sanitizer runtimes are loaded first, and leaks
    # (Python's own, at exit) are not reported.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND env "LD_PRELOAD=${asan}:${ubsan}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  # The module links the library only (ldd, nm -D): no CLI11, glance_cli, GLFW or ImGui.
  add_test(NAME python.module_links_the_library_only
    COMMAND ${PROJECT_SOURCE_DIR}/tools/check-library-words.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:glance_python>)
  add_test(NAME python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${env}" TIMEOUT 600)
  # examples/fresnel.ipynb executed as CI executes it (Debian's jupyter-nbconvert, its python3
  # kernel); its figures go to a scratch folder. Not under the sanitizers: the kernel is a Python
  # of its own.
  find_program(JUPYTER jupyter PATHS /usr/bin NO_DEFAULT_PATH) # Debian's, beside /usr/bin/python3
  find_program(JUPYTER jupyter)
  if(JUPYTER AND NOT GLANCE_SANITIZE)
    add_test(NAME python.notebook_runs
      COMMAND ${JUPYTER} nbconvert --to notebook --execute --ExecutePreprocessor.timeout=300
              --output-dir ${PROJECT_BINARY_DIR}/notebook --output fresnel.ipynb ${PROJECT_SOURCE_DIR}/examples/fresnel.ipynb)
    set_tests_properties(python.notebook_runs PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GLANCE_FIGURES=${PROJECT_BINARY_DIR}/notebook/figures;MPLBACKEND=Agg")
  elseif(NOT JUPYTER)
    message(WARNING "jupyter not found: examples/fresnel.ipynb is not run by ctest (tools/install-deps.sh installs jupyter-nbconvert)")
  endif()
endif()
