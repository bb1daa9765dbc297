#!/usr/bin/python3
"""Plots cca-bench --json records: tracked frames/s against the stream count,
one line per backend configuration, per CPU-second (the steady measure on a
shared machine) and per wall second.

    build/tools/cca-bench/cca-bench --json ... > bench.json
    scripts/plot_bench.py bench.json [more.json ...] --out docs/figures/throughput.png

Several files (e.g. repeated runs) are pooled: each point is the median of
the runs for that (backend, device, streams).
"""
import argparse
import json
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(paths):
    records = []
    for path in paths:
        try:
            with open(path) as f:
                data = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            sys.exit(f"plot_bench.py: cannot read '{path}': {e}")
        if not isinstance(data, list):
            sys.exit(f"plot_bench.py: '{path}' is not a list of cca-bench records")
        records += data
    if not records:
        sys.exit("plot_bench.py: no records")
    return records


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("json", nargs="+", help="cca-bench --json output files")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()

    series = defaultdict(lambda: defaultdict(lambda: ([], [])))
    for r in load(args.json):
        try:
            device = r["device"].split(" [")[0]  # "#0 llvmpipe (LLVM 15.0.6, 256 bits)", not its long tail
            label = device if r["backend"] == "cpu" else f"vulkan: {device}"
            per_cpu = 1000.0 * r["streams"] / r["cpu_ms_per_frame"] if r["cpu_ms_per_frame"] > 0 else float("nan")
            cpu, wall = series[label][r["streams"]]
            cpu.append(per_cpu)
            wall.append(r["tracked_frames_per_s"])
        except KeyError as e:
            sys.exit(f"plot_bench.py: a record has no {e} key (is this cca-bench --json output?)")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, points in sorted(series.items()):
        streams = sorted(points)
        for ax, which in zip(axes, (0, 1)):
            ax.plot(streams, [statistics.median(points[s][which]) for s in streams], marker="o", label=label)
    all_streams = sorted({s for points in series.values() for s in points})
    for ax, title in zip(axes, ("tracked frames per CPU-second (per core)", "tracked frames per wall second")):
        ax.set_xscale("log", base=2)
        ax.set_xticks(all_streams, [str(s) for s in all_streams])
        ax.set_ylim(bottom=0)
        ax.set_xlabel("streams")
        ax.set_title(title, fontsize=10)
        ax.grid(True, alpha=0.3)
    axes[0].axhline(4000, color="grey", ls="--", lw=0.8)
    axes[0].text(1, 4050, "CPU target 4000", fontsize=7, color="grey")
    axes[0].axhline(2000, color="grey", ls=":", lw=0.8)
    axes[0].text(1, 2050, "lavapipe target 2000", fontsize=7, color="grey")
    axes[1].legend(fontsize=8, loc="upper left")
    fig.suptitle("cca-bench, variant 3 (3 models x 5 iterations)", fontsize=11)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"plot_bench.py: wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
