#!/usr/bin/env bash
# Writes the man page glance(1) from the program's own help (help2man, Debian's help2man): the
# top-level --help and --version, then one section per command with that command's --help, so the
# page cannot drift from the options.
#
#   tools/make-manpage.sh GLANCE_EXE OUTPUT.1
set -euo pipefail
exe=$1 out=$2
extra=$(mktemp)
trap 'rm -f "$extra"' EXIT
{
  echo "[COMMANDS]"
  for cmd in render compare view fresnel plot info batch; do
    echo ".SS glance $cmd"
    echo ".nf"
    # roff: a leading dot or quote would be a request, and backslashes escapes.
    "$exe" "$cmd" --help | sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"
    echo ".fi"
  done
  echo "[FILES]"
  echo "share/glance/shaders: the GLSL shaders (docs/GLSL.md)."
  echo "[SEE ALSO]"
  echo "The README and docs/ of the source; the installed README under share/doc/glance."
} >"$extra"
help2man --no-info --section=1 --name="Fresnel-modulated environment reflections (after Olano 2010)" \
  --include="$extra" --output="$out.tmp" "$exe"
mv "$out.tmp" "$out"
