#!/usr/bin/env bash
# CLI test: SIGINT / SIGTERM in the middle of `lash simulate` and `lash reproduce` (lash/io/interrupt.hpp).
# The process ends by the signal (status 128 + signal: 130, 143), no temporary file (*.tmp.*, probe) is
# left, a folder the run created and left empty is removed, and every file that is there is complete
# (a CSV whose rows all have the header's field count and end with a newline; JSON that parses).
# Run by ctest as: bash tests/cli/test_signals.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"
set -m  # job control: background jobs keep SIGINT (a non-interactive shell would make them ignore it)
EXP="$SRC/scenarios/paper-experiment.toml"

# interrupt NAME SIGNAL DELAY ARG...: run lash ARG... in the background, send SIGNAL after DELAY s.
# Sets RC; ALIVE=1 when the process was still running when the signal was sent.
interrupt() {
  local name="$1" sig="$2" delay="$3"
  shift 3
  "${WITH_SIGINT[@]}" "$LASH" "$@" >"$TMP/stdout" 2>"$TMP/stderr" &  # lib.sh: SIGINT not inherited as ignored
  local pid=$!
  wait_for_handler "$pid"  # the launcher has exec'd lash and lash has its handlers (a loaded machine is slow)
  sleep "$delay"
  ALIVE=0
  kill -0 "$pid" 2>/dev/null && ALIVE=1
  kill "-$sig" "$pid" 2>/dev/null
  wait "$pid"
  RC=$?
}

# Every file under DIR complete: CSV rows with the header's field count and a final newline, JSON parses.
complete_files() {
  "$PY" - "$1" <<'PYEOF'
import json, os, sys
bad = []
for root, _, files in os.walk(sys.argv[1]):
    for f in files:
        p = os.path.join(root, f)
        data = open(p, "rb").read()
        if ".tmp" in f or f.startswith(".lash-probe"):
            bad.append(p + " (temporary)")
        elif f.endswith(".csv"):
            lines = data.decode().split("\n")
            if data and not data.endswith(b"\n"):
                bad.append(p + " (no final newline)")
            rows = [l for l in lines if l and not l.startswith("#")]
            n = rows[0].count(",") if rows else 0
            if any(r.count(",") != n for r in rows):
                bad.append(p + " (ragged rows)")
        elif f.endswith(".json"):
            try:
                json.loads(data)
            except ValueError:
                bad.append(p + " (JSON does not parse)")
print("\n".join(bad))
sys.exit(1 if bad else 0)
PYEOF
}

# simulate: a long run (2000 s of simulated time), interrupted while it integrates.
for sig in INT TERM; do
  want=$((128 + $(kill -l "$sig")))
  O="$TMP/sim-$sig"
  interrupt "simulate SIG$sig" "$sig" 1 simulate "$EXP" --out "$O" --set simulation.duration=2000 --serial
  if [ "$ALIVE" = 1 ]; then ok "simulate SIG$sig: still running after 1 s"; else bad "simulate SIG$sig: finished before the signal"; fi
  if [ "$RC" -eq "$want" ]; then ok "simulate SIG$sig: exit $RC"; else bad "simulate SIG$sig: exit $RC, expected $want"; fi
  expect_absent "simulate SIG$sig: the empty folder it created is removed" "$O"
done

# simulate into an existing folder with earlier results: they stay, nothing new or partial appears.
O="$TMP/sim-existing"
expect_lash "simulate (short) for earlier results" 0 simulate "$EXP" --out "$O" --set simulation.duration=0.05
before="$(cd "$O" && find . -type f | sort | xargs sha256sum)"
interrupt "simulate over earlier results" INT 1 simulate "$EXP" --out "$O" --set simulation.duration=2000 --serial
if [ "$RC" -eq 130 ]; then ok "simulate over earlier results: exit 130"; else bad "simulate over earlier results: exit $RC"; fi
after="$(cd "$O" && find . -type f | sort | xargs sha256sum)"
if [ "$before" = "$after" ]; then ok "earlier results untouched"; else bad "earlier results changed: $after"; fi

# reproduce: signals at several moments of the run (integration, writing); whatever the moment, the
# run either completed (exit 0) or ended by the signal with only complete files.
i=0
for delay in 0.3 1 2 3 5; do
  for sig in INT TERM; do
    i=$((i + 1))
    want=$((128 + $(kill -l "$sig")))
    O="$TMP/rep-$i"
    interrupt "reproduce SIG$sig at ${delay} s" "$sig" "$delay" reproduce --out "$O" --no-figures
    # Exit 0 means the run completed: also when it was alive at the check and ended before the signal
    # was sent (a run near the delay races the kill); the files are checked below either way.
    if [ "$RC" -eq "$want" ] || [ "$RC" -eq 0 ]; then
      ok "reproduce SIG$sig at ${delay} s: exit $RC"
    else
      bad "reproduce SIG$sig at ${delay} s: exit $RC (expected $want): $(head -c 2000 "$TMP/stderr")"
    fi
    if [ -e "$O" ]; then
      if msg="$(complete_files "$O")"; then ok "reproduce SIG$sig at ${delay} s: every file complete"
      else bad "reproduce SIG$sig at ${delay} s: $msg"; fi
    else
      ok "reproduce SIG$sig at ${delay} s: no output folder left"
    fi
  done
done

# A signal the caller ignores (nohup) stays ignored: the run completes.
O="$TMP/ignored"
( trap '' INT; exec "$LASH" simulate "$EXP" --out "$O" --set simulation.duration=20 ) >"$TMP/stdout" 2>&1 &
pid=$!
sleep 1  # the subshell has set the trap and exec'd lash
alive=0
kill -0 "$pid" 2>/dev/null && alive=1
kill -INT "$pid" 2>/dev/null
wait "$pid"
RC=$?
if [ "$RC" -eq 0 ]; then ok "ignored SIGINT: completes (running when signalled: $alive)"; else bad "ignored SIGINT: exit $RC"; fi
expect_true "ignored SIGINT: results written" test -s "$O/metrics.json"

finish
