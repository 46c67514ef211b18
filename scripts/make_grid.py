#!/usr/bin/python3
"""The README's image grid from a run folder: for one configuration, the reference and each variant's
render in the top row, their error heatmaps beneath (black under the reference), each at half size.
The variants are the configuration's cases, in the run's order.

Usage: /usr/bin/python3 scripts/make_grid.py RUN_DIR CONFIG [OUT.png]
  CONFIG is a case id without its variant, e.g. spheres-t10000-l8-640x360.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_folder import RunFolder  # noqa: E402


def rgb(path):
    img = mpimg.imread(path)
    if img.dtype != np.float32 and img.dtype != np.float64:
        img = img.astype(np.float32) / 255.0
    return img[..., :3]


def half(img):  # 2x2 box filter (on the sRGB values: this is a picture for the README, not a measurement)
    h, w = img.shape[0] // 2 * 2, img.shape[1] // 2 * 2
    img = img[:h, :w]
    return (img[0::2, 0::2] + img[1::2, 0::2] + img[0::2, 1::2] + img[1::2, 1::2]) / 4.0


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    run, config = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else os.path.join(run, "grid.png")
    scene, size = config.rsplit("-", 1)
    folder = RunFolder(run)
    ids = [c["case"] for c in folder.cases if c["case"] == f"{scene}-{c['variant']}-{size}" and c["status"] == "ok"]
    if not ids:
        sys.exit(f"make_grid: {run} has no ok case of {config}")
    images = os.path.join(run, "images")
    if not os.path.exists(os.path.join(images, ids[0] + ".ref.png")):
        sys.exit(f"make_grid: {ids[0]}.ref.png not found (run without --no-error?)")
    top = [half(rgb(os.path.join(images, ids[0] + ".ref.png")))]
    bottom = [np.zeros_like(top[0])]
    for i in ids:
        top.append(half(rgb(os.path.join(images, i + ".png"))))
        bottom.append(half(rgb(os.path.join(images, i + ".heat.png"))))
    grid = np.concatenate([np.concatenate(top, axis=1), np.concatenate(bottom, axis=1)], axis=0)
    mpimg.imsave(out, np.clip(grid, 0.0, 1.0))
    print(out)


if __name__ == "__main__":
    main()
