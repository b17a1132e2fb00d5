#!/usr/bin/env bash
# CLI test of python/lash_plant_model_figures.py: the validation figures of docs/plant-models.md from
# a real `lash simulate` run of scenarios/paper-experiment-physical.toml (shortened), and its usage errors.
# Run by ctest as: bash tests/cli/test_plant_model_figures.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

SCRIPT="$SRC/python/lash_plant_model_figures.py"

if [ ! -x "$PY" ]; then bad "$PY not found"; finish; fi
if [ ! -f "$SCRIPT" ]; then bad "$SCRIPT not found"; finish; fi
if ! "$PY" -c 'import numpy, scipy, matplotlib' 2>/dev/null; then bad "numpy/scipy/matplotlib not importable by $PY"; finish; fi

RUNS="$TMP/runs"
expect_lash "simulate the physical-backlash experiment" 0 simulate "$SRC/scenarios/paper-experiment-physical.toml" \
  --out "$RUNS" --serial --set simulation.duration=2.0
OUT="$TMP/img"
expect_exit "figures" 0 "$PY" "$SCRIPT" --out "$OUT" --runs "$RUNS" --dpi 40
expect_true "wrote plant_models_lugre.png" test -s "$OUT/plant_models_lugre.png"
expect_true "wrote plant_models_transmission.png" test -s "$OUT/plant_models_transmission.png"
expect_no_temp "no temporary files" "$OUT"

expect_exit "--runs without the run" 2 "$PY" "$SCRIPT" --out "$TMP/img2" --runs "$TMP/nothing"
expect_stderr "names the folder" "--runs $TMP/nothing"
expect_absent "nothing written" "$TMP/img2"
expect_exit "no --out" 2 "$PY" "$SCRIPT"
finish
