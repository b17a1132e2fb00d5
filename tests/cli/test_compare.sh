#!/usr/bin/env bash
# CLI tests of `lash compare`: a reduced comparison (2 methods x 2 short cases x 2 sensor sets, plus
# mismatch samples) writes its four files and the figures; 1 and 2 threads give the same files; bad
# definition files and options exit 2 naming the key and value, with nothing written; SIGTERM mid-run
# exits 143 and removes the folder it created; an output that
# cannot be written exits 3 and leaves no temporary file.
# Run by ctest as: bash tests/cli/test_compare.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

make_def() {  # make_def FILE [EXTRA TOML]
  cat > "$1" <<TOML
name = "small"
seed = 7
set = ["simulation.sample_rate=1000", "simulation.duration=4.0"]
sensors = ["ideal", "encoders"]
[[method]]
name = "observers_off"
set = ["controller.mode=observers_off"]
[[method]]
name = "paper"
description = "the paper's law"
set = ["controller.mode=compensated"]
[[case]]
name = "regulation"
base = "paper-experiment.toml"
[[case]]
name = "tracking"
base = "paper-simulation.toml"
set = ["reference.frequency=0.5"]
${2:-}
TOML
}
DEF="$TMP/small.toml"
make_def "$DEF" $'[mismatch]\nsamples = 4\nspread = 0.1'

# ------------------------------------------------------------------ a complete run
expect_lash "small comparison, 1 thread" 0 compare "$DEF" --out "$TMP/o1" --threads 1 --no-figures
expect_output "table printed" "lash compare small: 2 methods x 2 cases x 2 sensor sets (8 runs)" \
  "regulation (regulation, paper-experiment.toml), sensors encoders" "mismatch: 4 plants per method" "overall"
for f in compare.csv compare.json compare.txt compare_traces.csv; do
  expect_true "wrote $f" test -s "$TMP/o1/$f"
done
expect_true "compare.txt is the printed table" grep -qF "1. " "$TMP/o1/compare.txt"
rows=$(($(wc -l < "$TMP/o1/compare.csv") - 1))
[ "$rows" -eq 8 ] && ok "compare.csv: one row per run (8)" || bad "compare.csv has $rows rows, expected 8"
expect_true "csv header" grep -q "^method,case,sensor,kind,status,t_end,diverged_state,static_error,overshoot,max_abs_e_s,rms_e_s,u_std_window,u_tv_per_s,energy,accuracy,effort,score,overall,rank,mismatch_samples" "$TMP/o1/compare.csv"
expect_exit "compare.json" 0 cat "$TMP/o1/compare.json"
expect_json "json: runs, ranking, mismatch" \
  "len(d['runs']) == 8 and sorted(r['rank'] for r in d['ranking']) == [1, 2] and len(d['mismatch']['methods']) == 2 and all(0 <= m['fraction_stable'] <= 1 for m in d['mismatch']['methods'])"

# ------------------------------------------------------------------ determinism: 2 threads, same files
expect_lash "small comparison, 2 threads" 0 compare "$DEF" --out "$TMP/o2" --threads 2 --no-figures
for f in compare.csv compare.txt compare_traces.csv; do
  expect_true "$f identical for 1 and 2 threads" cmp -s "$TMP/o1/$f" "$TMP/o2/$f"
done

# ------------------------------------------------------------------ figures
if "$PY" -c 'import numpy, matplotlib' >/dev/null 2>&1; then
  expect_lash "with figures" 0 compare "$DEF" --out "$TMP/o3" --threads 2
  for f in compare_regulation.png compare_tracking.png compare_scores.png; do
    expect_true "figure $f" test -s "$TMP/o3/figures/$f"
  done
  expect_no_temp "no temporaries after the figures" "$TMP/o3"
else
  echo "SKIP: figures (python3 without numpy/matplotlib)"
fi
expect_exit "figures without python: exit 2, nothing run" 2 env LASH_PYTHON=/nonexistent/python "$LASH" compare "$DEF" --out "$TMP/nopy"
expect_stderr "names --no-figures" "--no-figures"
expect_absent "nothing written without python" "$TMP/nopy"

# ------------------------------------------------------------------ bad input: exit 2, key named, nothing written
bad_def() {  # bad_def NAME EXPECTED-TEXT TOML-BODY
  printf '%s\n' "$3" > "$TMP/bad.toml"
  expect_lash "$1: exit 2" 2 compare "$TMP/bad.toml" --out "$TMP/bad_out" --no-figures
  expect_stderr "$1: message" "$2"
  expect_absent "$1: nothing written" "$TMP/bad_out"
}
M='[[method]]
name = "paper"
set = ["controller.mode=compensated"]'
C='[[case]]
name = "regulation"
base = "paper-experiment.toml"'
bad_def "unknown top-level key" 'methods: unknown key' "methods = 1
$M
$C"
bad_def "no method" "method: missing (at least one [[method]]) (required)" "$C"
bad_def "method without a name" "method[0].name: missing (required)" '[[method]]
set = []
'"$C"
bad_def "override without =" 'method[0].set[0]: expected key=value (got "controller.mode")' '[[method]]
name = "x"
set = ["controller.mode"]
'"$C"
bad_def "unknown scenario key" 'method "x": plant.backlash.jo: unknown key (did you mean plant.backlash.j0?) (got 0.2)' '[[method]]
name = "x"
set = ["plant.backlash.jo=0.2"]
'"$C"
bad_def "value out of range" 'plant.backlash.j0: must be finite and > 0 (got -0.1)' "$M
$C
set = [\"plant.backlash.j0=-0.1\"]"
bad_def "missing base file" 'case[0].base: cannot read' "$M
[[case]]
name = \"r\"
base = \"no-such-scenario.toml\""
bad_def "unknown sensor set" 'sensors[1]: unknown sensor set (known: ideal, encoders) (got "lidar")' "sensors = [\"ideal\", \"lidar\"]
$M
$C"
bad_def "duplicate method" 'method[1].name: duplicate name (got "paper")' "$M
$M
$C"
bad_def "bad key metric" 'case[0].metric: expected one of static_error' "$M
$C
metric = \"speed\""
bad_def "mismatch on an unknown case" 'mismatch.case: no such case (got "nope")' "$M
$C
[mismatch]
samples = 2
case = \"nope\""
bad_def "mismatch key not a plant number" 'mismatch.keys[0]: expected a numeric plant.* key of the scenario (got "controller.gains.KP1")' "$M
$C
[mismatch]
samples = 2
keys = [\"controller.gains.KP1\"]"
bad_def "TOML syntax" 'TOML syntax error' "name = "
expect_lash "--spread out of range: exit 2" 2 compare "$DEF" --out "$TMP/bad_out" --mismatch 2 --spread 1.5 --no-figures
expect_stderr "--spread named" "--spread: must be in (0, 1) (got 1.5)"
expect_absent "--spread: nothing written" "$TMP/bad_out"
expect_lash "missing file: exit 2" 2 compare "$TMP/none.toml" --out "$TMP/bad_out" --no-figures
expect_stderr "missing file named" "comparison file: cannot read"

# ------------------------------------------------------------------ output failure: exit 3, nothing partial
mkdir -p "$TMP/ro" && chmod 555 "$TMP/ro"
if [ "$(id -u)" -ne 0 ]; then
  expect_lash "unwritable --out: exit 3" 3 compare "$DEF" --out "$TMP/ro/x" --no-figures
  expect_absent "nothing under the unwritable folder" "$TMP/ro/x"
fi
chmod 755 "$TMP/ro"
# the four files as one set: compare.json is a folder, so its rename fails after the temporaries are written
mkdir -p "$TMP/clash/compare.json/sub"
expect_lash "a destination that cannot be replaced: exit 3" 3 compare "$DEF" --out "$TMP/clash" --no-figures
expect_no_temp "no temporaries left" "$TMP/clash"
expect_absent "compare.txt not written after the failed set" "$TMP/clash/compare.txt"

# ------------------------------------------------------------------ SIGTERM mid-run: exit 143, nothing left
"$LASH" compare --out "$TMP/sig" --threads 1 --no-figures >"$TMP/stdout" 2>"$TMP/stderr" &
pid=$!
sleep 1
alive=0
kill -0 "$pid" 2>/dev/null && alive=1
kill -TERM "$pid" 2>/dev/null
wait "$pid"
RC=$?
[ "$alive" = 1 ] && ok "SIGTERM: default comparison still running after 1 s" || bad "SIGTERM: finished before the signal"
[ "$RC" -eq 143 ] && ok "SIGTERM: exit 143" || bad "SIGTERM: exit $RC, expected 143"
expect_absent "SIGTERM: the folder it created is removed" "$TMP/sig"

expect_lash "help" 0 compare --help
expect_output "help names the options" "--mismatch" "--spread" "--no-figures" "scenarios/compare/default.toml"
finish
