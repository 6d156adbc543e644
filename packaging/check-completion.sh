#!/usr/bin/env bash
# ctest: the bash completion of packaging/glance.bash-completion against the built program.
#   packaging/check-completion.sh GLANCE_EXE
set -uo pipefail
exe=$1
source /usr/share/bash-completion/bash_completion || { echo "no bash-completion (apt-get install bash-completion)"; exit 1; }
source "$(dirname "$0")/glance.bash-completion"
fail=0
expect() { # expect WANTED WORDS...: completing the last word offers WANTED
    local want=$1; shift
    COMP_WORDS=("$exe" "$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMP_LINE="${COMP_WORDS[*]}"; COMP_POINT=${#COMP_LINE}; COMPREPLY=()
    _glance
    if [[ " ${COMPREPLY[*]} " != *" $want "* ]]; then echo "glance $*<TAB>: wanted $want, got: ${COMPREPLY[*]}"; fail=1; fi
}
expect view vi
expect compare com
expect --blend render --bl
expect --screenshot view --scr
expect --schlick-error fresnel --sch
expect --json info --js
expect reinhard render --tonemap r
expect ldr view --env-range l
expect gl render --backend g
expect gold render --material go
expect exact render --blend ex
expect sphere render sph
expect batch bat
expect --list batch --li
exit $fail
