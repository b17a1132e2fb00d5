#!/usr/bin/env bash
# CLI test of the exit statuses (README.md): 0 success, 2 bad input or usage, 3 an output that cannot
# be written; each error message on stderr names the argument and the path.
# Run by ctest as: bash tests/cli/test_exit_codes.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"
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
# A read-only folder. CI runs as root, and root writes into a chmod 555 folder, so permissions prove
# nothing there: a read-only file system does (a tmpfs mounted ro, when this user may mount, e.g. root
# in CI), and a chmod 555 folder for other users.
MNT=()
cleanup_mounts() { local m; for m in "${MNT[@]}"; do umount "$m" 2>/dev/null; done; }
trap 'cleanup_mounts; [ -n "${KEEP_TMP:-}" ] || { chmod -R u+w "$TMP" 2>/dev/null; rm -rf "$TMP"; }' EXIT
mkdir -p "$TMP/rofs" "$TMP/small"
if mount -t tmpfs -o ro,size=64k tmpfs "$TMP/rofs" 2>/dev/null; then
  MNT+=("$TMP/rofs")
  expect_lash "--out in a read-only file system" 3 simulate "$EXP" --out "$TMP/rofs/out" "${SHORT[@]}"
  expect_stderr "--out in a read-only file system" "$TMP/rofs/out"
  expect_lash "--out is a read-only file system" 3 simulate "$EXP" --out "$TMP/rofs" "${SHORT[@]}"
  expect_stderr "--out is a read-only file system" "not writable"
else
  echo "SKIP: read-only tmpfs (mount not permitted)"
fi
mkdir -p "$TMP/ro"
chmod 555 "$TMP/ro"
if [ ! -w "$TMP/ro" ]; then
  expect_lash "--out in a read-only folder" 3 simulate "$EXP" --out "$TMP/ro/out" "${SHORT[@]}"
  expect_stderr "--out in a read-only folder" "$TMP/ro/out"
else
  echo "SKIP: chmod 555 folder (running as root: permissions do not stop root)"
fi
# A regular file where a folder is expected (works for every user).
echo x >"$TMP/afile"
expect_lash "--out under a regular file" 3 simulate "$EXP" --out "$TMP/afile/out" "${SHORT[@]}"
expect_stderr "--out under a regular file" "$TMP/afile/out"
# /sys refuses new entries, even to root.
expect_lash "--out under /sys" 3 simulate "$EXP" --out /sys/lash-out "${SHORT[@]}"
expect_absent "--out under /sys" /sys/lash-out

# A full disk: a 64 KiB tmpfs (when mount is permitted) that holds the folder and the probe but not the
# 1 s trajectory CSVs (~600 KiB): exit 3, nothing partial, no temporary left.
if mount -t tmpfs -o size=64k tmpfs "$TMP/small" 2>/dev/null; then
  MNT+=("$TMP/small")
  expect_lash "full file system" 3 simulate "$EXP" --out "$TMP/small/out" --set simulation.duration=1
  expect_stderr "full file system" "cannot write" "No space left on device"
  expect_no_temp "full file system" "$TMP/small"
  left="$(find "$TMP/small/out" -type f 2>/dev/null)"
  if [ -z "$left" ]; then ok "full file system: no file written"; else bad "full file system: left $left"; fi
else
  echo "SKIP: full tmpfs (mount not permitted)"
fi
# A file-size limit (ulimit -f, as a quota would): EFBIG, exit 3 (SIGXFSZ is ignored), nothing partial.
( ulimit -f 64; exec "$LASH" simulate "$EXP" --out "$TMP/fsize" --set simulation.duration=1 ) >"$TMP/stdout" 2>"$TMP/stderr"
RC=$?
if [ "$RC" -eq 3 ]; then ok "file-size limit: exit 3"; else bad "file-size limit: exit $RC, expected 3: $(cat "$TMP/stderr")"; fi
expect_stderr "file-size limit" "cannot write" "File too large"
expect_no_temp "file-size limit" "$TMP/fsize"
left="$(find "$TMP/fsize" -name '*.csv' 2>/dev/null)"
if [ -z "$left" ]; then ok "file-size limit: no CSV written"; else bad "file-size limit: left $left"; fi

# 3 for reproduce and routh's neighbours too: an output failure is never status 2.
expect_lash "reproduce --out under /proc" 3 reproduce --out /proc/lash-rep --no-figures
expect_stderr "reproduce --out under /proc" "/proc/lash-rep"

finish
