#!/usr/bin/env bash
# CLI tests of `lash sweep`: a run killed with SIGKILL and restarted gives the same table as an
# uninterrupted run (no lost, no duplicated samples); 1 and 2 threads give the same table; export;
# bad sweep files exit 2 naming the key; a database of another sweep is refused.
# Run by ctest as: bash tests/cli/test_sweep.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

# A small sweep of the paper experiment: 2 s runs, so that 160 samples take a few seconds.
make_sweep() {  # make_sweep FILE SAMPLES [SEED] [DURATION]
  cat > "$1" <<TOML
base = "$SRC/scenarios/paper-experiment.toml"
samples = $2
seed = ${3:-11}
sampling = "latin"
[set]
"simulation.duration" = ${4:-2.0}
"simulation.integrator" = "auto"
"simulation.decimation" = 100
[parameters."plant.backlash.j0"]
distribution = "relative"
percent = 30
[parameters."plant.K"]
distribution = "normal"
mean = 2.0
std = 0.2
[parameters."plant.friction.model"]
distribution = "grid"
values = ["tustin_level", "tustin_gauss"]
TOML
}
SW="$TMP/sweep.toml"
make_sweep "$SW" 160

# ------------------------------------------------------------------ uninterrupted reference runs
expect_lash "uninterrupted, 1 thread" 0 sweep "$SW" --out "$TMP/ref1" --threads 1 --no-figures
expect_output "summary" "160 of 160 samples"
expect_stderr "progress lines (not a terminal)" "sweep: 160/160 samples (100.0 %)" "done in"
expect_lash "export csv" 0 sweep --export csv --out "$TMP/ref1"
cp "$TMP/stdout" "$TMP/ref1.csv"
rows=$(($(wc -l < "$TMP/ref1.csv") - 1))
[ "$rows" -eq 160 ] && ok "160 rows exported" || bad "exported $rows rows, expected 160"
head -n 1 "$TMP/ref1.csv" | grep -q "plant.backlash.j0,plant.friction.model" && ok "parameter columns" || bad "parameter columns: $(head -n 1 "$TMP/ref1.csv")"
head -n 1 "$TMP/ref1.csv" | grep -q "compensated.static_error" && ok "metric columns" || bad "metric columns"
expect_lash "uninterrupted, 2 threads" 0 sweep "$SW" --db "$TMP/ref2.db" --threads 2 --no-figures
expect_lash "export csv (2 threads)" 0 sweep --export csv --db "$TMP/ref2.db"
cmp -s "$TMP/stdout" "$TMP/ref1.csv" && ok "1 and 2 threads: identical tables" || bad "1 and 2 threads differ: $(diff "$TMP/stdout" "$TMP/ref1.csv" | head -5)"
expect_lash "export json" 0 sweep --export json --db "$TMP/ref2.db"
expect_json "json export" "len(d['samples']) == 160 and d['definition']['samples'] == 160 and all(s['idx'] == i for i, s in enumerate(d['samples']))"

# ------------------------------------------------------------------ figures (python/lash_sweep_figures.py)
if "$PY" -c 'import numpy, matplotlib' 2>/dev/null; then
  expect_lash "figures of a complete sweep" 0 sweep "$SW" --out "$TMP/ref1" --threads 1
  for f in sweep_metrics sweep_parameters sweep_status sweep_compare; do
    expect_true "figure $f.png" test -s "$TMP/ref1/figures/$f.png"
  done
  expect_exit "figure script on a file that is not a sweep" 2 "$PY" "$SRC/python/lash_sweep_figures.py" --db "$SW" --out "$TMP/nofig"
  expect_absent "figure script on a bad db" "$TMP/nofig"
else
  ok "figures skipped: $PY cannot import numpy and matplotlib"
fi

wait_for_samples() {  # wait_for_samples DB N: until DB holds N committed samples (at most 30 s)
  local n
  for _ in $(seq 1 300); do
    n=$("$PY" -c "import sqlite3,sys
try: print(sqlite3.connect('file:' + sys.argv[1] + '?mode=ro', uri=True).execute('select count(*) from samples').fetchone()[0])
except Exception: print(0)" "$1" 2>/dev/null)
    [ "${n:-0}" -ge "$2" ] && return 0
    sleep 0.1
  done
}

# ------------------------------------------------------------------ SIGKILL mid-run, then resume
# The paper's 20 s experiment (about 1 ms of integration per run) and 3000 samples, so that the run
# lasts seconds and several of its commits (one every 0.5 s) happen before the kill on any machine.
make_sweep "$TMP/long.toml" 3000 11 20.0
K="$TMP/killed"
"$LASH" sweep "$TMP/long.toml" --out "$K" --threads 2 --no-figures >"$TMP/k.out" 2>"$TMP/k.err" &
pid=$!
# wait until some samples are committed, then kill -9 (at an arbitrary point of the run)
wait_for_samples "$K/sweep.db" 40
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
n_killed=$("$PY" -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute('select count(*) from samples').fetchone()[0])" "$K/sweep.db")
if [ "$n_killed" -gt 0 ] && [ "$n_killed" -lt 3000 ]; then ok "killed mid-run with $n_killed of 3000 samples stored"
else bad "kill -9 did not interrupt the run mid-way ($n_killed of 3000 stored)"; fi
expect_lash "resume after SIGKILL" 0 sweep "$TMP/long.toml" --out "$K" --threads 2 --no-figures
expect_stderr "resume message" "resuming" "of 3000 samples stored"
expect_lash "uninterrupted long run" 0 sweep "$TMP/long.toml" --out "$TMP/long-ref" --threads 1 --no-figures
expect_lash "export resumed" 0 sweep --export csv --out "$K"
cp "$TMP/stdout" "$TMP/resumed.csv"
expect_lash "export uninterrupted" 0 sweep --export csv --out "$TMP/long-ref"
cmp -s "$TMP/stdout" "$TMP/resumed.csv" && ok "killed + resumed == uninterrupted: same rows, same values" \
  || bad "resumed table differs: $(diff "$TMP/stdout" "$TMP/resumed.csv" | head -5)"
rows=$(($(wc -l < "$TMP/resumed.csv") - 1))
uniq_rows=$(tail -n +2 "$TMP/resumed.csv" | cut -d, -f1 | sort -u | wc -l)
[ "$rows" -eq 3000 ] && [ "$uniq_rows" -eq 3000 ] && ok "3000 rows, 3000 distinct indices" || bad "$rows rows, $uniq_rows distinct"
expect_lash "running a complete sweep again does nothing" 0 sweep "$TMP/long.toml" --out "$K" --no-figures
expect_output "complete sweep" "3000 of 3000 samples"

# ------------------------------------------------------------------ SIGTERM / SIGINT mid-run: 143 / 130, resumable, same table
for sig in TERM INT; do
  want=$((128 + $(kill -l "$sig")))
  T="$TMP/signalled-$sig"
  "${WITH_SIGINT[@]}" "$LASH" sweep "$TMP/long.toml" --out "$T" --threads 2 --no-figures >"$TMP/t.out" 2>"$TMP/t.err" &
  pid=$!
  wait_for_samples "$T/sweep.db" 40
  kill "-$sig" "$pid" 2>/dev/null
  wait "$pid"; rc=$?
  [ "$rc" -eq "$want" ] && ok "SIG$sig mid-run exits $want" || bad "SIG$sig mid-run: exit $rc, expected $want"
  expect_lash "resume after SIG$sig" 0 sweep "$TMP/long.toml" --out "$T" --threads 1 --no-figures
  expect_lash "export after SIG$sig + resume" 0 sweep --export csv --out "$T"
  cmp -s "$TMP/stdout" "$TMP/resumed.csv" && ok "SIG$sig + resumed == uninterrupted" \
    || bad "table after SIG$sig differs: $(diff "$TMP/stdout" "$TMP/resumed.csv" | head -5)"
done

# ------------------------------------------------------------------ another sweep into the same database: exit 2
make_sweep "$TMP/other.toml" 160 12
expect_lash "different sweep, same db" 2 sweep "$TMP/other.toml" --out "$TMP/ref1" --no-figures
expect_stderr "different sweep" "--db" "different sweep"

# ------------------------------------------------------------------ bad sweep files: exit 2 naming the key, nothing written
bad_sweep() {  # bad_sweep NAME "sed expression" "expected text"...
  local name="$1" expr="$2"
  shift 2
  sed "$expr" "$SW" > "$TMP/bad.toml"
  expect_lash "$name" 2 sweep "$TMP/bad.toml" --out "$TMP/bad-out" --no-figures
  expect_stderr "$name" "$@"
  expect_absent "$name" "$TMP/bad-out/sweep.db"
}
bad_sweep "unknown scenario key" 's/plant.backlash.j0/plant.backlash.jo/' "plant.backlash.jo" "unknown key"
bad_sweep "unknown [set] key" 's/simulation.decimation/simulation.decimaton/' "simulation.decimaton"
bad_sweep "bad distribution" 's/"normal"/"gauss"/' 'parameters."plant.K".distribution' "gauss"
bad_sweep "bad std" 's/std = 0.2/std = -1/' 'parameters."plant.K".std' "must be > 0"
bad_sweep "unknown top-level key" 's/^seed = 11/seed = 11\nsamles = 3/' "samles" "unknown key"
bad_sweep "bad enum in a grid" 's/"tustin_level"/"coulomb"/' "plant.friction.model" "coulomb"
bad_sweep "missing base" 's#^base = .*#base = "/nonexistent/base.toml"#' "base" "/nonexistent/base.toml"
bad_sweep "TOML syntax" 's/^samples = 160/samples = = 1/' "bad.toml:"
expect_lash "missing sweep file" 2 sweep "$TMP/nope.toml" --out "$TMP/bad-out" --no-figures
expect_stderr "missing sweep file" "sweep file" "nope.toml"
expect_lash "--out and --db" 2 sweep "$SW" --out "$TMP/x" --db "$TMP/x.db" --no-figures
expect_lash "no output" 2 sweep "$SW" --no-figures
expect_lash "export of a missing db" 2 sweep --export csv --db "$TMP/none.db"
expect_lash "bad export format" 2 sweep --export xml --out "$TMP/ref1"
expect_no_temp "sweeps" "$TMP"
finish
