#!/usr/bin/python3
"""Writes a tiny labelled scan sequence in the SemanticKITTI layout, the input of the smoke test
of benchmarks/kitti_labels.py (ctest benchmarks.kitti_labels): OUT/00/velodyne/00000N.bin,
OUT/00/labels/00000N.label, OUT/00/poses.csv.

A simulated spinning LiDAR (32 rings from -25 to 0 degrees, 0.5 degree azimuth steps, 1.73 m
over the ground) driving 1 m a scan along x over flat ground (40 road) past a parked car, a box
of 1.8 x 4 x 1.5 m (10 car), and a moving one (252 moving-car).

usage: make_labelled_scans.py OUT [SCANS]
Exits 77 (ctest: skipped) when Debian's python3 lacks a package the benchmark needs.
"""
import os
import sys

try:
    import numpy as np
    import scipy.spatial  # noqa: F401 (the benchmark's nearest neighbours)
    import matplotlib  # noqa: F401 (its pictures)
    import yaml  # noqa: F401 (its robot config)
except ImportError as e:
    print(f"make_labelled_scans: skipped, {e.name} is not installed (python3-{e.name})")
    sys.exit(77)

HEIGHT = 1.73
# (class, x0, x1, y0, y1, z0, z1) in the world frame, the ground at z = -HEIGHT.
BOXES = [(10, 8.0, 12.0, 3.0, 4.8, -HEIGHT, -HEIGHT + 1.5),
         (252, 14.0, 18.0, -4.5, -2.7, -HEIGHT, -HEIGHT + 1.5)]


def scan(origin, rng):
    el = np.radians(np.linspace(-25.0, 0.0, 32))
    az = np.radians(np.arange(0.0, 360.0, 0.5))
    e, a = np.meshgrid(el, az, indexing="ij")
    d = np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], -1).reshape(-1, 3)
    best = np.full(len(d), np.inf)
    label = np.zeros(len(d), np.uint32)
    with np.errstate(divide="ignore", invalid="ignore"):
        tg = np.where(d[:, 2] < 0, (-HEIGHT - origin[2]) / d[:, 2], np.inf)
        best, label = np.where(tg < best, tg, best), np.where(tg < best, 40, label)
        for cls, *b in BOXES:
            lo, hi = np.array(b[0::2]) - origin, np.array(b[1::2]) - origin
            t1, t2 = lo / d, hi / d
            tn = np.nanmax(np.minimum(t1, t2), axis=1)
            tf = np.nanmin(np.maximum(t1, t2), axis=1)
            hit = (tn <= tf) & (tn > 0) & (tn < best)
            best, label = np.where(hit, tn, best), np.where(hit, cls, label)
    keep = best < 40.0
    p = d[keep] * best[keep, None] + rng.normal(0.0, 0.01, (int(keep.sum()), 3))
    return p, label[keep]


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    out = os.path.join(sys.argv[1], "00")
    scans = int(sys.argv[2]) if len(sys.argv) == 3 else 2
    os.makedirs(os.path.join(out, "velodyne"), exist_ok=True)
    os.makedirs(os.path.join(out, "labels"), exist_ok=True)
    rng = np.random.default_rng(7)
    rows = ["file,stamp,x,y,z,qw,qx,qy,qz"]
    for i in range(scans):
        origin = np.array([1.0 * i, 0.0, 0.0])
        p, lab = scan(origin, rng)
        pts = np.column_stack([p, np.full(len(p), 0.5)]).astype("<f4")
        pts.tofile(os.path.join(out, "velodyne", f"{i:06d}.bin"))
        lab.astype("<u4").tofile(os.path.join(out, "labels", f"{i:06d}.label"))
        rows.append(f"velodyne/{i:06d}.bin,{0.1 * i:.6f},{origin[0]:.6f},{origin[1]:.6f},"
                    f"{origin[2]:.6f},1,0,0,0")
    with open(os.path.join(out, "poses.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print(f"{scans} labelled scans -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
