#!/bin/bash
# Runs mpsfloat on one kind of bad input (a .case file) and checks: non-zero
# exit (1, as for a diagnosed error), a message naming the file/key/reason (EXPECT), and an earlier output
# directory left exactly as it was.
set -u
case_file="$1"
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
SCENE="$work/scene.yaml"
OUT="$work/out"
NP=1
ARGS=()
BASE='dimension: 2
spacing: 0.01
end_time: 0.01
walls:
  - {type: tank, min: [0, 0], max: [0.2, 0.2]}
fluid:
  - {min: [0, 0], max: [0.1, 0.1]}'
source "$case_file"
[ -n "${SCENE_TEXT+x}" ] && printf '%s\n' "$SCENE_TEXT" > "$SCENE"
# an earlier run's output that must survive
mkdir -p "$OUT" && echo sentinel > "$OUT/summary.json"
before=$(ls -A "$OUT" | tr '\n' ' ')
"${MPS_MPIEXEC:-mpiexec}" -n "$NP" "$MPS_EXE" -scene "$SCENE" -output_dir "$OUT" -quiet "${ARGS[@]}" > "$work/stdout" 2> "$work/stderr"
rc=$?
msg=$(grep -h "mpsfloat: error" "$work/stderr" "$work/stdout" | head -1)
echo "exit $rc: $msg"
fail=0
[ "$rc" -eq 1 ] || { echo "FAIL: exit status $rc, not 1 (a diagnosed error)"; fail=1; }
case "$msg" in *"$EXPECT"*) ;; *) echo "FAIL: message lacks '$EXPECT'"; fail=1 ;; esac
if [ "${NAMES_FILE:-1}" = 1 ]; then
  case "$msg" in *"$SCENE"*) ;; *) echo "FAIL: message does not name the scene file"; fail=1 ;; esac
fi
[ "$(cat "$OUT/summary.json")" = sentinel ] || { echo "FAIL: earlier output overwritten"; fail=1; }
[ "$(ls -A "$OUT" | tr '\n' ' ')" = "$before" ] || { echo "FAIL: files written into the earlier output"; fail=1; }
exit $fail
