#!/usr/bin/env python3
"""Which start pitch lets the tracker explain a video's frames best.

2-D landmarks hold a head's pitch weakly: where a detector puts the jaw, nose
tip and chin decides it (docs/TRACKING.md, "The automatic start's pitch,
three more tries"). The frames themselves say more once the head turns: a
mesh tilted the wrong way warps the face wrongly as it yaws, and the
tracker's confidence (1 − its normalized residual) falls. This tracks VIDEO
from starts fitted with the pitch held at each candidate (cca-track --init
auto --init-pitch C --init-pitch-sigma HOLD, the rest of the start fitted to
the landmarks as usual), averages the confidence over the frames, and reports
the candidate with the highest, refined by a parabola through it and its
neighbours. When the best candidate lies at an end of the grid, the peak is
beyond it, and the search goes on outward a step at a time (up to --extend
steps) until a candidate scores lower.

It needs head motion: on 12 synthetic sequences with ±35° of yaw it found
the true pitch within 1.4°; with small motion (yaw within ±10°) it was off by
up to 6° (docs/TRACKING.md, "The pitch by appearance"). On faces of their own
shape, where plain --init auto started up to 12° off, it was within 7° on
all 12 and within 2.7° on 10 ("Faces of their own shape"). It needs the
whole video first, so it serves files, not live sources.

Usage: scripts/pitch_by_appearance.py VIDEO [--build build | --cca-track EXE]
       [--around DEG] [--span 12] [--step 3] [--extend 8] [--hold 0.2]
       [--json OUT.json] [--track-flags "..."]
"""

import argparse
import csv
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile


def fail(message):
    print(f"pitch_by_appearance: error: {message}", file=sys.stderr)
    sys.exit(1)


def track(cca_track, video, out_csv, flags):
    """Runs cca-track; returns the rows of its TRACK.csv (face 0)."""
    command = [cca_track, video, "--init", "auto", "--out", out_csv] + flags
    run = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        lines = run.stderr.strip().splitlines()
        fail(f"cca-track failed (exit {run.returncode}): {lines[-1] if lines else 'no message'}\n  {' '.join(command)}")
    with open(out_csv, newline="") as f:
        rows = [row for row in csv.DictReader(f) if row.get("face_id", "0") == "0"]
    if not rows:
        fail(f"cca-track wrote no rows for {video}")
    return rows


def summary(rows):
    confidence = [float(r["confidence"]) for r in rows]
    return {
        "start_pitch_deg": float(rows[0]["pose_Rx"]),
        "mean_confidence": sum(confidence) / len(confidence),
        "frames": len(rows),
        "frames_lost": sum(1 for r in rows if r["success"] == "0"),
    }


def refine(centres, scores, best):
    """The vertex of the parabola through the best candidate and its neighbours (None at an edge)."""
    if best == 0 or best == len(centres) - 1:
        return None
    (x0, x1, x2), (y0, y1, y2) = centres[best - 1:best + 2], scores[best - 1:best + 2]
    denominator = (x0 - x1) * (x0 - x2) * (x1 - x2)
    a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denominator
    b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / denominator
    return -b / (2 * a) if a < 0 else x1


def yaw_p95(rows):
    yaws = sorted(abs(float(r["pose_Ry"])) for r in rows)
    return yaws[min(len(yaws) - 1, int(0.95 * len(yaws)))]


def main():
    parser = argparse.ArgumentParser(
        description="Finds the start pitch under which cca-track explains VIDEO's frames best (the tracker's mean "
        "confidence over candidate pitches, each start otherwise fitted to the landmarks as --init auto does).")
    parser.add_argument("video", help="the video file, image folder or pattern to track (not a live source: "
                        "every candidate tracks it whole)")
    parser.add_argument("--build", default="build", help="build folder holding tools/cca-track/cca-track")
    parser.add_argument("--cca-track", help="the cca-track to run (default: the one in --build)")
    parser.add_argument("--around", type=float, help="the search's centre in degrees (default: the pitch of "
                        "plain --init auto)")
    parser.add_argument("--span", type=float, default=12.0, help="candidates from --around - SPAN to + SPAN")
    parser.add_argument("--step", type=float, default=3.0, help="degrees between candidates")
    parser.add_argument("--extend", type=int, default=8,
                        help="steps the search may go on beyond the grid's end while the best candidate is there "
                        "(0: none)")
    parser.add_argument("--hold", type=float, default=0.2,
                        help="--init-pitch-sigma while a candidate is tried, in degrees")
    parser.add_argument("--json", help="also write the figures to this JSON file")
    parser.add_argument("--track-flags", default="", help="more cca-track options for every run (one string)")
    args = parser.parse_args()
    if not (args.step > 0 and args.span >= args.step and args.hold > 0 and args.extend >= 0):
        parser.error("--step and --hold must be positive, --span at least --step and --extend not negative")
    if "%" not in args.video and not os.path.exists(args.video):
        fail(f"no such video: {args.video}")
    cca_track = args.cca_track or os.path.join(args.build, "tools", "cca-track", "cca-track")
    if not os.access(cca_track, os.X_OK):
        fail(f"no cca-track at {cca_track} (build it first: scripts/setup.sh)")
    if args.json and not os.access(os.path.dirname(os.path.abspath(args.json)), os.W_OK):
        fail(f"cannot write {args.json}: its folder does not exist or is not writable")
    flags = shlex.split(args.track_flags)

    with tempfile.TemporaryDirectory(prefix="pitch_by_appearance.") as scratch:
        print("pitch_by_appearance: plain --init auto", file=sys.stderr)
        free_rows = track(cca_track, args.video, os.path.join(scratch, "free.csv"), flags)
        free = summary(free_rows)
        around = free["start_pitch_deg"] if args.around is None else args.around
        count = int(math.floor(args.span / args.step + 1e-9))
        grid = [around + args.step * k for k in range(-count, count + 1)]
        tried = 0

        def candidate(centre, progress):
            nonlocal tried
            print(f"pitch_by_appearance: {progress}: pitch {centre:+.1f} deg", file=sys.stderr)
            held = flags + ["--init-pitch", f"{centre:.4f}", "--init-pitch-sigma", f"{args.hold}"]
            tried += 1
            return {"centre_deg": centre, **summary(track(cca_track, args.video,
                                                          os.path.join(scratch, f"c{tried}.csv"), held))}

        candidates = [candidate(centre, f"{i + 1}/{len(grid)}") for i, centre in enumerate(grid)]
        for extension in range(args.extend):
            best = max(range(len(candidates)), key=lambda i: candidates[i]["mean_confidence"])
            if 0 < best < len(candidates) - 1:
                break
            outward = candidates[best]["centre_deg"] + (args.step if best else -args.step)
            if abs(outward) > 90.0:  # cca-track's --init-pitch range
                break
            found = candidate(outward, f"beyond the grid, {extension + 1} of at most {args.extend}")
            candidates = candidates + [found] if best else [found] + candidates

    centres = [c["centre_deg"] for c in candidates]
    scores = [c["mean_confidence"] for c in candidates]
    best = max(range(len(scores)), key=scores.__getitem__)
    refined = refine(centres, scores, best)
    p95 = yaw_p95(free_rows)
    print(f"plain --init auto: start pitch {free['start_pitch_deg']:+.2f} deg, mean confidence "
          f"{free['mean_confidence']:.4f}, {free['frames_lost']} of {free['frames']} frames lost")
    print("pitch (deg)  start pitch  mean confidence  frames lost")
    for c, mark in zip(candidates, ["  <- best" if i == best else "" for i in range(len(candidates))]):
        print(f"{c['centre_deg']:+11.1f}  {c['start_pitch_deg']:+11.2f}  {c['mean_confidence']:15.4f}  "
              f"{c['frames_lost']:11d}{mark}")
    if refined is None:
        print(f"best at the edge of the search ({centres[best]:+.1f} deg): widen --span, move --around or "
              "raise --extend")
        answer = centres[best]
    else:
        answer = refined
        print(f"pitch by appearance: {answer:+.1f} deg (best candidate {centres[best]:+.1f}, parabola through its "
              f"neighbours)")
    if p95 < 15.0:
        print(f"note: the head turns little (95% of frames within {p95:.1f} deg of yaw); with small motion the "
              "answer was up to 6 deg off on synthetic sequences")
    if refined is not None:
        print(f"to track from it: cca-track {args.video} --init auto --init-pitch {answer:.1f} "
              f"--init-pitch-sigma {args.hold}")
    if args.json:
        figures = {"video": args.video, "plain": free, "candidates": candidates, "best_deg": centres[best],
                   "pitch_deg": answer, "at_edge": refined is None, "yaw_p95_deg": p95}
        partial = args.json + ".partial"
        try:
            with open(partial, "w") as f:
                json.dump(figures, f, indent=1)
                f.write("\n")
            os.replace(partial, args.json)
        except OSError as e:
            fail(f"cannot write {args.json}: {e.strerror}")


if __name__ == "__main__":
    main()
