#!/usr/bin/env bash
# CLI test of the exit statuses (README.md): 0 success, 2 bad input or usage, 3 an output that cannot
# be written; each error message on stderr names the argument and the path.
# Run by ctest as: bash tests/cli/test_exit_codes.sh <path-to-lash-binary> <repo-source-dir>
set -u

LASH="${1:?usage: test_exit_codes.sh LASH_BINARY SOURCE_DIR}"
SRC="${2:-$(cd "$(dirname "$0")/../.." && pwd)}"
EXP="$SRC/scenarios/paper-experiment.toml"

pass=0
fail=0
ok()  { pass=$((pass + 1)); echo "PASS: $*"; }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

TMP="$(mktemp -d "${TMPDIR:-/tmp}/lash_exit_test.XXXXXX")"
[ -n "${KEEP_TMP:-}" ] && echo "keeping $TMP" || trap 'chmod -R u+w "$TMP" 2>/dev/null; rm -rf "$TMP"' EXIT

run() {  # run NAME EXPECTED_RC -- args...
  local name="$1" want="$2"
  shift 3
  OUT_TEXT="$("$LASH" "$@" 2>&1)"
  local rc=$?
  if [ "$rc" -eq "$want" ]; then ok "$name: exit $rc"; else bad "$name: exit $rc, expected $want; output: $OUT_TEXT"; fi
}
contains() {
  local name="$1"
  shift
  for s in "$@"; do
    if printf '%s' "$OUT_TEXT" | grep -qF -- "$s"; then ok "$name: message has '$s'"; else bad "$name: message lacks '$s': $OUT_TEXT"; fi
  done
}

SHORT=(--set simulation.duration=0.05)

# 0: success
run "valid run" 0 -- simulate "$EXP" --out "$TMP/ok" "${SHORT[@]}"

# 2: bad input or usage
run "out of range" 2 -- simulate "$EXP" --out "$TMP/a" --set plant.backlash.j0=-0.1
contains "out of range" "plant.backlash.j0: must be finite and > 0 (got -0.1)"
run "unknown option" 2 -- simulate "$EXP" --out "$TMP/b" --no-such-option
run "usage error" 2 -- stability --map KP1:1:2:3 --out "$TMP/c"
contains "usage error" "--map"

# 3: output failures (not bad input)
run "--out under /proc" 3 -- simulate "$EXP" --out /proc/lash "${SHORT[@]}"
contains "--out under /proc" "--out" "/proc/lash"
run "--out is /dev/full" 3 -- simulate "$EXP" --out /dev/full "${SHORT[@]}"
contains "--out is /dev/full" "/dev/full" "not a directory"
run "--out under /dev/full" 3 -- simulate "$EXP" --out /dev/full/out "${SHORT[@]}"
contains "--out under /dev/full" "/dev/full/out"
run "stability map under /proc" 3 -- stability --map KP1:1:2:3 --map KD1:1:2:3 --out /proc/lash-map
contains "stability map under /proc" "--out" "/proc/lash-map"
mkdir -p "$TMP/ro"
chmod 555 "$TMP/ro"
if [ ! -w "$TMP/ro" ]; then  # root can write anywhere: the check is meaningful only for other users
  run "--out in a read-only folder" 3 -- simulate "$EXP" --out "$TMP/ro/out" "${SHORT[@]}"
  contains "--out in a read-only folder" "$TMP/ro/out"
else
  echo "SKIP: read-only folder (running as root)"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
