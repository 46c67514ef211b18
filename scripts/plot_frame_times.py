#!/usr/bin/python3
"""Frame time against triangles, one line per variant, one panel per light count, from a run folder.

Usage: /usr/bin/python3 scripts/plot_frame_times.py RUN_DIR [OUT.png]
Bars are the distribution-free 95% confidence interval of the median (frame_ms_ci_lo/hi).
(/usr/bin/python3: the pyenv python3 on PATH cannot see Debian's matplotlib.)
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: plot_frame_times.py RUN_DIR [OUT.png]")
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(run, "frame_times.png")
    try:
        rows = [r for r in csv.DictReader(open(os.path.join(run, "results.csv")))
                if r["status"] == "ok" and r["variant"] != "calibration" and r["frame_ms_median"]]
        meta = json.load(open(os.path.join(run, "meta.json")))
    except (OSError, KeyError, json.JSONDecodeError) as e:
        sys.exit(f"plot_frame_times.py: {run}: {e}")
    if not rows:
        sys.exit(f"plot_frame_times.py: {run}: no timed cases")
    lights = sorted({int(r["lights"]) for r in rows})
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    fig, axes = plt.subplots(1, len(lights), figsize=(5 * len(lights), 4), sharey=True, squeeze=False)
    for ax, n in zip(axes[0], lights):
        for v in variants:
            pts = sorted((int(r["triangles"]), float(r["frame_ms_median"]),
                          float(r["frame_ms_ci_lo"] or r["frame_ms_median"]),
                          float(r["frame_ms_ci_hi"] or r["frame_ms_median"]))
                         for r in rows if r["variant"] == v and int(r["lights"]) == n)
            if not pts:
                continue
            t, m, lo, hi = zip(*pts)
            ax.errorbar(t, m, yerr=[[a - b for a, b in zip(m, lo)], [b - a for a, b in zip(m, hi)]],
                        marker="o", capsize=3, label=v)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{n} light{'s' if n > 1 else ''}")
        ax.set_xlabel("triangles")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("median frame time (ms), 95% CI")
    axes[0][-1].legend()
    size = f'{rows[0]["width"]}x{rows[0]["height"]}'
    fig.suptitle(f"shadebench: frame time by variant ({rows[0]['scene']}, {size}, {rows[0]['color_format']})")
    fig.text(0.5, 0.005, f'{meta["gl"]["renderer"]}, clock {rows[0]["clock"]}, {meta["date"]}',
             ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(out, dpi=100)
    print(out)


if __name__ == "__main__":
    main()
