#!/usr/bin/env bash
# The main job on the bundled example: a synthetic talking head with exact
# ground truth is rendered, tracked and scored; the overlay shows the tracked
# mesh. Then the paper's talking-face video (../shared/data or data/) is
# tracked whole from --init auto, plotted (pose and animation units against
# time, blink count) and compared with dlib's landmarks. Outputs go to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${CCA_BUILD_DIR:-build}/tools
out=out/demo

# The tools find the model themselves (src/model/model_locator.h); this only
# says what to do before anything starts when there is none.
if [[ -z ${CCA_CANDIDE_MODEL:-} && ! -f ../shared/data/candide3.wfm && ! -f data/candide3.wfm ]]; then
  echo "demo: error: no Candide-3 model (candide3.wfm) in ../shared/data/ or data/; run scripts/fetch_model.sh (scripts/setup.sh does) or set CCA_CANDIDE_MODEL to the file" >&2
  exit 1
fi
if [[ ! -x $bin/cca-track/cca-track ]]; then
  echo "demo: error: no $bin/cca-track/cca-track; build first with scripts/setup.sh (or set CCA_BUILD_DIR)" >&2
  exit 1
fi
mkdir -p "$out"

echo "== synthetic sequence (300 frames, ±20° yaw, H.264)" >&2
"$bin/cca-synth/cca-synth" --out "$out/synth" --frames 300 --max-yaw 20 --seed 1
"$bin/cca-track/cca-track" "$out/synth/video.mp4" --init "$out/synth/init.json" --out "$out/synth-track.csv"
"$bin/cca-eval/cca-eval" "$out/synth-track.csv" "$out/synth/truth.csv" | tee "$out/synth-eval.txt"
"$bin/cca-synth/cca-synth" overlay "$out/synth/video.mp4" "$out/synth-track.csv" "$out/synth-overlay.mp4" \
  --png-every 100 --png-dir "$out/synth-png"

# The paper's video: ../shared/data beside the checkout, or data/ where
# scripts/setup.sh fetched it. All 4998 frames, initialized by the detector.
video=""
for candidate in ../shared/data/talking-face-franck.webm data/talking-face-franck.webm; do
  if [[ -f $candidate ]]; then video=$candidate; break; fi
done
if [[ -n $video ]]; then
  echo "== the paper's talking face ($video), all frames, --init auto" >&2
  "$bin/cca-track/cca-track" "$video" --init auto --out "$out/franck-track.csv" --overlay "$out/franck-overlay.mp4"
  # Agreement with dlib's landmarks on every frame (docs/TALKING-FACE.md); needs a build with dlib.
  dlib=(--dlib "$out/franck-agreement.csv")
  if ! "$bin/cca-landmarks/cca-landmarks" "$video" "$out/franck-track.csv" --out "$out/franck-agreement.csv" \
    --json "$out/franck-agreement.json"; then
    echo "demo: no agreement with dlib's landmarks (see the line above)" >&2
    dlib=()
  fi
  scripts/plot_track.py "$out/franck-track.csv" --title "talking face (franck), --init auto" "${dlib[@]}" \
    --pose "$out/franck-pose.png" --units "$out/franck-animation.png" --eyes "$out/franck-eyes.png" \
    --blinks "$out/franck-blinks.json"
else
  echo "== no talking-face video in ../shared/data or data/ (scripts/setup.sh fetches it): skipped" >&2
fi
echo "demo outputs in $out/" >&2
