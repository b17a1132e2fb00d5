#!/usr/bin/env bash
# Firmware tests (tests/firmware.cmake). Exit 77 = skipped (a tool is missing), never a failure.
#   run_firmware_test.sh cross <src-dir> <out-dir>
#       cross-compile firmware/harness.cpp for Cortex-M4F with arm-none-eabi-g++ and report the code
#       size of the compensator's step, of the friction RLS update (arm-none-eabi-nm --size-sort) and
#       of the whole image.
#   run_firmware_test.sh qemu <src-dir> <out-dir> <host-harness>
#       run the cross-compiled harness under qemu-system-arm -M mps2-an386 (Cortex-M4F) with
#       semihosting and compare its checksums with the host float run of the same source: the
#       compensator's (bit-identical, or within 1e-4 relative: libm) and the RLS's (bit-identical).
#   run_firmware_test.sh cost <src-dir> <out-dir> <config>:<max-insn>:<max-mean-insn>:<max-stack-bytes>...
#       cross-compile the harness with -DLASH_FW_STEP_COST (firmware/step_cost.hpp), which runs the whole
#       paper experiment (40000 samples = 20 s at 2 kHz) once per configuration (the default law, every
#       other friction kind, the backlash inverses: firmware/harness.cpp, run_cost_cases), run it once
#       under qemu -icount shift=10, and check each configuration's exact instruction count of the worst
#       step, its mean instruction count and its stack use against its budgets. A configuration measured without a budget, or a
#       budget without a measurement, fails. The static -fstack-usage figures are printed too.
set -uo pipefail
mode=$1 src=$2 out=$3
SKIP=77
CFLAGS=(-std=c++17 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -Os -ffp-contract=off
        -ffreestanding -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections
        -Wall -Wextra -Wdouble-promotion -Wconversion -Werror -I"$src/include" -DLASH_FW_SEMIHOSTING)
# Linked with the C driver (arm-none-eabi-gcc): nothing of libstdc++ is linked, only its headers are
# used, so the Debian package libstdc++-arm-none-eabi-dev (headers, 17 MB) suffices; newlib-nano
# provides libm and memcpy.
LDFLAGS=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -nostartfiles --specs=nano.specs
         --specs=nosys.specs -T "$src/firmware/mps2_an386.ld" -Wl,--gc-sections)
case "$mode" in
cross)
  for t in arm-none-eabi-g++ arm-none-eabi-gcc arm-none-eabi-size arm-none-eabi-nm; do
    command -v "$t" >/dev/null || { echo "SKIP: $t not found (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"; exit $SKIP; }
  done
  mkdir -p "$out"
  if ! printf '#include <array>\n#include <cmath>\nint f(float x) { return std::array<float, 1>{std::tanh(x)}[0] > 0; }\n' |
       arm-none-eabi-g++ "${CFLAGS[@]}" -x c++ -c - -o "$out/probe.o" 2>"$out/probe.log"; then
    echo "SKIP: arm-none-eabi C++ headers or newlib missing (apt-get install libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev):"
    cat "$out/probe.log"
    exit $SKIP
  fi
  echo "arm-none-eabi-g++ $(arm-none-eabi-g++ -dumpversion); flags: ${CFLAGS[*]}"
  arm-none-eabi-g++ "${CFLAGS[@]}" -c "$src/firmware/harness.cpp" -o "$out/harness.o" &&
    arm-none-eabi-g++ "${CFLAGS[@]}" -c "$src/firmware/startup_cortex_m.cpp" -o "$out/startup.o" ||
    { echo "FAIL: cross-compilation"; exit 1; }
  arm-none-eabi-gcc "${LDFLAGS[@]}" "$out/harness.o" "$out/startup.o" -lm -Wl,-Map="$out/harness.map" \
      -o "$out/harness.elf" || { echo "FAIL: link"; exit 1; }
  arm-none-eabi-size "$out/harness.elf"
  nm_out=$(arm-none-eabi-nm --size-sort -S -C "$out/harness.elf")
  size_of() {  # sum of the sizes (hex, column 2) of the symbols whose line contains $1
    local total=0 line sz
    while IFS= read -r line; do
      [[ "$line" == *"$1"* ]] || continue
      sz=$(awk '{ print $2 }' <<<"$line")
      total=$((total + 16#$sz))
    done <<<"$nm_out"
    echo "$total"
  }
  # step() holds the default-configuration copy of the step inline and calls step_generic() (the same
  # code reading the configuration at run time) for any other configuration: both count.
  step=$(size_of "RealtimeCompensator<float>::step(")
  [[ "$step" -gt 0 ]] || step=$(size_of "lash_fw_step")  # fully inlined into the wrapper
  generic=$(size_of "RealtimeCompensator<float>::step_generic(")
  wrap=$(size_of "lash_fw_step")
  libm=0
  for f in tanhf expm1f expf; do libm=$((libm + $(size_of " $f"))); done
  conf=$(size_of "RealtimeCompensator<float>::configure(")
  zoh=$(size_of "zoh_second_order<float>")
  echo "$nm_out" | grep -E "RealtimeCompensator|lash_fw_step|zoh_second|tanhf|expm1f|expf|validate" || true
  # Everything a root function can execute: the functions reachable from it by calls (bl / b.w to a
  # symbol start), with their nm sizes. For step(): the helpers -Os keeps out of line (fast_tanh,
  # next, ...), the cold fault paths and any libm function.
  disasm=$(arm-none-eabi-objdump -d -C "$out/harness.elf")
  reachable() {  # the functions reachable from the symbols whose names start with any of "$@"
    awk -v roots="$(printf '%s\n' "$@")" '
      /^[0-9a-f]+ <.*>:$/ { fn = substr($0, index($0, "<") + 1); sub(/>:$/, "", fn); all[fn] = 1; next }
      fn != "" && /\t(bl|b\.w|b)\t/ && /<.*>$/ {
        t = substr($0, index($0, "<") + 1); sub(/>$/, "", t)
        if (t !~ /\+0x[0-9a-f]+$/) edge[fn] = edge[fn] "\n" t }
      END {
        n = 0; nr = split(roots, r, "\n")
        for (f in all) for (k = 1; k <= nr; k++) if (r[k] != "" && index(f, r[k]) == 1 && !(f in seen)) { q[n++] = f; seen[f] = 1 }
        for (i = 0; i < n; i++) { m = split(edge[q[i]], ts, "\n"); for (j = 1; j <= m; j++) if (ts[j] != "" && !(ts[j] in seen)) { seen[ts[j]] = 1; q[n++] = ts[j] } }
        for (i = 0; i < n; i++) print q[i] }' <<<"$disasm"
  }
  size_sum() {  # the sum of the nm sizes of the functions named on stdin, one a line
    local total=0 f sz
    while IFS= read -r f; do
      [[ -n "$f" ]] || continue
      sz=$(awk -v f="$f" '{ line = $0; sub(/^[0-9a-f]+ [0-9a-f]+ [A-Za-z] /, "", line); if (line == f) { print $2; exit } }' <<<"$nm_out")
      [[ -n "$sz" ]] && total=$((total + 16#$sz))
    done
    echo "$total"
  }
  closure=$(reachable "lash::RealtimeCompensator<float>::step(" "lash::RealtimeCompensator<float>::step_generic(")
  total=$(size_sum <<<"$closure")
  echo "functions reachable from step():"; sed 's/^/  /' <<<"$closure"
  echo "CODE SIZE (Cortex-M4F, -Os): step() ${step} B + step_generic() ${generic} B (+ wrapper ${wrap} B)," \
       "libm (tanhf, expm1f, expf): ${libm} B in the image; step total (all reachable functions) ${total} B;" \
       "configure(): $([[ $conf -gt 0 ]] && echo "$conf B" || echo "inlined into its caller") + zoh_second_order ${zoh} B"
  echo "$step $generic $total" >"$out/step_size.txt"
  # The friction RLS: lash_fw_rls_update() wraps FrictionRls<float>::update(); what -Os keeps out of
  # line of it (update_block) is reachable from the wrapper.
  rls_closure=$(reachable "lash_fw_rls_update")
  rls_total=$(size_sum <<<"$rls_closure")
  echo "$nm_out" | grep -E "FrictionRls|lash_fw_rls_update" || true
  echo "functions reachable from lash_fw_rls_update():"; sed 's/^/  /' <<<"$rls_closure"
  echo "CODE SIZE (Cortex-M4F, -Os): FrictionRls<float>::update() total (all reachable functions, wrapper" \
       "included) ${rls_total} B"
  echo "$rls_total" >"$out/rls_size.txt"
  ;;
qemu)
  host=$4
  command -v qemu-system-arm >/dev/null || { echo "SKIP: qemu-system-arm not found (apt-get install qemu-system-arm)"; exit $SKIP; }
  [[ -f "$out/harness.elf" ]] || { echo "SKIP: $out/harness.elf missing (cross build skipped or failed)"; exit $SKIP; }
  qemu-system-arm -M help | grep -q '^mps2-an386' || { echo "SKIP: this qemu has no mps2-an386 board"; exit $SKIP; }
  # semihosting output goes to qemu's stderr
  target=$(timeout 120 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none \
           -semihosting-config enable=on,target=native -kernel "$out/harness.elf" 2>&1)
  rc=$?
  echo "target: $target (exit $rc)"
  [[ $rc -eq 0 ]] || { echo "FAIL: the harness failed on the target"; exit 1; }
  hostline=$("$host") || { echo "FAIL: host harness failed"; exit 1; }
  echo "host:   $hostline"
  get() { sed -n "s/.*$1=\([^ ]*\).*/\1/p" <<<"$2"; }
  # The RLS: no libm in its sequence or its update (sqrt is correctly rounded): bit-identical.
  trls=$(get theta_hex "$target") hrls=$(get theta_hex "$hostline")
  if [[ -z "$trls" || "$trls" != "$hrls" ]]; then
    echo "FAIL: RLS estimates differ (target theta_sum $(get theta_sum "$target") $trls, host $(get theta_sum "$hostline") $hrls)"
    exit 1
  fi
  echo "MATCH: RLS estimates bit-identical on Cortex-M4F (qemu) and host (theta_hex $trls)"
  # A checksum of runs that call libm (tanhf, expf, expm1f, powf: newlib vs glibc may differ by an
  # ulp): bit-identical, or within 1e-4 relative. $1 = key prefix (<prefix>_hex, <prefix>_sum), $2 = label.
  match_sum() {
    local t h ts hs
    t=$(get "$1_hex" "$target") h=$(get "$1_hex" "$hostline")
    if [[ -n "$t" && "$t" == "$h" ]]; then
      echo "MATCH: $2 checksum bit-identical on Cortex-M4F (qemu) and host ($t)"
      return 0
    fi
    ts=$(get "$1_sum" "$target") hs=$(get "$1_sum" "$hostline")
    if [[ -n "$ts" ]] && awk -v a="$ts" -v b="$hs" 'BEGIN { d = a - b; if (d < 0) d = -d; m = (b < 0 ? -b : b); exit !(d <= 1e-4 * m) }'; then
      echo "MATCH: $2 checksum within 1e-4 relative (target $ts, host $hs; bits $t vs $h)"
      return 0
    fi
    echo "FAIL: $2 checksums differ (target $ts $t, host $hs $h)"
    exit 1
  }
  match_sum standstill "standstill-mode"
  match_sum friction "friction-slot"  # the friction slot's alternatives (lugre, friedland_park)
  match_sum drive "drive-method"  # the drive-firmware friction methods (feedforward, karnopp, dob)
  match_sum inverse "backlash-inverse"  # the backlash inverses (inverse, smooth_inverse)
  tb=$(get bits "$target") hb=$(get bits "$hostline")
  if [[ -n "$tb" && "$tb" == "$hb" ]]; then
    echo "MATCH: float checksum bit-identical on Cortex-M4F (qemu) and host ($tb)"
    exit 0
  fi
  # libm (newlib vs glibc tanhf/expf) may differ by an ulp: accept 1e-4 relative on the checksum.
  tc=$(get checksum "$target") hc=$(get checksum "$hostline")
  if awk -v a="$tc" -v b="$hc" 'BEGIN { d = a - b; if (d < 0) d = -d; m = (b < 0 ? -b : b); exit !(d <= 1e-4 * m) }'; then
    echo "MATCH: float checksum within 1e-4 relative (target $tc, host $hc; bits $tb vs $hb)"
    exit 0
  fi
  echo "FAIL: checksums differ (target $tc, host $hc)"
  exit 1
  ;;
cost)
  shift 3
  [[ $# -gt 0 ]] || { echo "usage: $0 cost <src-dir> <out-dir> <config>:<max-insn>:<max-mean-insn>:<max-stack-bytes>..."; exit 2; }
  for t in arm-none-eabi-g++ arm-none-eabi-gcc qemu-system-arm; do
    command -v "$t" >/dev/null || { echo "SKIP: $t not found"; exit $SKIP; }
  done
  [[ -f "$out/harness.elf" ]] || { echo "SKIP: $out/harness.elf missing (cross build skipped or failed)"; exit $SKIP; }
  qemu-system-arm -M help | grep -q '^mps2-an386' || { echo "SKIP: this qemu has no mps2-an386 board"; exit $SKIP; }
  c="$out/cost"
  mkdir -p "$c"
  COST=(-DLASH_FW_STEP_COST -DLASH_FW_SAMPLES=40000 -DLASH_FW_ICOUNT_SHIFT=10)
  (cd "$c" && arm-none-eabi-g++ "${CFLAGS[@]}" "${COST[@]}" -fstack-usage -c "$src/firmware/harness.cpp" -o harness.o &&
     arm-none-eabi-g++ "${CFLAGS[@]}" "${COST[@]}" -c "$src/firmware/startup_cortex_m.cpp" -o startup.o) ||
    { echo "FAIL: cross-compilation (cost build)"; exit 1; }
  arm-none-eabi-gcc "${LDFLAGS[@]}" "$c/harness.o" "$c/startup.o" -lm -o "$c/harness_cost.elf" ||
    { echo "FAIL: link (cost build)"; exit 1; }
  echo "static stack (-fstack-usage, bytes) of the step's functions:"
  grep -E "step|lash_fw_step|fast_tanh|next" "$c/harness.su" | sed 's/^/  /' || true
  # One run measures every configuration in turn (firmware/harness.cpp, run_cost_cases).
  result=$(timeout 600 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none \
           -icount shift=10 -semihosting-config enable=on,target=native -kernel "$c/harness_cost.elf" 2>&1)
  rc=$?
  echo "$result"
  [[ $rc -eq 0 ]] || { echo "FAIL: the cost harness failed on the target (exit $rc)"; exit 1; }
  fail=0
  declare -A budget_insn budget_mean budget_stack
  for b in "$@"; do
    IFS=: read -r name bi bm bs <<<"$b"
    [[ "$bi" =~ ^[0-9]+$ && "$bm" =~ ^[0-9]+$ && "$bs" =~ ^[0-9]+$ ]] ||
      { echo "FAIL: budget '$b': expected <config>:<max-insn>:<max-mean-insn>:<max-stack-bytes>"; exit 2; }
    budget_insn[$name]=$bi budget_mean[$name]=$bm budget_stack[$name]=$bs
  done
  printf 'STEP COST (Cortex-M4F, -Os, qemu -icount, 40000 steps each):\n'
  printf '  %-16s %8s %8s %8s %10s %8s   %s\n' config insn_min insn_mean insn_max max_after1 stack 'budgets (max/mean/stack)'
  seen=()
  while IFS= read -r line; do
    [[ "$line" == "lash-fw-cost "* ]] || continue
    get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$line"; }
    name=$(get config) samples=$(get samples) calib=$(get calibration) imax=$(get insn_max) imean=$(get insn_mean)
    imin=$(get insn_min) irun=$(get insn_max_running) stack=$(get stack_max)
    seen+=("$name")
    printf '  %-16s %8s %8s %8s %10s %8s   %s\n' "$name" "$imin" "$imean" "$imax" "$irun" "$stack" \
           "${budget_insn[$name]:-none}/${budget_mean[$name]:-none}/${budget_stack[$name]:-none}"
    [[ "$samples" == 40000 ]] || { echo "FAIL: $name: expected 40000 measured steps, got '$samples'"; fail=1; }
    [[ "$calib" == 1000 ]] || { echo "FAIL: $name: calibration: 1000 nops counted as '$calib' (the count is not exact)"; fail=1; }
    if [[ -z "${budget_insn[$name]:-}" ]]; then
      echo "FAIL: $name: measured but no budget given (tests/firmware.cmake, LASH_FW_STEP_BUDGETS)"; fail=1; continue
    fi
    [[ "$imax" -le "${budget_insn[$name]}" ]] ||
      { echo "FAIL: $name: worst step $imax instructions > budget ${budget_insn[$name]}"; fail=1; }
    [[ "$imean" -le "${budget_mean[$name]}" ]] ||
      { echo "FAIL: $name: mean step $imean instructions > budget ${budget_mean[$name]}"; fail=1; }
    [[ "$stack" -le "${budget_stack[$name]}" ]] ||
      { echo "FAIL: $name: step stack $stack B > budget ${budget_stack[$name]} B"; fail=1; }
  done <<<"$result"
  for name in "${!budget_insn[@]}"; do
    [[ " ${seen[*]} " == *" $name "* ]] || { echo "FAIL: $name: budget given but not measured"; fail=1; }
  done
  exit $fail
  ;;
*)
  echo "usage: $0 cross|qemu|cost <src-dir> <out-dir> [host-harness | <config>:<max-instructions>:<max-stack-bytes>...]"
  exit 2
  ;;
esac
