#!/usr/bin/python3
"""Which pairing rule the gate needs on this machine, measured on stored `shadebench ab` folders.

Usage: /usr/bin/python3 scripts/bench_pairing.py AB_FOLDERS_DIR
  AB_FOLDERS_DIR holds ab1, ab2, ... (KEEP=DIR scripts/bench_compare.sh writes them).

For each A/A comparison, and again with the new side's frames scaled (every case 8% slower; one case
alone 10% slower, each case in turn), it judges the cases and the suite as compare does (per-process
medians of cpu_ms, Wilcoxon signed-rank on the pairs' log ratios, Hodges-Lehmann interval, Holm over
every case and the suite at 0.01, a 5% threshold), under three rules for the pairs:
  all        every pair (pure pairing)
  drop TOL   pairs whose two processes' calibrations differ by more than TOL are left out
  divide     every pair, each process's values divided by its calibration
The statistics are re-implemented here (exact enumeration), independently of the C++ that compare runs.
Last, the process-to-process spread (sd of the paired log ratios over sqrt 2, pairs within 10%) when a
process's value is the median of its first round's frames, of two rounds', or of all three.
"""
import csv
import glob
import math
import os
import statistics as st
import sys
from collections import defaultdict
from functools import lru_cache


@lru_cache(None)
def signed_rank_counts(n):
    c = [0] * (n * (n + 1) // 2 + 1)
    c[0] = 1
    for k in range(1, n + 1):
        for s in range(len(c) - 1, k - 1, -1):
            c[s] += c[s - k]
    return tuple(c)


def wilcoxon(d):
    """Two-sided exact p of the signed-rank test (no ties expected in medians of floats)."""
    d = [x for x in d if x != 0]
    n = len(d)
    if n == 0:
        return 1.0, 0
    order = sorted(range(n), key=lambda i: abs(d[i]))
    rank = [0] * n
    for j, i in enumerate(order):
        rank[i] = j + 1
    w = sum(rank[i] for i in range(n) if d[i] > 0)
    c = signed_rank_counts(n)
    mean = n * (n + 1) / 4
    extreme = sum(c[s] for s in range(len(c)) if abs(s - mean) >= abs(w - mean) - 1e-9)
    return min(1.0, extreme / 2 ** n), n


def hodges_lehmann(d, confidence=0.95):
    n = len(d)
    walsh = sorted((d[i] + d[j]) / 2 for i in range(n) for j in range(i, n))
    m = len(walsh)
    c = signed_rank_counts(n)
    half, acc, rank = (1 - confidence) / 2 * 2 ** n, 0, 0
    while rank < len(c) and acc + c[rank] <= half:
        acc += c[rank]
        rank += 1
    estimate = walsh[m // 2] if m % 2 else (walsh[m // 2 - 1] + walsh[m // 2]) / 2
    return estimate, (walsh[rank - 1] if rank else -math.inf), (walsh[m - rank] if rank else math.inf)


def verdicts(diffs, alpha=0.01, threshold=0.05):
    tests = {name: (*wilcoxon(d), *hodges_lehmann(d)) for name, d in diffs.items() if d}
    m = len(tests)
    significant, still = {}, True
    for k, name in enumerate(sorted(tests, key=lambda x: tests[x][0])):
        still = still and tests[name][0] <= alpha / (m - k)
        significant[name] = still
    out = {}
    for name, (p, n, est, lo, hi) in tests.items():
        if 2.0 ** (1 - n) > alpha / m:
            out[name] = "inconclusive"
        elif significant[name] and math.exp(est) > 1 + threshold:
            out[name] = "regression"
        elif significant[name] and math.exp(est) < 1 / (1 + threshold):
            out[name] = "improvement"
        elif math.exp(hi) <= 1 + threshold:
            out[name] = "unchanged"
        else:
            out[name] = "inconclusive"
    return out


def load(side, rounds=None):
    values = defaultdict(lambda: defaultdict(list))
    for r in csv.DictReader(open(os.path.join(side, "frames.csv"))):
        if rounds is None or int(r["round"]) in rounds:
            values[r["case"]][int(r["process"])].append(float(r["cpu_ms"]))
    calibration = defaultdict(list)
    for r in csv.DictReader(open(os.path.join(side, "calibration.csv"))):
        calibration[int(r["process"])].append(float(r["cpu_ms"]))
    return ({c: {p: st.median(x) for p, x in ps.items()} for c, ps in values.items()},
            {p: st.median(x) for p, x in calibration.items()})


def diffs(a, ca, b, cb, rule, scale):
    pairs = sorted(p for p in ca if p in cb)
    if rule[0] == "drop":
        pairs = [p for p in pairs if abs(math.log(cb[p] / ca[p])) <= math.log(1 + rule[1])]
    out = {}
    for c in sorted(a):
        d = [math.log(b[c][p] / a[c][p]) + math.log(scale.get(c, 1.0)) for p in pairs]
        if rule[0] == "divide":
            d = [x - math.log(cb[p] / ca[p]) for x, p in zip(d, pairs)]
        out[c] = d
    out["suite"] = [st.mean(out[c][i] for c in sorted(a)) for i in range(len(pairs))]
    return out, len(pairs)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folders = sorted((f for f in glob.glob(os.path.join(sys.argv[1], "ab*")) if os.path.exists(os.path.join(f, "compare.json"))),
                     key=lambda f: int(os.path.basename(f)[2:]))
    rules = [("all", None), ("drop", 0.03), ("drop", 0.05), ("drop", 0.10), ("drop", 0.20), ("divide", None)]
    print(f"{len(folders)} A/A ab comparisons in {sys.argv[1]}")
    print("rule        pairs kept   A/A flagged   A/A inconclusive   every case +8% flagged   one case +10% flagged")
    for rule in rules:
        kept = total = flagged = inconclusive = every = one = cases = 0
        for f in folders:
            a, ca = load(os.path.join(f, "a"))
            b, cb = load(os.path.join(f, "b"))
            d, n = diffs(a, ca, b, cb, rule, {})
            v = verdicts(d)
            kept += n
            total += len([p for p in ca if p in cb])
            flagged += any(x == "regression" for x in v.values())
            inconclusive += any(x == "inconclusive" for x in v.values()) and not any(x == "regression" for x in v.values())
            every += any(x == "regression" for x in verdicts(diffs(a, ca, b, cb, rule, {c: 1.08 for c in a})[0]).values())
            for c in sorted(a):
                one += verdicts(diffs(a, ca, b, cb, rule, {c: 1.10})[0]).get(c) == "regression"
                cases += 1
        name = rule[0] if rule[1] is None else f"drop {rule[1]:.0%}"
        print(f"{name:<11} {kept:>5} of {total:<5} {flagged:>4} of {len(folders):<6} {inconclusive:>6} of {len(folders):<10}"
              f" {every:>8} of {len(folders):<14} {one:>6} of {cases}")
    print("spread of a case between processes, over the cases and comparisons, with the frames of:")
    for label, rounds in (("round 1", {1}), ("rounds 1-2", {1, 2}), ("every round", None)):
        spreads = []
        for f in folders:
            a, ca = load(os.path.join(f, "a"), rounds)
            b, cb = load(os.path.join(f, "b"), rounds)
            d, _ = diffs(a, ca, b, cb, ("drop", 0.10), {})
            spreads += [st.stdev(x) / math.sqrt(2) for c, x in d.items() if c != "suite" and len(x) > 1]
        print(f"  {label:<12} median {st.median(spreads):.4f}, mean {st.mean(spreads):.4f}")


if __name__ == "__main__":
    main()
