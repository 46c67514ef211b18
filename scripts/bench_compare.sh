#!/usr/bin/env bash
# How far the regression gate can be trusted on this machine (docs/ci.md, The gate, measured): PAIRS
# A/A comparisons of the ci workload with `shadebench ab` (this build on both sides), then the same
# pairs again with the new side's frames scaled:
#   A/A        the pairs compare flags (false regressions), and those it calls improved or inconclusive
#   every case slower by EVERY (default 0.08): the pairs that flag it
#   one case   slower by ONE (default 0.10), each case in turn: the share of pairs that flag it
# each with its exact (Clopper-Pearson) 95% interval; each case's process-to-process spread (the sd of
# its paired log ratios over sqrt 2, the noise one process adds); side a of each ab against side b of
# every other (stored baselines of other times, judged as independent runs); and each ab's wall time.
# Usage: scripts/bench_compare.sh [PAIRS] [BUILD_DIR]
#   KEEP=DIR      keep the ab folders in DIR (ab1, ab2, ...; a later call adds the pairs it lacks)
#   REUSE=DIR     judge the ab folders already in DIR, run none
#   RUN_ARGS=...  run options for ab (default: --preset ci)
set -euo pipefail
pairs=${1:-20}
build=${2:-build}
sb="$(cd "$(dirname "$build/shadebench")" && pwd)/shadebench"
[ -x "$sb" ] || { echo "bench_compare: $sb not built (run the README's test command first)" >&2; exit 2; }
read -r -a run_args <<< "${RUN_ARGS:---preset ci}"
if [ -n "${REUSE:-}" ]; then
  runs=$REUSE
elif [ -n "${KEEP:-}" ]; then
  runs=$KEEP
else
  runs=$(mktemp -d)
  trap 'rm -rf "$runs"' EXIT
fi
mkdir -p "$runs"
if [ -z "${REUSE:-}" ]; then
  for i in $(seq 1 "$pairs"); do
    [ -f "$runs/ab$i/compare.json" ] && continue
    rm -rf "$runs/ab$i"
    start=$(date +%s.%N)
    set +e
    "$sb" ab "$sb" "$sb" --out "$runs/ab$i" "${run_args[@]}" --quiet >"$runs/ab$i.log" 2>&1
    rc=$?
    set -e
    [ "$rc" = 2 ] && { echo "bench_compare: ab $i failed (exit 2):" >&2; tail -3 "$runs/ab$i.log" >&2; exit 2; }
    awk -v s="$start" -v e="$(date +%s.%N)" -v i="$i" -v rc="$rc" 'BEGIN {printf "ab %d: exit %d in %.0f s\n", i, rc, e - s}' | tee "$runs/ab$i.time"
  done
fi
/usr/bin/python3 - "$sb" "$runs" "$pairs" "${EVERY:-0.08}" "${ONE:-0.10}" <<'PY'
import csv, json, math, os, shutil, statistics, subprocess, sys, tempfile
sb, runs, pairs, every, one = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
folders = [os.path.join(runs, f"ab{i}") for i in range(1, pairs + 1) if os.path.exists(os.path.join(runs, f"ab{i}", "ab.json"))]

def compare(folder):
    out = subprocess.run([sb, "compare", f"{folder}/a", f"{folder}/b", "--json", f"{folder}/bench.json"], capture_output=True, text=True)
    if out.returncode == 2:
        sys.exit(f"bench_compare: compare failed on {folder}: {out.stderr.strip()}")
    return out.returncode, json.load(open(f"{folder}/bench.json"))

def scaled(folder, factor, only=None):
    """A copy of the ab folder whose b side's frames (every case, or `only`) take `factor` times as long."""
    tmp = tempfile.mkdtemp()
    shutil.copy(f"{folder}/ab.json", tmp)
    os.symlink(os.path.abspath(f"{folder}/a"), f"{tmp}/a")
    os.makedirs(f"{tmp}/b")
    for f in ("meta.json", "results.csv", "calibration.csv"):
        shutil.copy(f"{folder}/b/{f}", f"{tmp}/b/{f}")
    rows = list(csv.reader(open(f"{folder}/b/frames.csv")))
    cols = [rows[0].index("ms"), rows[0].index("cpu_ms")]
    with open(f"{tmp}/b/frames.csv", "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(rows[0])
        for r in rows[1:]:
            if only is None or r[0] == only:
                for c in cols:
                    if r[c]:
                        r[c] = repr(float(r[c]) * factor)
            w.writerow(r)
    return tmp

def clopper_pearson(k, n):
    def cdf(p, k):  # P(X <= k), X ~ Binomial(n, p)
        return sum(math.comb(n, j) * p**j * (1 - p)**(n - j) for j in range(k + 1))
    def solve(f):
        lo, hi = 0.0, 1.0
        for _ in range(100):
            mid = (lo + hi) / 2
            (lo, hi) = (mid, hi) if f(mid) else (lo, mid)
        return (lo + hi) / 2
    lo = 0.0 if k == 0 else solve(lambda p: 1 - cdf(p, k - 1) < 0.025)
    hi = 1.0 if k == n else solve(lambda p: cdf(p, k) > 0.025)
    return lo, hi

def share(k, n):
    lo, hi = clopper_pearson(k, n)
    return f"{k} of {n} [95% interval {lo:.2f}-{hi:.2f}]"

n = len(folders)
if n == 0:
    sys.exit("bench_compare: no ab folders")
aa = [compare(f) for f in folders]
print(f"A/A: {share(sum(rc == 1 for rc, _ in aa), n)} flagged (false regressions)")
print(f"A/A: {share(sum(j['improvements'] > 0 or j['suite']['verdict'] == 'improvement' for _, j in aa), n)} with a false improvement")
print(f"A/A: {share(sum(rc == 3 for rc, _ in aa), n)} inconclusive (exit 3)")
for (rc, j), f in zip(aa, folders):
    bad = [c["case"] for c in j["cases"] if c["verdict"] != "unchanged"]
    if rc != 0 or bad:
        print(f"  {os.path.basename(f)}: exit {rc}; not unchanged: {', '.join(bad) or '-'}; suite {j['suite']['verdict']}")
calib = [j["calibration"]["ratio"] for _, j in aa if j["calibration"]["ratio"]]
print(f"A/A calibration ratio b/a: {min(calib):.4f} to {max(calib):.4f}")
dropped = sum(len(j.get("dropped_pairs", [])) for _, j in aa)
print(f"pairs left out (the calibration moved past {aa[0][1].get('pair_tolerance', 0):.0%} within them): {dropped} of {sum(j.get('pairs', 0) for _, j in aa)}")
cases = [c["case"] for c in aa[0][1]["cases"]]

# Each case's process-to-process spread: the sd of its paired log ratios over sqrt 2, over the pairs
# compare kept, mean over the comparisons.
def per_process(folder, side):
    v = {}
    for r in csv.DictReader(open(f"{folder}/{side}/frames.csv")):
        v.setdefault(r["case"], {}).setdefault(int(r["process"]), []).append(float(r[aa[0][1]["samples"]]))
    return {c: {p: statistics.median(x) for p, x in ps.items()} for c, ps in v.items()}
spread = {c: [] for c in cases}
for f, (_, j) in zip(folders, aa):
    a, b = per_process(f, "a"), per_process(f, "b")
    dropped = set(j.get("dropped_pairs", []))
    for c in cases:
        d = [math.log(b[c][p] / a[c][p]) for p in a[c] if p in b[c] and p not in dropped]
        if len(d) > 1:
            spread[c].append(statistics.stdev(d) / math.sqrt(2))

flagged = 0
for f in folders:
    tmp = scaled(f, 1 + every)
    rc, _ = compare(tmp)
    flagged += rc == 1
    shutil.rmtree(tmp)
print(f"every case {every:.0%} slower: {share(flagged, n)} flagged")
print(f"one case {one:.0%} slower, each case in turn (spread: mean over the pairs):")
for c in cases:
    k = 0
    for f in folders:
        tmp = scaled(f, 1 + one, c)
        rc, j = compare(tmp)
        k += rc == 1 and any(x["case"] == c and x["verdict"] == "REGRESSION" for x in j["cases"])
        shutil.rmtree(tmp)
    s = statistics.mean(spread[c]) if spread[c] else float("nan")
    print(f"  {c:<40} spread {s:.4f}  {share(k, n)}")
# Stored baselines: side a of one ab against side b of another, measured minutes to an hour apart and
# not interleaved, so compared as independent runs with the calibration as the diagnostic.
outcomes = {0: 0, 1: 0, 3: 0}
moved = []
for i, fa in enumerate(folders):
    for k, fb in enumerate(folders):
        if i == k:
            continue
        out = subprocess.run([sb, "compare", f"{fa}/a", f"{fb}/b", "--json", f"{fb}/stored.json"], capture_output=True, text=True)
        if out.returncode == 2:
            sys.exit(f"bench_compare: compare failed: {out.stderr.strip()}")
        outcomes[out.returncode] += 1
        moved.append(json.load(open(f"{fb}/stored.json"))["calibration"]["ratio"])
total = sum(outcomes.values())
if total:
    print(f"stored baselines (a of one ab against b of another, every ordered pair): {share(outcomes[1], total)} flagged, "
          f"{share(outcomes[3], total)} inconclusive, {share(outcomes[0], total)} unchanged")
    print(f"  their calibration ratios: {min(moved):.3f} to {max(moved):.3f}; within 2%: {sum(abs(math.log(m)) <= math.log(1.02) for m in moved)} of {total}")
times = []
for f in folders:
    t = f"{f}.time"
    words = open(t).read().split() if os.path.exists(t) else []
    if len(words) >= 2:
        times.append(float(words[-2]))
if times:
    print(f"ab wall time: {min(times):.0f} to {max(times):.0f} s (median {statistics.median(times):.0f}) over {len(times)} comparisons")
PY
