#!/usr/bin/env bash
# The main job on the bundled example: a synthetic talking head with exact
# ground truth is rendered, tracked and scored; the overlay shows the tracked
# mesh. With the paper's video at ../shared/data, its first 500 frames are
# tracked too. Outputs go to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${CCA_BUILD_DIR:-build}/tools
out=out/demo
mkdir -p "$out"

echo "== synthetic sequence (300 frames, ±20° yaw, H.264)" >&2
"$bin/cca-synth/cca-synth" --out "$out/synth" --frames 300 --max-yaw 20 --seed 1
"$bin/cca-track/cca-track" "$out/synth/video.mp4" --init "$out/synth/init.json" --out "$out/synth-track.csv"
"$bin/cca-eval/cca-eval" "$out/synth-track.csv" "$out/synth/truth.csv" | tee "$out/synth-eval.txt"
"$bin/cca-synth/cca-synth" overlay "$out/synth/video.mp4" "$out/synth-track.csv" "$out/synth-overlay.mp4" \
  --png-every 100 --png-dir "$out/synth-png"

video=../shared/data/talking-face-franck.webm
if [[ -f $video ]]; then
  echo "== the paper's talking face, first 500 frames" >&2
  "$bin/cca-track/cca-track" "$video" --init docs/examples/franck-init.json --out "$out/franck-track.csv" --frames 500
  "$bin/cca-synth/cca-synth" overlay "$video" "$out/franck-track.csv" "$out/franck-overlay.mp4" \
    --png-every 100 --png-dir "$out/franck-png"
fi
echo "demo outputs in $out/" >&2
