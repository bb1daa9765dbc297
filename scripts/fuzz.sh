#!/usr/bin/env bash
# Builds the libFuzzer targets in tests/fuzz/ with Debian's clang and runs each
# for a fixed time. Exits non-zero on any crash, sanitizer report, leak,
# timeout or out-of-memory. The normal g++/CMake build is not involved.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]

Builds tests/fuzz/fuzz_*.cpp with clang++ -fsanitize=fuzzer,address,undefined
into build-fuzz/ and runs each target for SECONDS_PER_TARGET (default 60)
seconds, starting from the seed corpus in tests/fuzz/corpus/<target>/.
Targets: wfm init_json (default: both).

Each run uses -timeout=5 -rss_limit_mb=2048 -max_len=32768. New inputs go to
build-fuzz/corpus/<target>/ (kept between runs, never into the repo); a
crashing input is written to build-fuzz/artifacts/ and the script exits 1.

Environment:
  FUZZ_EXTRA_SEEDS_WFM        colon-separated files or directories added as
                              seeds for the wfm target, e.g.
                              ../shared/data/candide3.wfm (read only;
                              never copied into the repo)
  FUZZ_EXTRA_SEEDS_INIT_JSON  the same for the init_json target
  CXX_FUZZ                    clang++ to use (default: clang++)

Reproduce a crash:  build-fuzz/fuzz_wfm build-fuzz/artifacts/wfm-crash-...
USAGE
}

seconds=60
targets=()
for arg in "$@"; do
  case "$arg" in
    -h|--help) usage; exit 0 ;;
    wfm|init_json) targets+=("$arg") ;;
    *[!0-9]*|'') echo "fuzz.sh: bad argument '$arg' (see --help)" >&2; exit 2 ;;
    *) seconds="$arg" ;;
  esac
done
((${#targets[@]})) || targets=(wfm init_json)

cd "$(dirname "$0")/.."
source scripts/lib/common.sh
cxx="${CXX_FUZZ:-clang++}"

# Debian 12: clang (14) plus the compiler-rt archives that hold libFuzzer and
# the sanitizer runtimes.
packages=(clang libclang-rt-dev nlohmann-json3-dev libeigen3-dev)
install_missing fuzz.sh "${packages[@]}"

out=build-fuzz
mkdir -p "$out/artifacts"
flags=(-std=c++20 -g -O1 -fno-omit-frame-pointer
       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
       -Isrc -isystem /usr/include/eigen3)

# Sources each target needs (the parser and what it links against).
declare -A sources=(
  [wfm]="tests/fuzz/fuzz_wfm.cpp src/model/wfm_parser.cpp src/model/candide_model.cpp"
  [init_json]="tests/fuzz/fuzz_init_json.cpp src/io/init_json.cpp src/io/atomic_file.cpp"
)

build() {  # Rebuilds build-fuzz/fuzz_<target> when a source or header is newer.
  local target=$1 bin="$out/fuzz_$1" src newest
  # shellcheck disable=SC2086
  newest=$(ls -t ${sources[$target]} src/model/*.h src/io/*.h src/geometry/*.h scripts/fuzz.sh | head -1)
  if [[ -x "$bin" && "$bin" -nt "$newest" ]]; then return; fi
  echo "fuzz.sh: building $bin" >&2
  # shellcheck disable=SC2086
  "$cxx" "${flags[@]}" ${sources[$target]} -o "$bin"
}

seed_dir() {  # Copies extra seed files into one directory libFuzzer can read.
  local target=$1 list=$2 dir="$out/extra-seeds/$1" item
  rm -rf "$dir"; mkdir -p "$dir"
  IFS=: read -r -a items <<<"$list"
  for item in "${items[@]}"; do
    if [[ -d "$item" ]]; then cp -r "$item"/. "$dir"/
    elif [[ -f "$item" ]]; then cp "$item" "$dir"/
    else echo "fuzz.sh: extra seed '$item' not found" >&2; exit 2
    fi
  done
  echo "$dir"
}

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

status=0
summary=()
for target in "${targets[@]}"; do
  build "$target"
  corpus="$out/corpus/$target"
  mkdir -p "$corpus"
  dirs=("$corpus" "tests/fuzz/corpus/$target")
  extra_var="FUZZ_EXTRA_SEEDS_${target^^}"
  if [[ -n "${!extra_var:-}" ]]; then dirs+=("$(seed_dir "$target" "${!extra_var}")"); fi
  log="$out/fuzz_$target.log"
  echo "fuzz.sh: running fuzz_$target for ${seconds}s (log: $log)" >&2
  start=$(date +%s)
  rc=0
  "$out/fuzz_$target" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
    -max_len=32768 -print_final_stats=1 -artifact_prefix="$out/artifacts/$target-" \
    "${dirs[@]}" >"$log" 2>&1 || rc=$?
  elapsed=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  new_units=$(sed -n 's/^stat::new_units_added: *//p' "$log" | tail -1)
  cov0=$(grep -m1 -oE 'INITED cov: [0-9]+' "$log" | grep -oE '[0-9]+$' || true)
  cov1=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+$' || true)
  line="fuzz_$target: ${elapsed}s, ${execs:-?} executions, coverage ${cov0:-?} -> ${cov1:-?} edges, ${new_units:-?} new corpus units, rc=$rc"
  if ((rc != 0)); then
    status=1
    line+="  FAILED"
    echo "---- fuzz_$target failed; last lines of $log:" >&2
    tail -n 40 "$log" >&2
    ls -1 "$out/artifacts/$target-"* 2>/dev/null >&2 || true
  fi
  summary+=("$line")
done

echo "==== fuzz summary (${seconds}s per target)"
printf '%s\n' "${summary[@]}"
exit "$status"
