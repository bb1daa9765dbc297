#!/usr/bin/python3
"""Plots cca-soak CSVs (frame,rss_mb,...) as RSS against frame, one line per run.

usage: tools/cca-soak/plot_rss.py OUT.png LABEL=SOAK.csv [LABEL=SOAK.csv ...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 3 or any("=" not in a for a in argv[2:]):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(8, 4.5), dpi=100)
    for spec in argv[2:]:
        label, path = spec.rsplit("=", 1)
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        frames = [int(r["frame"]) for r in rows]
        rss = [float(r["rss_mb"]) for r in rows]
        ax.plot(frames, rss, label=f"{label} (start {rss[0]:.0f} MB, end {rss[-1]:.0f} MB)")
    ax.set_xlabel("frame")
    ax.set_ylabel("resident memory (MB)")
    ax.set_title("cca-soak: process RSS while tracking")
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
