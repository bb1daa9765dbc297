#!/usr/bin/python3
"""Tracks cca-synth sequences and writes tables (and, with matplotlib, a plot) in docs/.

Usage: scripts/eval_synthetic.py [--suite variants|light|auto|focal] [--build build] [--synth-build build]
       [--seeds 1 2 3] [--frames 300] [--out out/eval] [--docs docs]
       [--photo PHOTO.png --photo-init INIT.json|auto] [--size 640x480 --face-px 160]

Suites:
  variants  every variant, alpha = 0.99 and 1, with/without invariance training
            (cca-synth's defaults: ±20° yaw, moderate animation); the original table.
  light     constant light and the hard lighting sequences (gain swings, a moving
            side light, flicker, a cast shadow, noise, a 10-frame occluder), each
            tracked plainly and with the photometric options (cca-track --photometric-*).
  auto      --init auto (one frame and several) against the exact init.json, at
            small motion and at ±35° yaw: frame-0 error and whole-track error.
  focal     --init auto assuming the default focal (the frame width) on sequences
            rendered with other focal lengths.
  conditioning  how far two backends' tracks of one sequence part (AVX2 and scalar
            CPU, or --pair vulkan), at ±20° and ±35° yaw and with strong
            expressions, for each --steps value (cca-track --first-step/--step),
            with and without brightness rows.
Figures per configuration: mean / p95 / max vertex error over the face width,
frames beyond 10% (outside the occluded ones), head rotation error (mean angle
of R_track·R_truthᵀ), animation-unit RMSE (all 9 units, all frames), frames
the tracker marked success = 0 (all, occluded, not occluded) and the most frames
after an occluder left before a frame was trusted and within 5% again.
"""
import argparse, csv, math, os, subprocess, sys

SMALL = ["--max-yaw", "10", "--max-pitch", "5", "--max-roll", "5", "--max-shift", "0.1", "--depth-change", "0.08"]
YAW35 = ["--max-yaw", "35"]
LIGHT_HARD = ["--gain-swing", "0.3", "--gain-swing-period", "8", "--side-light", "0.4", "--side-light-period", "10",
              "--noise", "4", "--occlusion", "--occlusion-start", "0.5", "--occlusion-end", "0.5333"]
LIGHT_SEQUENCES = [
    ("constant light", []),
    ("gain ±30% / 8 s", ["--gain-swing", "0.3", "--gain-swing-period", "8"]),
    ("side light ±40%, 5 s sweep", ["--side-light", "0.4", "--side-light-period", "10"]),
    ("flicker ±10%", ["--flicker", "0.1"]),
    ("shadow 40%", ["--shadow", "0.4", "--shadow-fade", "2"]),
    ("gain + side light + noise 4 + occluder", LIGHT_HARD),
]
PHOTOMETRIC = [
    ("plain", ["--photometric-train", "0"]),
    ("train gain", ["--photometric-train", "200", "--photometric-augment", "gain"]),
    ("train gradient", ["--photometric-train", "200", "--photometric-augment", "gradient"]),
    ("train gradient 400", ["--photometric-train", "400", "--photometric-augment", "gradient"]),
    ("train gradient + stats gradient", ["--photometric-train", "200", "--photometric-stats", "gradient"]),
    ("normalize gain", ["--photometric-normalize", "gain", "--photometric-stats", "gain"]),
    ("normalize gradient", ["--photometric-normalize", "gradient", "--photometric-stats", "gradient"]),
    ("normalize regions", ["--photometric-normalize", "regions", "--photometric-stats", "regions"]),
]
UNITS = ["upper_lip_raiser", "jaw_drop", "mouth_stretch", "lip_corner_depressor", "brow_lowerer",
         "outer_brow_raiser", "eyes_closed", "yaw_left_eyeball", "yaw_right_eyeball"]


def run(cmd, log=None, env=None):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       env=None if env is None else {**os.environ, **env})
    if r.returncode not in (0,):
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout[-2000:]}")
    if log:
        with open(log, "w") as f:
            f.write(r.stdout)
    return r.stdout


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def rotation(rx, ry, rz):
    def rot(axis, deg):
        c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
        return {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
                "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
    mul = lambda a, b: [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(mul(rot("x", rx), rot("y", ry)), rot("z", rz))


def rotation_error_deg(a, b):
    ra = rotation(*(float(a[k]) for k in ("pose_Rx", "pose_Ry", "pose_Rz")))
    rb = rotation(*(float(b[k]) for k in ("pose_Rx", "pose_Ry", "pose_Rz")))
    trace = sum(ra[i][k] * rb[i][k] for i in range(3) for k in range(3))  # trace(Ra·Rbᵀ)
    return math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1) / 2))))


def vertex_distances(a, b, n=113):
    """Each vertex's distance between rows a and b, over the width of b's face."""
    xs = [float(b[f"x_{v}"]) for v in range(n)]
    width = max(xs) - min(xs)
    return [math.hypot(float(a[f"x_{v}"]) - float(b[f"x_{v}"]), float(a[f"y_{v}"]) - float(b[f"y_{v}"])) / width
            for v in range(n)]


def vertex_error(a, b):
    d = vertex_distances(a, b)
    return sum(d) / len(d)


COVERED_SHARE = 0.10


def score(track_csv, truth_csv):
    track = {int(r["frame"]): r for r in read_csv(track_csv)}
    truth = read_csv(truth_csv)
    errors, rot, au_sq, au_n, beyond, failures = [], [], 0.0, 0, 0, 0
    occluded, occluded_lost, false_alarms, retrack, last_occluded = 0, 0, 0, 0, None
    # Frames with at least this share of the face hidden: the occluder's
    # first and last frames barely touch the face (0.02-6% of it hidden).
    covered, covered_lost = 0, 0
    for t in truth:
        r = track.get(int(t["frame"]))
        if r is None:
            continue
        e = vertex_error(r, t)
        errors.append(e)
        hidden = t.get("occluded", "0") == "1"
        beyond += e > 0.10 and not hidden
        failures += r["success"] == "0"
        occluded += hidden
        occluded_lost += hidden and r["success"] == "0"
        mostly = hidden and float(t.get("occluded_fraction", "0")) >= COVERED_SHARE
        covered += mostly
        covered_lost += mostly and r["success"] == "0"
        false_alarms += not hidden and r["success"] == "0"
        if hidden:
            last_occluded = int(t["frame"])
        elif last_occluded is not None:
            # Frames after the occluder left until one is trusted and within 5% again.
            if r["success"] == "1" and e <= 0.05:
                last_occluded = None
            else:
                retrack = max(retrack, int(t["frame"]) - last_occluded)
        rot.append(rotation_error_deg(r, t))
        for u in UNITS:
            au_sq += (float(r[u]) - float(t[u])) ** 2
            au_n += 1
    s = sorted(errors)
    f0 = track[0], truth[0]
    return {"mean": sum(errors) / len(errors), "p95": s[min(len(s) - 1, int(0.95 * len(s)))], "max": s[-1],
            "beyond": beyond, "occluded": occluded, "occluded_lost": occluded_lost, "false_alarms": false_alarms,
            "covered": covered, "covered_lost": covered_lost, "retrack": retrack, "rot": sum(rot) / len(rot), "au_rmse": math.sqrt(au_sq / au_n), "failures": failures,
            "f0_error": vertex_error(*f0), "f0_rot": rotation_error_deg(*f0),
            "f0_pitch": float(f0[0]["pose_Rx"]) - float(f0[1]["pose_Rx"]),
            "f0_tz": float(f0[0]["pose_Tz"]) / float(f0[1]["pose_Tz"]) - 1, "curve": errors}


def average(ms):
    out = {k: sum(m[k] for m in ms) / len(ms) for k in ("mean", "p95", "rot", "au_rmse", "f0_error", "f0_rot",
                                                          "f0_pitch", "f0_tz")}
    out["max"] = max(m["max"] for m in ms)
    out["beyond"] = sum(m["beyond"] for m in ms)
    for k in ("failures", "occluded", "occluded_lost", "false_alarms", "covered", "covered_lost"):
        out[k] = sum(m[k] for m in ms)
    out["retrack"] = max(m["retrack"] for m in ms)
    return out


class Runner:
    def __init__(self, a):
        tool = lambda build, t: os.path.join(build, "tools", t, t)
        self.synth, self.track = tool(a.synth_build or a.build, "cca-synth"), tool(a.build, "cca-track")
        self.a = a
        self.texture = []
        if a.photo:
            self.texture = ["--texture-photo", a.photo, "--texture-init", a.photo_init]
        w, h = a.size.split("x")
        self.frame = ["--width", w, "--height", h, "--face-px", str(a.face_px)]

    def sequence(self, name, seed, flags):
        seq = os.path.join(self.a.out, f"{name}-seed{seed}")
        if not os.path.exists(os.path.join(seq, "truth.csv")):
            run([self.synth, "--out", seq, "--frames", str(self.a.frames), "--seed", str(seed)] + self.frame +
                self.texture + flags + self.a.synth_flags)
        return seq

    def tracked(self, seq, name, init, flags, env=None):
        out = os.path.join(seq, name + ".csv")
        run([self.track, os.path.join(seq, "video.mp4"), "--init", init, "--out", out] + flags + self.a.track_flags,
            log=out + ".log", env=env)
        return score(out, os.path.join(seq, "truth.csv"))


def slug(text):
    return "".join(c if c.isalnum() else "_" for c in text).strip("_")


def table(rows, first, columns):
    head = "| " + first + " | " + " | ".join(c for c, _ in columns) + " |"
    lines = [head, "|" + " --- |" * (len(columns) + 1)]
    for name, m in rows:
        lines.append("| " + name + " | " + " | ".join(fmt.format(m[k]) for _, (k, fmt) in columns) + " |")
    return "\n".join(lines)


TRACK_COLUMNS = [("mean", ("mean", "{:.4f}")), ("p95", ("p95", "{:.4f}")), ("max", ("max", "{:.4f}")),
                 ("frames > 10% (not occluded)", ("beyond", "{:d}")), ("rotation error (deg)", ("rot", "{:.2f}")),
                 ("AU RMSE", ("au_rmse", "{:.3f}")), ("success = 0", ("failures", "{:d}")),
                 ("occluded: success = 0", ("occluded_lost", "{:d}")), ("occluded", ("occluded", "{:d}")),
                 ("≥ 10% hidden: success = 0", ("covered_lost", "{:d}")), ("≥ 10% hidden", ("covered", "{:d}")),
                 ("success = 0 not occluded", ("false_alarms", "{:d}")), ("frames to re-track", ("retrack", "{:d}"))]


def suite_light(r, a):
    rows = []
    for seq_name, seq_flags in LIGHT_SEQUENCES:
        if a.sequences and not any(w in seq_name for w in a.sequences):
            continue
        for conf, flags in PHOTOMETRIC:
            if a.configs and conf not in a.configs:
                continue
            ms = []
            for seed in a.seeds:
                motion = YAW35 if a.yaw35 else SMALL if a.small else []
                seq = r.sequence(slug(seq_name) + ("-yaw35" if a.yaw35 else "-small" if a.small else ""), seed,
                                 seq_flags + motion)
                ms.append(r.tracked(seq, slug(conf), os.path.join(seq, "init.json"), flags))
            rows.append((f"{seq_name} · {conf}", average(ms)))
            print(rows[-1][0], f"{rows[-1][1]['mean']:.4f}", file=sys.stderr)
    return table(rows, "sequence · configuration", TRACK_COLUMNS)


def suite_auto(r, a):
    rows = []
    starts = [("exact init.json", None, []), ("auto, frame 0", "auto", ["--init-frames", "1"]),
              ("auto, 25 frames", "auto", ["--init-frames", "25", "--init-pitch-sigma", "0"]),
              ("auto, 25 frames, pitch prior 4°", "auto", ["--init-frames", "25", "--init-pitch-sigma", "4"]),
              # No flags: whatever --init auto does in the build tracked (an older one lacks --init-frames).
              ("auto, the build's default", "auto", [])]
    if not a.starts:
        starts = starts[:3]  # the pitch prior and the build's default only when asked for (--starts)
    if a.starts:
        starts = [s for s in starts if s[0] in a.starts]
    for seq_name, seq_flags in (("small motion", SMALL), ("±35° yaw", YAW35)):
        for start, init, flags in starts:
            ms = []
            for seed in a.seeds:
                seq = r.sequence(slug(seq_name), seed, seq_flags)
                ms.append(r.tracked(seq, slug(start), init or os.path.join(seq, "init.json"), flags))
            rows.append((f"{seq_name} · {start}", average(ms)))
            print(rows[-1][0], f"{rows[-1][1]['mean']:.4f}", file=sys.stderr)
    return table(rows, "sequence · start", [("frame-0 error", ("f0_error", "{:.4f}")),
                                             ("frame-0 rotation (deg)", ("f0_rot", "{:.2f}")),
                                             ("frame-0 pitch (deg)", ("f0_pitch", "{:+.2f}")),
                                             ("frame-0 depth", ("f0_tz", "{:+.3f}"))] + TRACK_COLUMNS)


CONDITIONING_SEQUENCES = [("±20° yaw", []), ("±35° yaw", YAW35),
                          ("strong expressions, ±30° yaw", ["--animation", "1.5", "--max-yaw", "30"])]
# Two implementations of the same tracker whose per-call results differ by
# float rounding only (~1e-6): the CPU backend with AVX2 and scalar, or (--pair
# vulkan) Vulkan against the CPU. How far their tracks part measures how much
# the tracker amplifies rounding.
PAIRS = {"cpu": (("--backend", "cpu"), {}, ("--backend", "cpu"), {"CCA_CPU_SIMD": "off"}),
         "vulkan": (("--backend", "cpu"), {}, ("--backend", "vulkan"), {})}


def max_vertex_differences(a_csv, b_csv):
    """Per frame: the largest vertex distance between two tracks over the face width (of a)."""
    return [max(vertex_distances(b, a)) for a, b in zip(read_csv(a_csv), read_csv(b_csv))]


def step_flags(steps):
    """cca-track flags for "S" (every iteration S) or "F/S" (a stage's first iteration F, the later ones S)."""
    first, _, later = steps.partition("/")
    return ["--first-step", first, "--step", later or first]


def plot_conditioning(curves, a):
    """Per frame, how far the pair's tracks are apart: one panel per sequence, one line per step."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, len(curves), figsize=(4.2 * len(curves), 3.6), sharey=True, squeeze=False)
    for ax, (seq_name, by_step) in zip(axes[0], curves.items()):
        for conf, d in by_step.items():
            ax.semilogy(range(len(d)), [max(x, 1e-8) for x in d], label=conf, lw=1)
        ax.axhline(1e-3, color="k", ls=":", lw=0.8, label="0.1% target")
        ax.set_title(f"{seq_name}, seed {a.seeds[0]}", fontsize=9)
        ax.set_xlabel("frame")
    axes[0][0].set_ylabel(f"{a.pair} pair apart / face width")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.docs, "figures", "synthetic-conditioning.png"), dpi=100)


def suite_conditioning(r, a):
    rows, curves = [], {}
    flags_a, env_a, flags_b, env_b = PAIRS[a.pair]
    for seq_name, seq_flags in CONDITIONING_SEQUENCES:
        if a.sequences and not any(w in seq_name for w in a.sequences):
            continue
        for conf, flags in [(f"step {s}", step_flags(s)) for s in a.steps]:
            for photo_conf, photo_flags in PHOTOMETRIC[:3:2]:  # plain, train gradient
                ms = []
                for seed in a.seeds:
                    seq = r.sequence("cond-" + slug(seq_name), seed, seq_flags)
                    name = slug(f"{conf} {photo_conf}")
                    m = r.tracked(seq, name + "-a", os.path.join(seq, "init.json"), flags + photo_flags + list(flags_a),
                                  env_a)
                    r.tracked(seq, name + "-b", os.path.join(seq, "init.json"), flags + photo_flags + list(flags_b),
                              env_b)
                    d = max_vertex_differences(os.path.join(seq, name + "-a.csv"), os.path.join(seq, name + "-b.csv"))
                    if seed == a.seeds[0] and photo_conf == "plain":
                        curves.setdefault(seq_name, {})[conf] = d
                    d = sorted(d)
                    m.update(d_max=d[-1], d_p95=d[min(len(d) - 1, int(0.95 * len(d)))], d_over=sum(x > 1e-3 for x in d))
                    ms.append(m)
                row = average(ms)
                row.update(d_max=max(m["d_max"] for m in ms), d_p95=sum(m["d_p95"] for m in ms) / len(ms),
                           d_over=sum(m["d_over"] for m in ms))
                rows.append((f"{seq_name} · {conf} · {photo_conf}", row))
                print(rows[-1][0], f"{row['d_max']:.2e} {row['mean']:.4f}", file=sys.stderr)
    plot_conditioning(curves, a)
    return table(rows, "sequence · step · brightness rows",
                 [("tracks apart: max", ("d_max", "{:.1e}")), ("p95", ("d_p95", "{:.1e}")),
                  ("frames > 0.1%", ("d_over", "{:d}"))] + TRACK_COLUMNS[:7])


def suite_focal(r, a):
    rows = []
    w = int(a.size.split("x")[0])
    for ratio in (0.6, 1.0, 1.5, 2.5):
        ms = []
        for seed in a.seeds:
            seq = r.sequence(f"focal{ratio}", seed, SMALL + ["--focal-px", str(ratio * w)])
            ms.append(r.tracked(seq, "auto", "auto", []))
        rows.append((f"true focal {ratio} × width, assumed 1 × width", average(ms)))
        print(rows[-1][0], f"{rows[-1][1]['mean']:.4f}", file=sys.stderr)
    return table(rows, "sequence", [("frame-0 error", ("f0_error", "{:.4f}")),
                                    ("frame-0 rotation (deg)", ("f0_rot", "{:.2f}")),
                                    ("frame-0 depth", ("f0_tz", "{:+.3f}"))] + TRACK_COLUMNS)


def suite_variants(r, a):
    paper = ["--no-train-invariance"]
    configs = [("variant 1", ["--variant", "1"] + paper), ("variant 2", ["--variant", "2"] + paper),
               ("variant 3", ["--variant", "3"] + paper), ("variant 3, alpha = 1", ["--variant", "3", "--alpha", "1"] + paper),
               ("variant 2 + invariance", ["--variant", "2"]),
               ("variant 3 + invariance (default)", ["--variant", "3"]),
               ("variant 3 + invariance, alpha = 1", ["--variant", "3", "--alpha", "1"])]
    rows, curves = [], {}
    for name, flags in configs:
        ms = []
        for seed in a.seeds:
            seq = r.sequence("default", seed, ["--max-yaw", "20"])
            ms.append(r.tracked(seq, slug(name), os.path.join(seq, "init.json"), flags))
        curves[name] = ms[0]["curve"]
        rows.append((name, average(ms)))
        print(name, f"{rows[-1][1]['mean']:.4f}", file=sys.stderr)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 4))
        for name, c in curves.items():
            ax.plot(range(len(c)), c, label=name, lw=1)
        ax.axhline(0.02, color="k", ls=":", lw=0.8, label="2% target (mean)")
        ax.set_xlabel("frame"); ax.set_ylabel("mean vertex error / face width")
        ax.set_title(f"cca-synth seed {a.seeds[0]}: per-frame error")
        ax.legend(fontsize=7); fig.tight_layout()
        fig.savefig(os.path.join(a.docs, "figures", "synthetic-eval.png"), dpi=110)
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
    return table(rows, "configuration", TRACK_COLUMNS)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--suite", default="variants", choices=["variants", "light", "auto", "focal", "conditioning"])
    ap.add_argument("--build", default="build", help="build folder whose cca-track is judged")
    ap.add_argument("--synth-build", help="build folder whose cca-synth renders the sequences (default: --build); "
                    "to judge an older build on today's sequences")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--out", default="out/eval")
    ap.add_argument("--docs", default="docs")
    ap.add_argument("--photo", help="texture photo for every sequence (default: the procedural face)")
    ap.add_argument("--photo-init", default="auto", help="INIT.json placing the mesh on the photo, or auto (dlib)")
    ap.add_argument("--size", default="360x288", help="frame size WxH")
    ap.add_argument("--face-px", type=float, default=120.0)
    ap.add_argument("--sequences", nargs="*", help="light suite: only sequences whose name contains one of these")
    ap.add_argument("--configs", nargs="*", help="light suite: only these configurations (names as in the table)")
    ap.add_argument("--starts", nargs="*", help="auto suite: only these starts (names as in the table)")
    ap.add_argument("--yaw35", action="store_true", help="light suite: ±35° yaw instead of cca-synth's ±20°")
    ap.add_argument("--small", action="store_true", help="light suite: small motion (±10° yaw) instead of ±20°")
    ap.add_argument("--pair", default="cpu", choices=sorted(PAIRS),
                    help="conditioning suite: the two backends compared (cpu: AVX2 against scalar; vulkan: against cpu)")
    ap.add_argument("--steps", nargs="+", default=["1", "0.4", "0.3"],
                    help="conditioning suite: the steps compared: S (every iteration) or F/S (first iteration F, later S)")
    ap.add_argument("--track-flags", default="", help="extra cca-track flags for every run, e.g. \"--step 1\"")
    ap.add_argument("--synth-flags", default="",
                    help="extra cca-synth flags for every sequence, e.g. \"--start-time 7 --own-shape\" (use its own --out)")
    a = ap.parse_args()
    a.track_flags = a.track_flags.split()
    a.synth_flags = a.synth_flags.split()
    os.makedirs(a.out, exist_ok=True)
    os.makedirs(os.path.join(a.docs, "figures"), exist_ok=True)
    r = Runner(a)
    text = globals()["suite_" + a.suite](r, a)
    print(text)
    what = f"{a.size}, face {a.face_px:g} px, " + (f"texture {os.path.basename(a.photo)}" if a.photo else "procedural face")
    name = "synthetic-eval-table.md" if a.suite == "variants" else f"synthetic-{a.suite}-table.md"
    with open(os.path.join(a.docs, name), "a" if a.suite != "variants" else "w") as f:
        f.write(f"Seeds {a.seeds}, {a.frames} frames each, {what}; means over the seeds (max: worst frame; "
                f"counts: summed).\n\n{text}\n\n")


if __name__ == "__main__":
    main()
