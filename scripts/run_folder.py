"""A shadebench run folder as the scripts read it: meta.json, results.csv, frames.csv, calibration.csv,
checked against the schema this version writes (docs/results.md; harness/app/run_folder/run_folder.h
is the writer). Cells stay strings; num() reads a number or None."""
import csv
import json
import math
import os
import sys
from collections import defaultdict

SCHEMA = 8  # harness/app/run_folder/run_folder.h, kRunSchema


class RunFolder:
    def __init__(self, path):
        self.path = path
        try:
            self.meta = json.load(open(os.path.join(path, "meta.json")))
            if self.meta.get("schema") != SCHEMA:
                sys.exit(f"{path}: run folder schema {self.meta.get('schema', 'none (older)')}, "
                         f"these scripts read schema {SCHEMA}: run it again with this version")
            self.cases = list(csv.DictReader(open(os.path.join(path, "results.csv"))))
            self.frames = defaultdict(list)  # case -> frame rows
            for f in csv.DictReader(open(os.path.join(path, "frames.csv"))):
                self.frames[f["case"]].append(f)
            self.calibration = list(csv.DictReader(open(os.path.join(path, "calibration.csv"))))
        except (OSError, json.JSONDecodeError, csv.Error, KeyError) as e:
            sys.exit(f"{path}: not a readable run folder ({e})")

    def variants(self):
        """The variants in the registry's order (meta.json), then any others the cases name."""
        names = [v["name"] for v in self.meta.get("variants", [])]
        return names + [c["variant"] for c in self.cases if c["variant"] not in names]


def write_text_atomic(path, text):
    """Writes text under a temporary name beside path, then renames it into place."""
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def num(row, col):
    try:
        v = float(row.get(col, ""))
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None
