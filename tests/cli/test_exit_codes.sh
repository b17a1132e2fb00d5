#!/usr/bin/env bash
# CLI test of the exit statuses (README.md): 0 success, 2 bad input or usage, 3 an output that cannot
# be written; each error message on stderr names the argument and the path.
# Run by ctest as: bash tests/cli/test_exit_codes.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"
[ -n "${KEEP_TMP:-}" ] || trap 'chmod -R u+w "$TMP" 2>/dev/null; rm -rf "$TMP"' EXIT  # the read-only folder below
EXP="$SRC/scenarios/paper-experiment.toml"

SHORT=(--set simulation.duration=0.05)

# 0: success
expect_lash "valid run" 0 simulate "$EXP" --out "$TMP/ok" "${SHORT[@]}"

# 2: bad input or usage
expect_lash "out of range" 2 simulate "$EXP" --out "$TMP/a" --set plant.backlash.j0=-0.1
expect_stderr "out of range" "plant.backlash.j0: must be finite and > 0 (got -0.1)"
expect_lash "unknown option" 2 simulate "$EXP" --out "$TMP/b" --no-such-option
expect_lash "usage error" 2 stability --map KP1:1:2:3 --out "$TMP/c"
expect_stderr "usage error" "--map"

# 3: output failures (not bad input)
expect_lash "--out under /proc" 3 simulate "$EXP" --out /proc/lash "${SHORT[@]}"
expect_stderr "--out under /proc" "--out" "/proc/lash"
expect_lash "--out is /dev/full" 3 simulate "$EXP" --out /dev/full "${SHORT[@]}"
expect_stderr "--out is /dev/full" "/dev/full" "not a directory"
expect_lash "--out under /dev/full" 3 simulate "$EXP" --out /dev/full/out "${SHORT[@]}"
expect_stderr "--out under /dev/full" "/dev/full/out"
expect_lash "stability map under /proc" 3 stability --map KP1:1:2:3 --map KD1:1:2:3 --out /proc/lash-map
expect_stderr "stability map under /proc" "--out" "/proc/lash-map"
mkdir -p "$TMP/ro"
chmod 555 "$TMP/ro"
if [ ! -w "$TMP/ro" ]; then  # root can write anywhere: the check is meaningful only for other users
  expect_lash "--out in a read-only folder" 3 simulate "$EXP" --out "$TMP/ro/out" "${SHORT[@]}"
  expect_stderr "--out in a read-only folder" "$TMP/ro/out"
else
  echo "SKIP: read-only folder (running as root)"
fi

finish
