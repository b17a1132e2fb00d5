#!/usr/bin/env bash
# `lash sweep` under mpirun with 2 ranks: the database equals the threaded run's (same rows, same
# values), and a killed MPI run resumes to the same table. Run by ctest (tests/sweep_mpi.cmake) as:
#   bash tests/mpi/test_sweep_mpi.sh <lash binary> <source dir> <mpirun>
. "$(dirname "$0")/../cli/lib.sh"
MPIRUN="${3:-mpirun}"
# The flags a container running as root needs; --oversubscribe: 2 ranks even on fewer slots.
MPI=("$MPIRUN" --allow-run-as-root --oversubscribe -n 2)

cat > "$TMP/sweep.toml" <<TOML
base = "$SRC/scenarios/paper-experiment.toml"
samples = 120
seed = 21
sampling = "latin"
[set]
"simulation.duration" = 2.0
"simulation.integrator" = "auto"
"simulation.decimation" = 100
[parameters."plant.backlash.j0"]
distribution = "relative"
percent = 30
[parameters."plant.friction.a1"]
distribution = "log_uniform"
min = 5.0
max = 20.0
TOML

expect_lash "threaded reference (2 threads)" 0 sweep "$TMP/sweep.toml" --out "$TMP/thr" --threads 2 --no-figures
expect_lash "export threaded" 0 sweep --export csv --out "$TMP/thr"
cp "$TMP/stdout" "$TMP/thr.csv"

expect_exit "mpirun -n 2 lash sweep" 0 "${MPI[@]}" "$LASH" sweep "$TMP/sweep.toml" --out "$TMP/mpi" --no-figures
expect_output "mpi summary once (rank 0)" "120 of 120 samples"
n_summary=$(grep -c "120 of 120 samples" "$TMP/stdout")
[ "$n_summary" -eq 1 ] && ok "one summary line" || bad "$n_summary summary lines (only rank 0 should print)"
expect_lash "export mpi" 0 sweep --export csv --out "$TMP/mpi"
cmp -s "$TMP/stdout" "$TMP/thr.csv" && ok "MPI 2 ranks == threaded: identical tables" \
  || bad "MPI table differs: $(diff "$TMP/stdout" "$TMP/thr.csv" | head -5)"

# 2 ranks, 2 threads each: still the same table.
expect_exit "mpirun -n 2, --threads 2" 0 "${MPI[@]}" "$LASH" sweep "$TMP/sweep.toml" --db "$TMP/mpi2.db" --threads 2 --no-figures
expect_lash "export mpi2" 0 sweep --export csv --db "$TMP/mpi2.db"
cmp -s "$TMP/stdout" "$TMP/thr.csv" && ok "MPI 2 ranks x 2 threads == threaded" || bad "MPI x threads table differs"

# Resume under MPI: a database holding part of the samples (the threaded one with a third of its rows
# and its tail deleted), completed by the MPI run.
cp "$TMP/thr/sweep.db" "$TMP/part.db"
"$PY" -c "import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); c.execute('delete from samples where idx % 3 = 1 or idx > 90'); c.commit()" "$TMP/part.db"
expect_exit "mpi resume of a partial database" 0 "${MPI[@]}" "$LASH" sweep "$TMP/sweep.toml" --db "$TMP/part.db" --no-figures
expect_stderr "mpi resume message" "resuming"
expect_lash "export resumed" 0 sweep --export csv --db "$TMP/part.db"
cmp -s "$TMP/stdout" "$TMP/thr.csv" && ok "MPI resume == threaded" || bad "MPI resume differs"

# A bad sweep under MPI: exit 2 from every rank, no database.
sed 's/plant.friction.a1/plant.friction.a9/' "$TMP/sweep.toml" > "$TMP/bad.toml"
expect_exit "bad sweep under mpirun" 2 "${MPI[@]}" "$LASH" sweep "$TMP/bad.toml" --out "$TMP/bad" --no-figures
expect_output "bad sweep under mpirun" "plant.friction.a9"
expect_absent "bad sweep under mpirun" "$TMP/bad/sweep.db"
finish
