#!/usr/bin/python3
"""Tracks cca-synth sequences with every variant, alpha = 0.99 and alpha = 1,
and with/without invariance training, and writes the table and plot in docs/.

Usage: scripts/eval_synthetic.py [--build build] [--seeds 1 2 3] [--frames 300]
       [--out out/eval] [--docs docs]
The sequences: 300 frames, H.264, ±20° yaw, moderate animation (cca-synth's
defaults), one per seed.
"""
import argparse, json, os, subprocess, sys

def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--out", default="out/eval")
    ap.add_argument("--docs", default="docs")
    a = ap.parse_args()
    tools = os.path.join(a.build, "tools")
    synth, track, ev = (os.path.join(tools, t, t) for t in ("cca-synth", "cca-track", "cca-eval"))
    paper = ["--no-train-invariance"]
    configs = [("variant 1", ["--variant", "1"] + paper), ("variant 2", ["--variant", "2"] + paper),
               ("variant 3", ["--variant", "3"] + paper), ("variant 3, alpha = 1", ["--variant", "3", "--alpha", "1"] + paper),
               ("variant 2 + invariance", ["--variant", "2"]),
               ("variant 3 + invariance (default)", ["--variant", "3"]),
               ("variant 3 + invariance, alpha = 1", ["--variant", "3", "--alpha", "1"])]
    results = {name: [] for name, _ in configs}
    curves = {}
    os.makedirs(a.out, exist_ok=True)
    for seed in a.seeds:
        seq = os.path.join(a.out, f"seed{seed}")
        run([synth, "--out", seq, "--frames", str(a.frames), "--max-yaw", "20", "--seed", str(seed)])
        for name, flags in configs:
            csv = os.path.join(seq, name.replace(" ", "_").replace(",", "").replace("=", "") + ".csv")
            run([track, os.path.join(seq, "video.mp4"), "--init", os.path.join(seq, "init.json"), "--out", csv] + flags)
            m = json.loads(subprocess.run([ev, csv, os.path.join(seq, "truth.csv"), "--json", "--per-frame"],
                                          check=True, capture_output=True, text=True).stdout)
            results[name].append(m)
            curves.setdefault(name, []).append(m["per_frame_error"])
            print(f"seed {seed} {name}: mean {m['mean_vertex_error']:.4f} lost {m['lost_frames']}", file=sys.stderr)

    lines = ["| configuration | mean vertex error / face width | p95 | max | lost frames | rx ry rz error (deg) | mean AU error |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, _ in configs:
        ms = results[name]
        mean = lambda k: sum(m[k] for m in ms) / len(ms)
        rot = [sum(m["rotation_error_deg"][i] for m in ms) / len(ms) for i in range(3)]
        au = sum(sum(m["animation_error"].values()) / len(m["animation_error"]) for m in ms) / len(ms)
        lines.append(f"| {name} | {mean('mean_vertex_error'):.4f} | {mean('p95_vertex_error'):.4f} | "
                     f"{max(m['max_vertex_error'] for m in ms):.4f} | {sum(m['lost_frames'] for m in ms)} | "
                     f"{rot[0]:.2f} {rot[1]:.2f} {rot[2]:.2f} | {au:.3f} |")
    table = "\n".join(lines)
    print(table)
    os.makedirs(os.path.join(a.docs, "figures"), exist_ok=True)
    with open(os.path.join(a.docs, "synthetic-eval-table.md"), "w") as f:
        f.write(f"Seeds {a.seeds}, {a.frames} frames each; errors averaged over the seeds (max: worst frame).\n\n{table}\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 4))
        for name, _ in configs:
            c = curves[name][0]
            ax.plot(range(len(c)), c, label=name, lw=1)
        ax.axhline(0.02, color="k", ls=":", lw=0.8, label="2% target (mean)")
        ax.set_xlabel("frame"); ax.set_ylabel("mean vertex error / face width")
        ax.set_title(f"cca-synth seed {a.seeds[0]}: per-frame error")
        ax.legend(fontsize=7); fig.tight_layout()
        fig.savefig(os.path.join(a.docs, "figures", "synthetic-eval.png"), dpi=110)
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)

if __name__ == "__main__":
    main()
