#!/usr/bin/env bash
# Two promises of the library's seam (docs/OPTIONS.md), checked on the tree and the build:
#   1. no message of libglance or libglance_gl names a command-line flag: the library names
#      fields, and each front end spells them ("--ior", "ior="); a string literal with "--x" in
#      src/<library module>/ is refused;
#   2. the Python module links the library and its OpenGL backend only: neither the program's
#      front end (CLI11, glance::cli) nor the viewer (GLFW, Dear ImGui), by ldd and by nm -D.
#
#   tools/check-library-words.sh SOURCE_DIR [PYTHON_MODULE]
set -euo pipefail
src=$1 module=${2:-}
status=0
modules=(io fresnel image env scene render options plot gl version batch)
if found=$(cd "$src/src" && grep -rnP '"(?:[^"\\]|\\.)*--[a-z]' "${modules[@]}"); then
  echo "check-library-words: a library message names a flag (name the field instead):" >&2
  echo "$found" >&2
  status=1
fi
if [ -n "$module" ]; then
  if found=$(ldd "$module" | grep -iE 'glfw|imgui|glance_cli|glance_view'); then
    echo "check-library-words: $module links the front end or the viewer: $found" >&2
    status=1
  fi
  if found=$(nm -DC "$module" | grep -E 'CLI::|glance::cli::|glance::view::|glfw[A-Z]|ImGui' | head -5); then
    echo "check-library-words: $module holds the front end's or the viewer's symbols:" >&2
    echo "$found" >&2
    status=1
  fi
fi
exit $status
