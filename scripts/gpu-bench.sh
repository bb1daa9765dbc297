#!/usr/bin/env bash
# One command for a machine with a Vulkan GPU: builds what it needs, runs the
# Vulkan backend tests on that device (validation on, every message a
# failure), then cca-bench at 1, 64, 1024 and 4096 streams on it, and writes
# the JSON records and the throughput plot, named after the device.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: scripts/gpu-bench.sh [--device NAME] [--streams LIST] [--frames N] [--out DIR] [--skip-tests] [--no-build]

  --device NAME   Vulkan device index or name substring (default: the best
                  device: discrete > integrated > CPU); --device llvmpipe
                  runs it on lavapipe, as CI does to keep this script working
  --streams LIST  stream counts (default 1,64,1024,4096)
  --frames N      timed frames per stream count (default 50)
  --out DIR       where the records and the plot go (default out/gpu-bench)
  --skip-tests    only the benchmark
  --no-build      use the build as it is (CCA_BUILD_DIR, default build/)

Writes DIR/bench-DEVICE.json (cca-bench --json, with host_cpu_us_per_frame),
DIR/throughput-DEVICE.png and DIR/tests-DEVICE.log. Streams share one
trained model (cca-bench --share-training) so that thousands start in
seconds. Needs the build of scripts/setup.sh (or builds build/ itself).
USAGE
}

device="" streams="1,64,1024,4096" frames=50 out="out/gpu-bench" tests=1 build_it=1
while (($#)); do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --device) device="${2:?--device needs a value}"; shift 2 ;;
    --streams) streams="${2:?--streams needs a value}"; shift 2 ;;
    --frames) frames="${2:?--frames needs a value}"; shift 2 ;;
    --out) out="${2:?--out needs a value}"; shift 2 ;;
    --skip-tests) tests=0; shift ;;
    --no-build) build_it=0; shift ;;
    *) echo "gpu-bench.sh: error: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

cd "$(dirname "$0")/.."
build=${CCA_BUILD_DIR:-build}
backend_tests=(backend_device_test backend_shader_test backend_tracking_test backend_batch_test backend_profile_test)
if ((build_it)); then
  [[ -f "$build/CMakeCache.txt" ]] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j "$(nproc)" --target cca-bench "${backend_tests[@]}"
fi
[[ -x "$build/tools/cca-bench/cca-bench" ]] || { echo "gpu-bench.sh: error: no $build/tools/cca-bench/cca-bench (build first)" >&2; exit 1; }
mkdir -p "$out"

# The device's name, as cca-bench reports it, names the files.
probe=$("$build/tools/cca-bench/cca-bench" --backend vulkan ${device:+--device "$device"} --streams 1 --frames 1 \
        --sequence-frames 3 --no-profile --json)
name=$(python3 -c 'import json,sys; print(json.load(sys.stdin)[0]["device"])' <<<"$probe")
tag=$(tr -c 'A-Za-z0-9._-' '_' <<<"$name" | sed 's/_*$//' | cut -c1-60)
echo "gpu-bench.sh: device: $name" >&2

if ((tests)); then
  # The device tests pin lavapipe itself (RunsOnLavapipeWithValidation); elsewhere they run as they are.
  filter='-DeviceTest.RunsOnLavapipeWithValidation'
  log="$out/tests-$tag.log"
  : >"$log"
  for t in "${backend_tests[@]}"; do
    exe=$(find "$build/tests" -name "$t" -type f -perm -u+x | head -1)
    echo "gpu-bench.sh: $t" >&2
    CCA_VK_DEVICE="$device" "$exe" --gtest_filter="$filter" >>"$log" 2>&1 ||
      { echo "gpu-bench.sh: error: $t failed on $name (see $log)" >&2; exit 1; }
  done
fi

json="$out/bench-$tag.json"
"$build/tools/cca-bench/cca-bench" --backend vulkan ${device:+--device "$device"} --streams "$streams" \
  --frames "$frames" --share-training --json >"$json.partial"
mv "$json.partial" "$json"
/usr/bin/python3 scripts/plot_bench.py "$json" --out "$out/throughput-$tag.png"
python3 - "$json" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1])):
    print(f"gpu-bench.sh: {r['streams']:5d} streams: {r['tracked_frames_per_s']:10.0f} tracked frames/s, "
          f"host {r['host_cpu_us_per_frame']:.2f} µs/frame, device {r['device_ms_per_frame']:.3f} ms/batch",
          file=sys.stderr)
PY
echo "gpu-bench.sh: wrote $json and $out/throughput-$tag.png" >&2
