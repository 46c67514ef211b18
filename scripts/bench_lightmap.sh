#!/usr/bin/env bash
# The lightmap's trade-off, measured (docs/benchmarks.md, Lightmaps):
#   curve   room-diffuse (no shadows, Ms 0: the reference holds what a lightmap can) at 2e5 triangles,
#           640x360, 8 lights: lightmap's interior PSNR at 2 to 64 texels per unit, stored RGBA32F
#           and RGBA16F, beside texture memory and bake time
#   room    the room (shadows; specular on the boxes and spheres): lightmap and lightmap-spec at 4 to
#           64 texels per unit and pixel (no shadows), timed and scored
#   bake    a 1024x1024 atlas (room-diffuse at 58 texels per unit: 1.05e6 texels) with 8 lights, and
#           the room (shadows) at the same density: bake_ms on a miss, then on a hit in a second
#           process, with the covered texels and rays per second
#   lights  lightmap's frame time on the room from 1 to 64 lights: PROCESSES fresh processes of
#           interleaved rounds (the lightmap reads no light: flat within 10% is the target)
# Then the tables (markdown) and OUT/lightmap.png: interior PSNR against texture memory and bake time.
# Usage: scripts/bench_lightmap.sh [OUT_DIR] [PROCESSES (default 3)]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-$(mktemp -d /tmp/bench-lightmap-XXXXXX)}
processes=${2:-3}
bin=build/shadebench
mkdir -p "$out"
cache=(--ref-cache "$out/cache/reference")  # bakes go beside it ($out/cache/lightmap)

# Densest first, so that the process's one-time costs (threads, first touches of memory) land on the
# longest bake rather than on the shortest.
"$bin" run --scene room-diffuse --triangles 2e5 --lights 8 --size 640x360 --variants lightmap --lightmap-density 64,32,16,8,4,2 \
  --lightmap-format rgba32f --no-timing --quiet "${cache[@]}" --out "$out/curve-rgba32f" >/dev/null
"$bin" run --scene room-diffuse --triangles 2e5 --lights 8 --size 640x360 --variants lightmap --lightmap-density 64,32,16,8,4,2 \
  --no-timing --quiet "${cache[@]}" --out "$out/curve-rgba16f" >/dev/null
"$bin" run --scene room --triangles 2e5 --lights 8 --size 640x360 --variants lightmap,lightmap-spec,pixel --lightmap-density 64,32,16,8,4 \
  --frames 30 --min-time 0.3 --rounds 3 --draw elements --quiet "${cache[@]}" --out "$out/room" >/dev/null
for scene in room-diffuse room; do
  for pass in miss hit; do  # fresh bake cache for the miss; the hit is a second process reading it
    [[ $pass == miss ]] && rm -rf "$out/bake-cache"
    "$bin" run --scene $scene --triangles 2e5 --lights 8 --size 64x36 --variants lightmap --lightmap-density 58 --no-timing --quiet \
      --draw elements --ref-cache "$out/bake-cache/reference" --out "$out/bake-$scene-$pass" >/dev/null
  done
done
"$bin" run --scene room --triangles 2e5 --lights 1,2,4,8,16,32,64 --size 640x360 --variants lightmap --frames 30 --min-time 0.3 \
  --rounds 3 --processes "$processes" --draw elements --no-error --quiet "${cache[@]}" --out "$out/lights" >/dev/null

/usr/bin/python3 - "$out" <<'PY'
import csv, math, re, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]

def rows(name):  # in order of density where there is one
    rs = list(csv.DictReader(open(f"{out}/{name}/results.csv")))
    return sorted(rs, key=lambda r: (r["variant"], float(r["lightmap_density"] or 0)))

def lightmap_mib(r, bytes_per_texel):
    return float(r["lightmap_texels"]) * bytes_per_texel / 2**20

def f(r, col):
    try:
        return float(r[col])
    except (KeyError, ValueError):
        return math.nan

print("## Density sweep, room-diffuse (2e5 triangles, 8 lights, 640x360): interior PSNR, dB")
print("| texels per unit | atlas texels | utilisation | RGBA32F | gain | RGBA16F | gain | MiB (RGBA16F) | bake ms |")
print("|---|---|---|---|---|---|---|---|---|")
c32, c16 = rows("curve-rgba32f"), rows("curve-rgba16f")
for i, (a, b) in enumerate(zip(c32, c16)):
    g32 = f"{f(a, 'interior_psnr_db') - f(c32[i - 1], 'interior_psnr_db'):+.1f}" if i else ""
    g16 = f"{f(b, 'interior_psnr_db') - f(c16[i - 1], 'interior_psnr_db'):+.1f}" if i else ""
    print(f"| {a['lightmap_density']} | {a['lightmap_texels']} | {f(a, 'atlas_utilization'):.3f} | {f(a, 'interior_psnr_db'):.1f} | {g32} "
          f"| {f(b, 'interior_psnr_db'):.1f} | {g16} | {lightmap_mib(b, 8):.2f} | {f(a, 'bake_ms'):.0f} |")

room = rows("room")
print("\n## The room (shadows, 2e5 triangles, 8 lights, 640x360)")
print("| case | interior PSNR dB | lightmap MiB | bake ms | frame ms (median) |")
print("|---|---|---|---|---|")
for r in room:
    mib = f"{lightmap_mib(r, 8):.2f}" if r["lightmap_texels"] else ""
    print(f"| {r['case']} | {f(r, 'interior_psnr_db'):.2f} | {mib} | "
          f"{f(r, 'bake_ms'):.0f} | {f(r, 'frame_ms_median'):.2f} |")

print("\n## Bake and cache, density 58 (8 lights, 2e5 triangles)")
print("| scene | atlas texels | covered | miss: bake ms | rate | hit: bake ms |")
print("|---|---|---|---|---|---|")
for scene in ("room-diffuse", "room"):
    miss, hit = rows(f"bake-{scene}-miss")[0], rows(f"bake-{scene}-hit")[0]
    assert miss["bake_cache"] == "miss" and hit["bake_cache"] == "hit", (miss["bake_cache"], hit["bake_cache"])
    m = re.search(r"baked (\d+) texels in [^;]*?\(([\d.e+]+) M texels/s\)(?:, (\d+) shadow rays \(([\d.e+]+) M rays/s\))?", miss["note"])
    rate = f"{m.group(2)} M texels/s" + (f", {m.group(4)} M rays/s ({m.group(3)} rays)" if m.group(3) else "")
    print(f"| {scene} | {miss['lightmap_texels']} | {m.group(1)} | {f(miss, 'bake_ms'):.0f} | {rate} | {f(hit, 'bake_ms'):.0f} |")

lights = rows("lights")
med = {int(r["lights"]): f(r, "frame_ms_median") for r in lights}
lo, hi = min(med.values()), max(med.values())
print(f"\n## lightmap frame time against lights (room, 2e5 triangles, 640x360, {lights[0]['processes_measured']} processes)")
print("| lights | " + " | ".join(str(k) for k in sorted(med)) + " | max / min |")
print("|---" * (len(med) + 2) + "|")
print("| frame ms | " + " | ".join(f"{med[k]:.2f}" for k in sorted(med)) + f" | {hi / lo:.3f} |")

fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
for name, rs, style, bpt in (("lightmap, RGBA32F (room-diffuse)", c32, "o-", 16), ("lightmap, RGBA16F (room-diffuse)", c16, "s--", 8)):
    axes[0].plot([lightmap_mib(r, bpt) for r in rs], [f(r, "interior_psnr_db") for r in rs], style, label=name)
    axes[1].plot([f(r, "bake_ms") for r in c32], [f(r, "interior_psnr_db") for r in rs], style, label=name)
for variant, style in (("lightmap", "^-"), ("lightmap-spec", "v-")):
    rs = [r for r in room if r["variant"] == variant]
    axes[0].plot([lightmap_mib(r, 8) for r in rs], [f(r, "interior_psnr_db") for r in rs], style, label=f"{variant} (room, shadows)")
    bake = {r["lightmap_density"]: f(r, "bake_ms") for r in room if r["variant"] == "lightmap"}  # lightmap-spec reuses the bake
    axes[1].plot([bake[r["lightmap_density"]] for r in rs], [f(r, "interior_psnr_db") for r in rs], style, label=f"{variant} (room, shadows)")
pixel = next(r for r in room if r["variant"] == "pixel")
for ax in axes:
    ax.axhline(f(pixel, "interior_psnr_db"), color="grey", ls=":", label="pixel (room: no shadows)")
    ax.set_xscale("log")
    ax.set_ylabel("interior PSNR (dB)")
    ax.grid(True, which="both", alpha=0.3)
axes[0].set_xlabel("lightmap texture (MiB; the albedo's 1.5 MiB not counted)")
axes[1].set_xlabel("bake time on a miss (ms, 2 cores)")
axes[0].legend(fontsize=7)
fig.suptitle("Lightmap error against memory and bake time (640x360, 8 lights, 2e5 triangles)", fontsize=10)
fig.tight_layout()
fig.savefig(f"{out}/lightmap.png", dpi=110)
print(f"\nplot: {out}/lightmap.png; folders: {out}")
PY
