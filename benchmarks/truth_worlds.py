"""Scores the map on generated worlds, seed after seed, per kind of surface.

For each seed, `octotrav scenario generate` writes the world's scene files and `octotrav
scenario run --json` runs each resolution asked for (the shipped configuration, 0.05 m and 30 m,
and 0.1 m). Printed per resolution: for each kind of surface and for the whole world, the median
and the worst seed of F1 (of non_traversable on stairs and obstacle tops), hazard recall, unsafe
cells as a share of the hazard cells and the unknown share, against the targets of a generated
world; then every miss per seed, as lines of the known-miss file (tests/truth/known_misses.txt).
docs/scenarios.md, "Generated worlds", has the definitions.

Usage: /usr/bin/python3 benchmarks/truth_worlds.py --bin build/bin [--seeds 1-50]
           [--res 0.05,0.10] [--jobs 1] [--json FILE] [--keep DIR]
The build needs the `octotrav` program (tools) in Release.
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

KINDS = ["floor", "deck", "ramp", "stairs", "near_hazard", "other"]
# The targets of a generated world (scenarios/src/Expectations.cpp, kind `generated`).
F1_TARGET = {"floor": 0.95, "deck": 0.95, "ramp": 0.90, "stairs": 0.90}
UNSAFE_SHARE_MAX = 0.005
HAZARD_RECALL_MIN = 0.90
FILES = {"0.05": "world_{}.yaml", "0.10": "world_{}_res010.yaml"}


def seeds_of(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.extend(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def run_seed(octotrav, seed, resolutions, folder):
    """Generates one world and runs it at each resolution; returns {res: scores JSON}."""
    out_dir = os.path.join(folder, str(seed))
    subprocess.run([octotrav, "scenario", "generate", "--seed", str(seed), "--out", out_dir],
                   check=True, capture_output=True, text=True)
    results = {}
    for res in resolutions:
        scene = os.path.join(out_dir, FILES[res].format(seed))
        t0 = time.monotonic()
        p = subprocess.run([octotrav, "scenario", "run", scene, "--quiet", "--json"],
                           capture_output=True, text=True)
        if p.returncode not in (0, 1):
            raise RuntimeError("seed %d at %s m: exit %d: %s" % (seed, res, p.returncode,
                                                                 p.stderr.strip()))
        r = json.loads(p.stdout)[0]
        r["wall_s"] = time.monotonic() - t0
        results[res] = r
    return results


def figures(r):
    """The figures of one run: per kind and 'all' -> dict of F1, recall, unsafe, unknown."""
    out = {}
    for k in r["kinds"]:
        out[k["name"]] = {
            "cells": k["observed"],
            "f1": k["kind_f1"] if k["observed"] else None,
            "recall": k["hazard_recall"] if k["hazards_observed"] else None,
            "unsafe": k["unsafe_share_of_hazards"] if k["hazards"] else None,
            "unsafe_cells": k["unsafe_cells"],
            "hazards": k["hazards"],
            "unknown": k["unknown_share"] if k["observed"] else None,
        }
    a = r["scores"][0]
    out["all"] = {
        "cells": a["observed"], "f1": a["f1"], "recall": a["hazard_recall"],
        "unsafe": a["unsafe_share_of_hazards"], "unsafe_cells": a["unsafe_cells"],
        "hazards": a["hazards"], "unknown": a["unknown_share"],
    }
    return out


def summary(values, worst_is_max):
    """(median, worst value, worst seed) of [(seed, value)] with the Nones left out."""
    vals = [(s, v) for s, v in values if v is not None]
    if not vals:
        return None, None, None
    med = statistics.median(v for _, v in vals)
    s, w = (max if worst_is_max else min)(vals, key=lambda sv: sv[1])
    return med, w, s


def fmt(v, pct=False):
    if v is None:
        return "-"
    return "%.2f%%" % (100 * v) if pct else "%.3f" % v


def report(res, runs):
    seeds = sorted(runs)
    print("\n## %s m (%d seeds: %s)\n" % (res, len(seeds), ",".join(map(str, seeds))))
    print("| kind | cells (median) | F1 median | F1 worst (seed) | target | met | "
          "hazard recall median | worst (seed) | unsafe/hazards median | worst (seed) | "
          "unknown median |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for kind in KINDS + ["all"]:
        per = [(s, figures(runs[s]).get(kind, {})) for s in seeds]
        cells = statistics.median(f.get("cells", 0) for _, f in per)
        f1m, f1w, f1s = summary([(s, f.get("f1")) for s, f in per], False)
        rm, rw, rs = summary([(s, f.get("recall")) for s, f in per], False)
        um, uw, us = summary([(s, f.get("unsafe")) for s, f in per], True)
        km, _, _ = summary([(s, f.get("unknown")) for s, f in per], True)
        target = F1_TARGET.get(kind)
        if kind == "all":
            met = sum(1 for _, f in per if f["unsafe"] is not None and
                      f["unsafe"] <= UNSAFE_SHARE_MAX and f["recall"] >= HAZARD_RECALL_MIN)
            target_txt = "unsafe <= 0.5%, recall >= 90%"
        elif target is not None:
            met = sum(1 for _, f in per if f.get("f1") is not None and f["f1"] >= target)
            target_txt = "F1 >= %.2f" % target
        else:
            met, target_txt = None, "-"
        print("| %s | %d | %s | %s (%s) | %s | %s | %s | %s (%s) | %s | %s (%s) | %s |" % (
            kind, cells, fmt(f1m), fmt(f1w), f1s if f1s is not None else "-", target_txt,
            "-" if met is None else "%d/%d" % (met, len(seeds)), fmt(rm), fmt(rw),
            rs if rs is not None else "-", fmt(um, True), fmt(uw, True),
            us if us is not None else "-", fmt(km, True)))
    print("\nMisses per seed (scene check: figures), as known-miss lines:")
    for s in seeds:
        r = runs[s]
        for f in r["failures"]:
            check, _, words = f.partition(": ")
            print("%-18s %-16s # %s" % (r["scenario"], check, words))
    walls = [runs[s]["wall_s"] for s in seeds]
    print("\nwall clock per run: median %.1f s, longest %.1f s" % (statistics.median(walls),
                                                                   max(walls)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True, help="folder of the octotrav program")
    ap.add_argument("--seeds", default="1-50", help="e.g. 1-50 or 1,4,9 (default 1-50)")
    ap.add_argument("--res", default="0.05,0.10", help="0.05 (shipped), 0.10 or both")
    ap.add_argument("--jobs", type=int, default=1, help="seeds run at once (default 1)")
    ap.add_argument("--json", help="also write every run's scores to this file")
    ap.add_argument("--keep", help="keep the scene files in this folder")
    args = ap.parse_args()
    octotrav = os.path.join(args.bin, "octotrav")
    if not os.access(octotrav, os.X_OK):
        sys.exit("truth_worlds: no octotrav program in '%s'" % args.bin)
    resolutions = [r.strip() for r in args.res.split(",")]
    for r in resolutions:
        if r not in FILES:
            sys.exit("truth_worlds: --res takes 0.05 and/or 0.10, not '%s'" % r)
    seeds = seeds_of(args.seeds)
    folder = args.keep or tempfile.mkdtemp(prefix="truth_worlds_")
    runs = {r: {} for r in resolutions}
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(run_seed, octotrav, s, resolutions, folder): s for s in seeds}
        for fut in concurrent.futures.as_completed(futures):
            s = futures[fut]
            for r, result in fut.result().items():
                runs[r][s] = result
            print("seed %d done (%.0f s)" % (s, time.monotonic() - t0), file=sys.stderr)
    print("# Generated worlds: the map against the truth per kind of surface")
    for r in resolutions:
        report(r, runs[r])
    if args.json:
        with open(args.json, "w") as f:
            json.dump(runs, f, indent=1)


if __name__ == "__main__":
    main()
