"""The stress section of a report: shadebench stress's folder (stress.csv, meta.json) as a grid of each
setting and variant's error against its bound, and the camera-relative comparison (docs/robustness.md)."""
import csv
import html
import json
import math
import os
import sys
from collections import OrderedDict

import matplotlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_folder import Folder, refuse  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap  # noqa: E402


def read(stress_dir):
    try:
        folder = Folder(stress_dir)
        folder.refuse_links()
        rows = list(csv.DictReader(folder.open_text("stress.csv")))
        meta = json.load(folder.open_text("meta.json"))
    except (OSError, json.JSONDecodeError, csv.Error) as e:
        refuse(f"{stress_dir}: not a readable stress folder ({e})")
    if not rows or "ratio" not in rows[0]:
        refuse(f"{stress_dir}: stress.csv has no ratio column (written by another version?)")
    return rows, meta


def ratio(row):
    try:
        v = float(row["ratio"])
    except ValueError:
        return None
    return v if math.isfinite(v) else float("inf")


def plot_grid(rows, meta, folder, name):
    """Rows: settings; columns: variants; colour: log10(error / bound), green below 1, red above."""
    settings = list(OrderedDict.fromkeys(r["setting"] for r in rows))
    variants = list(OrderedDict.fromkeys(r["variant"] for r in rows))
    cell = {(r["setting"], r["variant"]): r for r in rows}
    fig, ax = plt.subplots(figsize=(2.2 + 1.3 * len(variants), 0.8 + 0.24 * len(settings)))
    cmap = LinearSegmentedColormap.from_list("bound", ["#1a9850", "#d9ef8b", "#fee08b", "#d73027"])
    for i, s in enumerate(settings):
        for j, v in enumerate(variants):
            r = cell.get((s, v))
            q = ratio(r) if r else None
            if q is None:
                text = "skipped" if r and r["status"] == "skipped" else ("census" if r else "")
                ax.add_patch(plt.Rectangle((j, i), 1, 1, color="#eeeeee"))
            else:
                x = min(max((math.log10(max(q, 1e-4)) + 4.0) / 6.0, 0.0), 1.0)  # 1e-4 .. 1e2 across the map (a float: an int indexes)
                ax.add_patch(plt.Rectangle((j, i), 1, 1, color=cmap(x)))
                text = f"{q:.2g}"
            if r and r["nan_pixels"] not in ("", "0") or r and r["inf_pixels"] not in ("", "0"):
                text += " NaN/Inf"
            ax.text(j + 0.5, i + 0.5, text, ha="center", va="center", fontsize=7)
    ax.set_xlim(0, len(variants))
    ax.set_ylim(len(settings), 0)
    ax.set_xticks([j + 0.5 for j in range(len(variants))], variants, fontsize=8)
    ax.set_yticks([i + 0.5 for i in range(len(settings))], settings, fontsize=7)
    ax.xaxis.tick_top()
    ax.set_title("error / bound per setting and variant (above 1 fails; world-space twins are not gated)", fontsize=9)
    fig.text(0.5, 0.003, f'{meta.get("gl", {}).get("renderer", "?")}, {meta.get("date", "?")}', ha="center", fontsize=7, color="#555555")
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    for ext in ("png", "svg"):
        folder.write_figure(fig, f"{name}.{ext}", dpi=100)
    plt.close(fig)


def section(stress_dir, report_dir):
    """HTML for the report in report_dir; its plot goes to report_dir/plots/stress_grid.{png,svg}."""
    rows, meta = read(stress_dir)
    plot_grid(rows, meta, Folder(report_dir).sub("plots", create=True), "stress_grid")
    gated = [r for r in rows if r["camera_relative"] == "1" and r["status"] != "skipped"]
    failed = [r for r in gated if r["status"] == "fail"]
    worst = max((r for r in gated if ratio(r) is not None), key=ratio, default=None)
    # The camera-relative comparison: each far setting's error with and without (its -world twin).
    pairs = []
    by = {(r["setting"], r["variant"]): r for r in rows}
    for (s, v), r in by.items():
        twin = by.get((s + "-world", v))
        if twin and r["rel_error"] and twin["rel_error"] and r["status"] != "census":
            a, b = float(r["rel_error"]), float(twin["rel_error"])
            pairs.append((s, v, a, b, b / a if a > 0 else float("inf")))
    pair_rows = "".join(f"<tr><td>{html.escape(s)}</td><td>{html.escape(v)}</td><td>{a:.3g}</td><td>{b:.3g}</td><td>{q:.3g}x</td></tr>"
                        for s, v, a, b, q in pairs)
    rel = os.path.relpath(stress_dir, report_dir)
    worst_text = (f'the largest error / bound is {ratio(worst):.3g} ({html.escape(worst["setting"])}, {html.escape(worst["variant"])})'
                  if worst else "no case has a bound")
    return f"""<h2>Numerical stability (shadebench stress)</h2>
<p>Stress folder <code>{html.escape(stress_dir)}</code>: {len(gated)} gated cases, {len(failed)} failed; {worst_text}.
Each case is scored against the variant's own model in double precision; its bound is twice the float32
evaluation's error plus the GLSL precision table's and the rasteriser's allowances
(rasteriser allowance: {html.escape(str(meta.get("precision", {}).get("raster", "?")))}). NaN and Inf are counted before any clamp.
The settings' scene files are in <code>{html.escape(rel)}/scenes/</code>.</p>
<figure><img src="plots/stress_grid.png" alt="stress grid"><figcaption><b>Error against bound.</b>
Green is far inside the bound, red beyond it; grey cells are skipped (the lightmap needs analytic surfaces) or
census only (the lightmap is baked in double on the CPU). (<a href="plots/stress_grid.svg">SVG</a>)</figcaption></figure>
<h3>Camera-relative positions</h3>
<p>Relative error with positions relative to the eye (the default) and in world coordinates (<code>--no-camera-relative</code>).</p>
<table><tr><th>setting</th><th>variant</th><th>camera-relative</th><th>world</th><th>world / relative</th></tr>{pair_rows}</table>
"""


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: stress_report.py STRESS_DIR")
    d = sys.argv[1]
    body = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>shadebench stress report</title>
<style>body {{ font-family: sans-serif; margin: 2em; max-width: 1500px; }} table {{ border-collapse: collapse; font-size: 12px; }}
td, th {{ border: 1px solid #ccc; padding: 2px 6px; text-align: right; }} figure img {{ max-width: 100%; }}</style></head><body>
<h1>shadebench stress report</h1>
{section(d, d)}
</body></html>
"""
    Folder(d).write_text("report.html", body)
    print(os.path.join(d, "report.html"))


if __name__ == "__main__":
    main()
