#!/usr/bin/env bash
# The host emulation test (docs/determinism.md): on one machine, stands in for hosts with other
# CPUs. It runs bench/suites/host_emulation.yaml (the maze, every planner) and
# host_emulation_mesh.yaml (a COLLADA mesh world) as this host runs them, then again with Embree's
# kernels forced to each ISA this CPU has (PEACOCK_EMBREE_ISA), with glibc's libm variants
# masked (GLIBC_TUNABLES), and with both at once (an x86-64-v1 host), and requires every result
# to be identical: status, every metric and the map hash (suite compare --exact).
# First it proves each forcing reaches its target, so the test cannot pass by forcing nothing:
# Embree's banner must show the forced ISA, Embree's own float kernels must give other hits
# under some forcing, and glibc's own sin, exp, pow, ... other bits under the mask; the
# harness's probe hashes must not move. Exits 1 on a difference. Usage:
#   scripts/host_emulation.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$root/build"}
bench="$build_dir/peacock-bench"
out="$build_dir/host_emulation"
rm -rf "$out"
mkdir -p "$out"
fail() { echo "host_emulation: FAIL: $*" >&2; exit 1; }

# The ISAs of Embree 3's kernels this CPU can run (its AVX2 kernels need FMA, BMI1/2, LZCNT;
# its AVX-512 ones the SKX set).
cpu_flags=" $(grep -m1 '^flags' /proc/cpuinfo | cut -d: -f2) "
has() { for f in "$@"; do [[ $cpu_flags == *" $f "* ]] || return 1; done; }
isas=(sse2)
has sse4_2 popcnt && isas+=(sse4.2)
has sse4_2 avx && isas+=(avx)
has avx avx2 fma bmi1 bmi2 abm && isas+=(avx2)
has avx2 avx512f avx512dq avx512cd avx512bw avx512vl && isas+=(avx512)
glibc_mask="glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F"

probe() { env "$@" "$bench" host --probe; }
# (awk reads to the end: an early exit would fail the writer under pipefail.)
field() { awk -v key="$1: " 'index($0, key) == 1 && !done { print substr($0, length(key) + 1); done = 1 }'; }
embree_config_isa() {  # the ISA line of the banner's Config block
  local banner
  banner=$(env PEACOCK_EMBREE_VERBOSE=1 "$@" "$bench" host --probe)
  awk '/^    ISA     :/ && !done { sub(/^    ISA     :/, ""); print; done = 1 }' <<<"$banner"
}

reference=$(probe)
echo "host_emulation: this host: $(field cpu_model <<<"$reference"), $(field isa_level <<<"$reference"); Embree ISAs: ${isas[*]}"
ref_exact=$(field embree_exact_hash <<<"$reference")
ref_libm=$(field libm_process_hash <<<"$reference")
[[ $(field libm <<<"$reference") == pinned* ]] || fail "libm is not pinned: $(field libm <<<"$reference")"

# 1. Each forcing reaches its target.
declare -A seen_config seen_native
for isa in "${isas[@]}"; do
  config=$(embree_config_isa PEACOCK_EMBREE_ISA="$isa")
  [[ -n $config ]] || fail "no Embree banner for isa=$isa"
  [[ -z ${seen_config[$config]:-} ]] || fail "isa=$isa selects the same Embree ISA as isa=${seen_config[$config]}"
  seen_config[$config]=$isa
  result=$(probe PEACOCK_EMBREE_ISA="$isa")
  [[ $(field embree_isa <<<"$result") == "$isa" ]] || fail "isa=$isa is not recorded"
  [[ $(field embree_exact_hash <<<"$result") == "$ref_exact" ]] || fail "EmbreeScene's hits moved with isa=$isa"
  seen_native[$(field embree_native_hash <<<"$result")]=$isa
  echo "host_emulation: isa=$isa: Embree config ISA:$config; native hits $(field embree_native_hash <<<"$result"); EmbreeScene hits unchanged"
done
# Embree's kernels with and without FMA round differently (SSE2, SSE4.2 and AVX agree here):
# on a CPU with AVX2 some forcing must change Embree's own hits.
if [[ " ${isas[*]} " == *" avx2 "* ]]; then
  ((${#seen_native[@]} > 1)) || fail "Embree's own kernels gave the same hits under every forced ISA"
fi
masked=$(probe GLIBC_TUNABLES="$glibc_mask")
[[ $(field libm_process_hash <<<"$masked") == "$ref_libm" ]] || fail "the pinned libm moved under $glibc_mask"
if has fma; then
  [[ $(field libm_glibc_hash <<<"$masked") != $(field libm_glibc_hash <<<"$reference") ]] ||
    fail "$glibc_mask did not change glibc's libm results on an FMA host"
  echo "host_emulation: $glibc_mask: glibc's libm gives other bits; the pinned libm does not"
else
  echo "host_emulation: no FMA on this CPU: glibc already runs its SSE2 variants"
fi

# 2. The same results under every forcing, on the maze (every planner) and on a mesh world.
forcings=()
for isa in "${isas[@]}"; do forcings+=("PEACOCK_EMBREE_ISA=$isa"); done
forcings+=("GLIBC_TUNABLES=$glibc_mask" "PEACOCK_EMBREE_ISA=sse2 GLIBC_TUNABLES=$glibc_mask")
status=0
for suite_name in host_emulation host_emulation_mesh; do
  suite="$root/bench/suites/$suite_name.yaml"
  "$bench" suite run "$suite" --out "$out/$suite_name/reference" -j "$(nproc)" \
    >"$out/$suite_name.reference.log"
  "$bench" suite baseline "$out/$suite_name/reference" --out "$out/$suite_name/reference.json" \
    >/dev/null
  for forcing in "${forcings[@]}"; do
    name=$(tr ' =,.' '____' <<<"$forcing")
    read -r -a assignments <<<"$forcing"
    env "${assignments[@]}" "$bench" suite run "$suite" --out "$out/$suite_name/$name" \
      -j "$(nproc)" >"$out/$suite_name.$name.log"
    if env "${assignments[@]}" "$bench" suite compare "$out/$suite_name/$name" \
      "$out/$suite_name/reference.json" --exact >"$out/$suite_name.$name.compare"; then
      echo "host_emulation: $suite_name, $forcing: $(tail -n 1 "$out/$suite_name.$name.compare")"
    else
      echo "host_emulation: $suite_name, $forcing: DIFFERENT results:" >&2
      cat "$out/$suite_name.$name.compare" >&2
      status=1
    fi
  done
done
((status == 0)) || fail "results depend on the host"
echo "host_emulation: identical results under ${#forcings[@]} forced hosts"
