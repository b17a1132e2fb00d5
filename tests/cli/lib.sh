# Helpers shared by the CLI tests (tests/cli/test_*.sh). Source it first thing:
#
#   #!/usr/bin/env bash
#   . "$(dirname "$0")/lib.sh"          # ctest runs: bash test_x.sh <lash binary> <source dir>
#
# Sourcing sets
#   LASH   the lash binary ($1)                SRC  the source tree ($2, else this file's ../..)
#   PY     /usr/bin/python3 (or $LASH_TEST_PYTHON)
#   TMP    a fresh temporary folder, removed when the script exits (kept, and printed, if KEEP_TMP is set)
# and `set -u`. MPLCONFIGDIR points into TMP so matplotlib writes no cache into $HOME.
#
# Running a command (each stores its stdout in $TMP/stdout and its stderr in $TMP/stderr, the exit
# status in RC, and both texts, stdout first, in OUT_TEXT; the expect_* below read the last run):
#   expect_exit NAME STATUS CMD [ARG...]   run CMD; pass if it exits with STATUS
#   expect_lash NAME STATUS [ARG...]       the same for "$LASH" ARG...
# Checks (each counts one pass or one failure per item and prints a PASS:/FAIL: line):
#   expect_stderr NAME TEXT...    each TEXT (fixed string) is on the last run's stderr
#   expect_output NAME TEXT...    each TEXT is on the last run's stdout or stderr
#   expect_json NAME PY_EXPR      the last run's stdout is JSON `d` and the Python expression holds
#   expect_absent NAME PATH       PATH does not exist (nothing, not even a partial output, was written)
#   expect_no_temp NAME DIR...    no temporary file (*.tmp*) is left anywhere under the DIRs
#   expect_true NAME CMD [ARG...] CMD succeeds (e.g. expect_true "wrote x" test -s "$O/x"); CMD's
#                                 output is not captured and the last run's is kept
#   ok MSG / bad MSG              count a pass / a failure by hand
# End with
#   finish                        prints "N passed, M failed"; exits 1 if anything failed, else 0
# (a script that exits before finish, e.g. on a missing prerequisite, should call bad first).

set -u

LASH="${1:-}"
SRC="${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
PY="${LASH_TEST_PYTHON:-/usr/bin/python3}"

# "${WITH_SIGINT[@]}" CMD ARG... &: run CMD in the background with SIGINT at its default disposition.
# A background job of a non-interactive shell (and a script a driver started with SIGINT ignored)
# runs with SIGINT ignored, and an ignored signal stays ignored across exec; lash honours that (the
# nohup convention), so a test that sends SIGINT to a background lash starts it through this. An
# array, not a function: the background job must be this process itself (a function would run in a
# subshell, which takes the signal instead), and its pid is CMD's after the exec.
WITH_SIGINT=("$PY" -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execv(sys.argv[1], sys.argv[1:])')

# wait_for_handler PID: wait (at most 60 s) until process PID catches SIGINT (bit 2 of SigCgt in
# /proc/PID/status), i.e. lash has installed its handlers; a signal sent before that, while the
# launcher still ignores it, would be lost. Returns 1 if PID ends first or the wait times out.
wait_for_handler() {
  local i cgt
  for ((i = 0; i < 600; ++i)); do
    cgt=$(awk '/^SigCgt:/ { print $2 }' "/proc/$1/status" 2>/dev/null) || return 1
    [ -n "$cgt" ] || return 1
    (( (16#$cgt & 2) != 0 )) && return 0
    sleep 0.1
  done
  return 1
}

TMP="$(mktemp -d "${TMPDIR:-/tmp}/lash_cli_test.XXXXXX")" || { echo "FAIL: mktemp -d"; exit 1; }
if [ -n "${KEEP_TMP:-}" ]; then echo "keeping $TMP"; else trap 'rm -rf "$TMP"' EXIT; fi
export MPLCONFIGDIR="$TMP/mplconfig"

LIB_PASS=0
LIB_FAIL=0
RC=0
OUT_TEXT=""

ok()  { LIB_PASS=$((LIB_PASS + 1)); echo "PASS: $*"; }
bad() { LIB_FAIL=$((LIB_FAIL + 1)); echo "FAIL: $*"; }

expect_exit() {
  local name="$1" want="$2"
  shift 2
  "$@" >"$TMP/stdout" 2>"$TMP/stderr"
  RC=$?
  OUT_TEXT="$(cat "$TMP/stdout" "$TMP/stderr")"
  if [ "$RC" -eq "$want" ]; then ok "$name: exit $RC"
  else bad "$name: exit $RC, expected $want; output: $(printf '%s' "$OUT_TEXT" | head -c 3000)"; fi
}

expect_lash() {
  local name="$1" want="$2"
  shift 2
  expect_exit "$name" "$want" "$LASH" "$@"
}

expect_stderr() {
  local name="$1" s
  shift
  for s in "$@"; do
    if grep -qF -- "$s" "$TMP/stderr"; then ok "$name: stderr has '$s'"
    else bad "$name: stderr lacks '$s': $(head -c 3000 "$TMP/stderr")"; fi
  done
}

expect_output() {
  local name="$1" s
  shift
  for s in "$@"; do
    if printf '%s' "$OUT_TEXT" | grep -qF -- "$s"; then ok "$name: output has '$s'"
    else bad "$name: output lacks '$s': $(printf '%s' "$OUT_TEXT" | head -c 3000)"; fi
  done
}

expect_json() {
  local name="$1" expr="$2"
  if "$PY" -c "import json, sys
d = json.load(open(sys.argv[1]))
sys.exit(0 if ($expr) else 1)" "$TMP/stdout" 2>"$TMP/json_err"; then
    ok "$name"
  else
    bad "$name: $expr; $(cat "$TMP/json_err") $(head -c 2000 "$TMP/stdout")"
  fi
}

expect_absent() {
  if [ ! -e "$2" ]; then ok "$1: nothing at $2"
  else bad "$1: output left at $2: $(ls -A "$2" 2>/dev/null | head -20 | tr '\n' ' ')"; fi
}

expect_no_temp() {
  local name="$1" d left=""
  shift
  for d in "$@"; do
    [ -e "$d" ] || continue
    left="$left$(find "$d" -name '*.tmp*' -print 2>/dev/null)"
  done
  if [ -z "$left" ]; then ok "$name: no temporary files left"; else bad "$name: temporary files left: $left"; fi
}

expect_true() {
  local name="$1"
  shift
  if "$@"; then ok "$name"; else bad "$name"; fi
}

finish() {
  echo "$LIB_PASS passed, $LIB_FAIL failed"
  [ "$LIB_FAIL" -eq 0 ] && exit 0
  exit 1
}
