#!/usr/bin/python3
"""The README's image grid from a run folder: for one configuration, the reference and each variant's
render in the top row, their error heatmaps beneath (black under the reference), each at half size.

Usage: /usr/bin/python3 scripts/make_grid.py RUN_DIR CONFIG [OUT.png]
  CONFIG is the case id without the variant, e.g. spheres-t10000-l8-640x360.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import numpy as np

VARIANTS = ["simple", "vertex", "pixel", "lightmap"]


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
    images = os.path.join(run, "images")
    top, bottom = [], []
    first = os.path.join(images, f"{scene}-{VARIANTS[0]}-{size}")
    if not os.path.exists(first + ".ref.png"):
        sys.exit(f"make_grid: {first}.ref.png not found (run without --no-error?)")
    top.append(half(rgb(first + ".ref.png")))
    bottom.append(np.zeros_like(top[0]))
    for v in VARIANTS:
        base = os.path.join(images, f"{scene}-{v}-{size}")
        if not os.path.exists(base + ".png"):
            sys.exit(f"make_grid: {base}.png not found")
        top.append(half(rgb(base + ".png")))
        bottom.append(half(rgb(base + ".heat.png")))
    grid = np.concatenate([np.concatenate(top, axis=1), np.concatenate(bottom, axis=1)], axis=0)
    mpimg.imsave(out, np.clip(grid, 0.0, 1.0))
    print(out)


if __name__ == "__main__":
    main()
