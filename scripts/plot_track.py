#!/usr/bin/python3
"""Plots a TRACK.csv (docs/CONTRACT.md) against time, like the paper's Figures 3
and 9: the head pose (rx, ry, rz in degrees; tx, ty, tz in model units) and
the animation units, with frames the tracker marked lost (success = 0) shaded.
Counts the blinks the eyes_closed unit shows and writes the count as JSON.

Blink rule: eyes_closed minus its running median over --baseline frames
(centred) is the excursion. A run of consecutive tracked frames whose
excursion exceeds --threshold is one closure; runs separated by fewer than
--gap frames are merged. A closure of at most --max-blink frames is a blink;
a longer one is counted as a long closure, not a blink (the paper's Fig. 9
shows 18 blinks and one long period with the eyes closed). Lost frames never
belong to a closure. With --dlib, dlib's eye opening from cca-landmarks
(eye aspect ratio) is counted the same way, on its relative drop below its
own running median, as an independent count.
"""

import argparse
import csv
import json
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

POSE = [("pose_Rx", "rx (deg)"), ("pose_Ry", "ry (deg)"), ("pose_Rz", "rz (deg)"),
        ("pose_Tx", "tx"), ("pose_Ty", "ty"), ("pose_Tz", "tz")]
UNITS = ["jaw_drop", "upper_lip_raiser", "mouth_stretch", "lip_corner_depressor",
         "brow_lowerer", "outer_brow_raiser", "eyes_closed"]


def read_track(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        needed = ["frame", "timestamp", "success"] + [c for c, _ in POSE] + UNITS
        missing = [c for c in needed if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"{path}: not a TRACK.csv (no column {missing[0]})")
        rows = list(reader)
    if not rows:
        raise ValueError(f"{path}: the track has no frames")
    try:
        return {c: np.array([float(r[c]) for r in rows]) for c in needed}
    except ValueError as e:
        raise ValueError(f"{path}: a cell is not a number ({e})") from None


def running_median(values, window):
    half = window // 2
    padded = np.pad(values, half, mode="edge")
    return np.array([np.median(padded[k:k + window]) for k in range(len(values))])


def closures_in(excursion, valid, threshold, gap, max_blink):
    """Runs of valid frames with excursion > threshold, merged across gaps
    shorter than `gap`: blinks (at most max_blink frames, as their peak frame)
    and long closures (as (first, last))."""
    above = valid & (excursion > threshold)
    runs, start = [], None
    for k, a in enumerate(np.append(above, False)):
        if a and start is None:
            start = k
        elif not a and start is not None:
            if runs and start - runs[-1][1] - 1 < gap:
                runs[-1][1] = k - 1
            else:
                runs.append([start, k - 1])
            start = None
    blinks = [first + int(np.argmax(excursion[first:last + 1])) for first, last in runs if last - first + 1 <= max_blink]
    long_ones = [(first, last) for first, last in runs if last - first + 1 > max_blink]
    return blinks, long_ones


def baseline_of(values, valid, window):
    fill = np.median(values[valid]) if np.any(valid) else 0.0
    return running_median(np.where(valid, values, fill), window)


def read_dlib_eyes(path, frames):
    """dlib's eye opening per frame from cca-landmarks' AGREEMENT.csv (NaN: no face)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if "dlib_eye_opening" not in (reader.fieldnames or []):
            raise ValueError(f"{path}: not an AGREEMENT.csv from cca-landmarks (no column dlib_eye_opening)")
        values = np.array([float(r["dlib_eye_opening"]) for r in reader])
    if len(values) != frames:
        raise ValueError(f"{path}: {len(values)} frames; the track has {frames}")
    return values


def shade_lost(ax, time, success):
    lost = ~success
    start = None
    for k, bad in enumerate(np.append(lost, False)):
        if bad and start is None:
            start = k
        elif not bad and start is not None:
            ax.axvspan(time[start], time[min(k, len(time) - 1)], color="tab:red", alpha=0.2, lw=0.8)
            start = None


def frames_axis(ax, fps):
    """Seconds below, frames on a secondary axis above."""
    top = ax.secondary_xaxis("top", functions=(lambda t: t * fps, lambda f: f / fps))
    top.set_xlabel("frame")


def against_time(track, panels, height):
    """One panel per (column, label) against time, lost frames shaded."""
    time, success = track["timestamp"], track["success"] > 0.5
    fig, axes = plt.subplots(len(panels), 1, figsize=(13, height), sharex=True)
    for ax, (column, label) in zip(axes, panels):
        shade_lost(ax, time, success)
        ax.plot(time, track[column], lw=0.7, color="tab:blue")
        ax.set_ylabel(label, rotation=0, ha="right", va="center")
        ax.grid(alpha=0.3)
    frames_axis(axes[0], fps_of(track))
    axes[-1].set_xlabel("time (s)")
    axes[-1].set_xlim(time[0], time[-1])
    return fig, axes


def plot_pose(track, title, path):
    fig, _ = against_time(track, POSE, 11)
    fig.suptitle(f"{title}: head pose (red: lost frames, success = 0)")
    fig.tight_layout()
    save(fig, path)


def plot_units(track, title, path, baseline, blinks, long_ones, threshold):
    time = track["timestamp"]
    fig, axes = against_time(track, [(c, c.replace("_", " ")) for c in UNITS], 13)
    eyes_ax = axes[-1]
    eyes_ax.plot(time, baseline + threshold, lw=0.7, color="tab:orange", label="running median + threshold")
    if blinks:
        eyes_ax.plot(time[blinks], track["eyes_closed"][blinks], "v", color="tab:green", ms=5,
                     label=f"{len(blinks)} blinks")
    for first, last in long_ones:
        eyes_ax.axvspan(time[first], time[last], color="tab:purple", alpha=0.25, lw=0)
    if long_ones:
        eyes_ax.plot([], [], color="tab:purple", alpha=0.4, lw=6, label=f"{len(long_ones)} long closures")
    eyes_ax.legend(loc="upper left", bbox_to_anchor=(0, -0.32), fontsize=8, ncol=3, frameon=False)
    fig.suptitle(f"{title}: animation units (red: lost frames, success = 0)")
    fig.tight_layout()
    save(fig, path)


def plot_eyes(track, title, path, baseline, blinks, long_ones, threshold, dlib_blinks):
    """eyes_closed alone, like the paper's Fig. 9, in rows of 1250 frames (50 s)."""
    frame, success, eyes = track["frame"], track["success"] > 0.5, track["eyes_closed"]
    per_row = 1250
    rows = max(1, int(np.ceil(len(frame) / per_row)))
    fig, axes = plt.subplots(rows, 1, figsize=(13, 2.3 * rows + 0.8), squeeze=False)
    low, high = np.min(eyes) - 0.1, np.max(eyes) + 0.25
    for r, ax in enumerate(axes[:, 0]):
        part = slice(r * per_row, min((r + 1) * per_row, len(frame)))
        shade_lost(ax, frame[part], success[part])
        ax.plot(frame[part], eyes[part], lw=0.7, color="tab:blue")
        ax.plot(frame[part], baseline[part] + threshold, lw=0.7, color="tab:orange")
        mine = [b for b in blinks if part.start <= b < part.stop]
        ax.plot(frame[mine], eyes[mine] + 0.1, "v", color="tab:green", ms=5)
        if dlib_blinks is not None:
            theirs = [b for b in dlib_blinks if part.start <= b < part.stop]
            ax.plot(frame[theirs], np.full(len(theirs), low + 0.05), "^", color="black", ms=4)
        for first, last in long_ones:
            if part.start <= first < part.stop:
                ax.axvspan(first, last, color="tab:purple", alpha=0.25, lw=0)
        ax.set_xlim(r * per_row, (r + 1) * per_row)
        ax.set_ylim(low, high)
        ax.set_ylabel("eyes closed")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("frame")
    legend = [plt.Line2D([], [], color="tab:blue", lw=1, label="eyes_closed"),
              plt.Line2D([], [], color="tab:orange", lw=1, label="running median + threshold"),
              plt.Line2D([], [], marker="v", color="tab:green", lw=0, label=f"{len(blinks)} blinks (tracker)")]
    if dlib_blinks is not None:
        legend.append(plt.Line2D([], [], marker="^", color="black", lw=0,
                                 label=f"{len(dlib_blinks)} blinks in dlib's eye opening"))
    axes[0, 0].legend(handles=legend, loc="lower left", bbox_to_anchor=(0, 1.02), ncol=4, fontsize=8, frameon=False)
    fig.suptitle(f"{title}: eyes_closed against frame (red: lost frames)", y=0.995)
    fig.tight_layout()
    save(fig, path)


def fps_of(track):
    t = track["timestamp"]
    return (len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 and t[-1] > t[0] else 25.0


def save(fig, path):
    """Written whole or not at all: a temporary file beside it, then a rename."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(dir=folder, suffix=".png")
    os.close(fd)
    try:
        fig.savefig(temporary, dpi=100)
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    finally:
        plt.close(fig)
        if os.path.exists(temporary):
            os.remove(temporary)


def write_json(path, value):
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(dir=folder, suffix=".json")
    with os.fdopen(fd, "w") as f:
        json.dump(value, f, indent=1)
        f.write("\n")
    os.chmod(temporary, 0o644)
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("track", metavar="TRACK.csv")
    parser.add_argument("--pose", metavar="POSE.png", help="pose-vs-time figure to write")
    parser.add_argument("--units", metavar="UNITS.png", help="animation-units-vs-time figure to write")
    parser.add_argument("--eyes", metavar="EYES.png", help="eyes_closed-vs-frame figure (like Fig. 9) to write")
    parser.add_argument("--dlib", metavar="AGREEMENT.csv",
                        help="cca-landmarks output for the same video: also count blinks in dlib's eye opening "
                             "(a drop below its running median by more than --dlib-threshold of it) and how many "
                             "tracker blinks lie within 3 frames of one")
    parser.add_argument("--dlib-threshold", type=float, default=0.2,
                        help="relative drop of dlib's eye opening that counts as closed (default 0.2)")
    parser.add_argument("--blinks", metavar="BLINKS.json", help="blink count and frames to write (also printed)")
    parser.add_argument("--title", default=None, help="figure title (default: the file name)")
    parser.add_argument("--baseline", type=int, default=75, help="running-median window in frames (default 75, 3 s)")
    parser.add_argument("--threshold", type=float, default=0.25,
                        help="excursion of eyes_closed above the running median that counts as closed (default 0.25)")
    parser.add_argument("--gap", type=int, default=4, help="closures closer than this many frames merge (default 4)")
    parser.add_argument("--max-blink", type=int, default=12,
                        help="longest closure in frames counted as a blink (default 12, 0.48 s at 25 fps)")
    args = parser.parse_args()
    if args.baseline < 3 or args.gap < 0 or args.max_blink < 1 or not args.threshold > 0:
        parser.error("--baseline must be >= 3, --gap >= 0, --max-blink >= 1 and --threshold > 0")
    try:
        track = read_track(args.track)
    except (OSError, ValueError) as e:
        print(f"plot_track.py: error: {e}", file=sys.stderr)
        return 1
    title = args.title or os.path.basename(args.track)
    success = track["success"] > 0.5
    eyes = track["eyes_closed"]
    baseline = baseline_of(eyes, success, args.baseline)
    blinks, long_ones = closures_in(eyes - baseline, success, args.threshold, args.gap, args.max_blink)
    dlib_blinks = dlib_long = None
    try:
        if args.dlib:
            opening = read_dlib_eyes(args.dlib, len(eyes))
            found = ~np.isnan(opening)
            opening_baseline = baseline_of(opening, found, args.baseline)
            drop = np.where(found, (opening_baseline - opening) / np.maximum(opening_baseline, 1e-6), 0.0)
            dlib_blinks, dlib_long = closures_in(drop, found, args.dlib_threshold, args.gap, args.max_blink)
    except (OSError, ValueError) as e:
        print(f"plot_track.py: error: {e}", file=sys.stderr)
        return 1
    try:
        if args.pose:
            plot_pose(track, title, args.pose)
        if args.units:
            plot_units(track, title, args.units, baseline, blinks, long_ones, args.threshold)
        if args.eyes:
            plot_eyes(track, title, args.eyes, baseline, blinks, long_ones, args.threshold, dlib_blinks)
        result = {
            "track": args.track,
            "frames": int(len(success)),
            "success_fraction": float(success.mean()),
            "blinks": len(blinks),
            "blink_peak_frames": [int(b) for b in blinks],
            "long_closures": [[int(c[0]), int(c[1])] for c in long_ones],
            "rule": {"baseline_frames": args.baseline, "threshold": args.threshold, "gap_frames": args.gap,
                     "max_blink_frames": args.max_blink},
        }
        if dlib_blinks is not None:
            result["dlib_blinks"] = len(dlib_blinks)
            result["dlib_blink_frames"] = [int(b) for b in dlib_blinks]
            result["dlib_long_closures"] = [[int(c[0]), int(c[1])] for c in dlib_long]
            result["blinks_within_3_frames_of_dlib"] = sum(1 for b in blinks if any(abs(b - d) <= 3 for d in dlib_blinks))
            result["rule"]["dlib_threshold"] = args.dlib_threshold
        if args.blinks:
            write_json(args.blinks, result)
    except OSError as e:
        print(f"plot_track.py: error: {e}", file=sys.stderr)
        return 1
    print(f"{args.track}: {result['blinks']} blinks, {len(long_ones)} long closures, "
          f"success {result['success_fraction']:.4f} of {result['frames']} frames")
    if dlib_blinks is not None:
        print(f"dlib's eye opening: {len(dlib_blinks)} blinks, {len(dlib_long)} long closures; "
              f"{result['blinks_within_3_frames_of_dlib']} tracker blinks within 3 frames of one")
    return 0


if __name__ == "__main__":
    sys.exit(main())
