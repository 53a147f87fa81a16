#!/usr/bin/python3
"""Real LiDAR with per-point labels: OctoTrav's answers on labelled ground and obstacles,
beside a plain 2.5D elevation grid built from the same scans.

usage: benchmarks/kitti_labels.py --octotrav OCTOTRAV ROOT [SEQ ...] [options] [-- BUILD_ARGS]

ROOT holds one folder per sequence (SemanticKITTI layout): velodyne/NNNNNN.bin (KITTI float32
x, y, z, remission in the sensor frame), labels/NNNNNN.label (uint32 a point, low 16 bits the
semantic class), poses.csv (file,stamp,x,y,z,qw,qx,qy,qz: the sensor in the map frame). With no
SEQ every folder of ROOT that holds a poses.csv is scored. One map per sequence is built with
`octotrav build` (the robot of --robot, else the shipped one; BUILD_ARGS after `--` go to
`octotrav build` as they are) and asked with `octotrav query`. benchmarks/README.md, "Real
labelled LiDAR", defines every figure.

Exit status: 0 every pooled target met (or --exit-zero), 1 a target missed, 2 bad usage or
input.
"""
import argparse
import csv
import os
import platform
import shlex
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))

# SemanticKITTI's classes (semantic-kitti.yaml). Moving objects (252-259) and 0 unlabeled /
# 1 outlier are neither ground nor obstacle: in a map of several frames the ground a moving car
# left is rightly free.
GROUND = {40: "road", 44: "parking", 48: "sidewalk", 49: "other-ground", 60: "lane-marking",
          72: "terrain"}
STATIC_OBJECTS = {10: "car", 11: "bicycle", 13: "bus", 15: "motorcycle", 16: "on-rails",
                  18: "truck", 20: "other-vehicle", 30: "person", 31: "bicyclist",
                  32: "motorcyclist", 50: "building", 51: "fence", 52: "other-structure",
                  70: "vegetation", 71: "trunk", 80: "pole", 81: "traffic-sign",
                  99: "other-object"}
NAMES = {**GROUND, **STATIC_OBJECTS, 0: "unlabeled", 1: "outlier"}

RANGE = (3.0, 25.0)        # places taken strictly inside this horizontal range of their scan
DIAG_RANGE = (3.0, 30.0)   # ground queried for the range breakdown
LOCAL_CELL = 2.0           # the local ground height: median of the ground in 2 m x 2 m cells
BLOCK_DZ = (0.25, 0.5)     # blocking: over the 0.2 m step limit, under the 0.5 m clearance
OPEN_MIN = 1.0             # open ground: no blocking point within 1 m
MARGIN = (0.6, 1.0)        # margin ground: the 0.35 m footprint clears the obstacle
FOOTPRINT = (0.05, 0.30)   # footprint band: the footprint would overlap the obstacle

# Targets on the pooled figures: (key, label, target text, passes(value)).
MEASURES = [
    ("open", "open-ground recall", ">= 97%", lambda v: v >= 0.97),
    ("margin", "margin recall", ">= 92%", lambda v: v >= 0.92),
    ("unsafe", "unsafe", "<= 0.5%", lambda v: v <= 0.005),
    ("footprint", "footprint unsafe", "<= 1%", lambda v: v <= 0.01),
]
STATES = ("traversable", "non_traversable", "unknown")
QUERY_BATCH = 30000        # points per `octotrav query` call (under 1 MB of arguments)


def fail(msg):
    print(f"kitti_labels: {msg}", file=sys.stderr)
    sys.exit(2)


# ---------------------------------------------------------------------------------------------
# Input

def rotation(qw, qx, qy, qz):
    """Rotation matrix of a quaternion (normalised first)."""
    q = np.array([qw, qx, qy, qz], float)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([
        [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]])


class Sequence:
    """Every point of a sequence in the map frame: xyz, class, horizontal range from the sensor of
    its own scan, 3D range, scan index; and the sensor positions."""

    def __init__(self, folder):
        self.folder = folder
        path = os.path.join(folder, "poses.csv")
        try:
            rows = list(csv.DictReader(open(path, newline="")))
        except OSError as e:
            fail(f"{path}: {e.strerror}")
        if not rows or not {"file", "x", "y", "z", "qw", "qx", "qy", "qz"} <= set(rows[0]):
            fail(f"{path}: no rows, or not the header file,stamp,x,y,z,qw,qx,qy,qz")
        xyz, cls, rng, rng3, scan, sensors = [], [], [], [], [], []
        for i, row in enumerate(rows):
            scan_path = os.path.join(folder, row["file"])
            stem = os.path.splitext(os.path.basename(row["file"]))[0]
            label_path = os.path.join(folder, "labels", stem + ".label")
            try:
                raw = np.fromfile(scan_path, dtype="<f4")
                lab = np.fromfile(label_path, dtype="<u4")
            except OSError as e:
                fail(f"{e.filename}: {e.strerror}")
            if raw.size % 4 or raw.size // 4 != lab.size:
                fail(f"{scan_path}: {raw.size / 4:g} points but {lab.size} labels")
            p = raw.reshape(-1, 4)[:, :3].astype(np.float64)
            R = rotation(*(float(row[k]) for k in ("qw", "qx", "qy", "qz")))
            t = np.array([float(row[k]) for k in ("x", "y", "z")])
            xyz.append(p @ R.T + t)
            cls.append((lab & 0xFFFF).astype(np.int64))
            rng.append(np.hypot(p[:, 0], p[:, 1]))
            rng3.append(np.linalg.norm(p, axis=1))
            scan.append(np.full(len(p), i, np.int32))
            sensors.append(t)
        self.xyz, self.cls = np.concatenate(xyz), np.concatenate(cls)
        self.range, self.range3 = np.concatenate(rng), np.concatenate(rng3)
        self.scan, self.sensors = np.concatenate(scan), np.array(sensors)
        self.scans = len(rows)


def cell_keys(xy, size):
    """One int64 key per 2D cell of edge `size` (floor of the coordinate over the edge)."""
    ij = np.floor(xy / size).astype(np.int64)
    return (ij[:, 0] + (1 << 30)) * (1 << 31) + (ij[:, 1] + (1 << 30))


class Places:
    """The labelled places of one sequence and what each measure takes of them."""

    def __init__(self, s):
        is_g = np.isin(s.cls, list(GROUND))
        is_o = np.isin(s.cls, list(STATIC_OBJECTS))
        g, o = np.flatnonzero(is_g), np.flatnonzero(is_o)
        # Local ground height: the median height of the sequence's ground points in the point's
        # 2 m x 2 m cell (every range); an obstacle point in a cell without ground has none.
        gk = cell_keys(s.xyz[g, :2], LOCAL_CELL)
        order = np.lexsort((s.xyz[g, 2], gk))
        keys, start, count = np.unique(gk[order], return_index=True, return_counts=True)
        zs = s.xyz[g[order], 2]
        med = (zs[start + (count - 1) // 2] + zs[start + count // 2]) / 2
        ok = cell_keys(s.xyz[o, :2], LOCAL_CELL)
        if len(keys):
            pos = np.minimum(np.searchsorted(keys, ok), len(keys) - 1)
            local = np.where(keys[pos] == ok, med[pos], np.nan)
        else:
            local = np.full(len(o), np.nan)
        with np.errstate(invalid="ignore"):
            dz = s.xyz[o, 2] - local
            blocking = (dz > BLOCK_DZ[0]) & (dz <= BLOCK_DZ[1])
        self.block = o[blocking]                    # point indices of the blocking points
        self.block_ground_z = local[blocking]       # the local ground under each
        # Ground 3-30 m from its sensor (the measures take 3-25 m of it): the distance to the
        # nearest blocking point (horizontal) and that point.
        inside = lambda r, lo_hi: (r > lo_hi[0]) & (r < lo_hi[1])
        self.ground = g[inside(s.range[g], DIAG_RANGE)]
        if len(self.block):
            d, j = cKDTree(s.xyz[self.block, :2]).query(s.xyz[self.ground, :2])
        else:
            d, j = np.full(len(self.ground), np.inf), np.zeros(len(self.ground), int)
        self.ground_dist = d
        self.ground_nearest = self.block[j] if len(self.block) else np.full(len(d), -1)
        near = inside(s.range[self.ground], RANGE)
        # Indices into self.ground of each ground measure; into self.block of the unsafe places.
        self.sets = {
            "open": np.flatnonzero(near & (d > OPEN_MIN)),
            "margin": np.flatnonzero(near & (d >= MARGIN[0]) & (d <= MARGIN[1])),
            "footprint": np.flatnonzero(near & (d >= FOOTPRINT[0]) & (d <= FOOTPRINT[1])),
            "unsafe": np.flatnonzero(inside(s.range[self.block], RANGE)),
        }

    def sample(self, n, seed):
        """At most n places of each measure and of the range breakdown's ground, drawn at random;
        returns the ground indices to query."""
        rng = np.random.default_rng(seed)
        pick = lambda a: a if len(a) <= n else np.sort(rng.choice(a, n, replace=False))
        keep = pick(np.arange(len(self.ground)))
        for k in self.sets:
            self.sets[k] = pick(self.sets[k])
        return np.union1d(keep, np.concatenate([self.sets[k] for k in ("open", "margin",
                                                                       "footprint")]))


# ---------------------------------------------------------------------------------------------
# OctoTrav

class Answers:
    """What a map answered for a list of places: state (index into STATES), t, sigma2,
    inferred, and z: the centre height of the surface voxel that answered (the place's own
    height when none did; t is NaN then)."""

    def __init__(self, n):
        self.state = np.full(n, 2, np.int8)
        self.z = np.full(n, np.nan)
        self.t = np.full(n, np.nan)
        self.sigma2 = np.full(n, np.nan)
        self.inferred = np.zeros(n, bool)


def query(octotrav, robot_args, map_path, pts):
    out = Answers(len(pts))
    code = {s: i for i, s in enumerate(STATES)}
    for a in range(0, len(pts), QUERY_BATCH):
        chunk = pts[a:a + QUERY_BATCH]
        cmd = [octotrav, "query", *robot_args, map_path] + ["%.3f" % v for v in chunk.ravel()]
        r = subprocess.run(cmd, capture_output=True, text=True)
        lines = [ln.split() for ln in r.stdout.splitlines() if ln.strip()]
        if r.returncode != 0 or len(lines) != len(chunk):
            fail(f"octotrav query {map_path} failed (exit {r.returncode}, {len(lines)} of "
                 f"{len(chunk)} answers): {r.stderr.strip()[-300:]}")
        for k, f in enumerate(lines):
            out.state[a + k] = code[f[3]]
            out.z[a + k] = float(f[2])
            out.t[a + k] = float(f[4])
            out.sigma2[a + k] = float(f[5])
            out.inferred[a + k] = "inferred" in f[6].split(",")
    return out


def build_map(octotrav, build_args, folder, map_path):
    t0 = time.monotonic()
    r = subprocess.run([octotrav, "build", *build_args, "--out", map_path, folder],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"octotrav build {folder} failed (exit {r.returncode}): "
             f"{r.stderr.strip().splitlines()[-1:] }")
    summary = dict(ln.split(": ", 1) for ln in r.stderr.splitlines() if ": " in ln)
    summary["wall_s"] = time.monotonic() - t0
    return summary


# ---------------------------------------------------------------------------------------------
# The 2.5D elevation grid baseline

def read_robot(path):
    """The figures of equation (1) from a robot config (yaml)."""
    import yaml
    with open(path) as f:
        y = yaml.safe_load(f)
    tr = y["traversability"]
    return {"step": float(tr["critical"]["step_height_m"]),
            "slope": float(tr["critical"]["slope_deg"]),
            "rough": float(tr["critical"]["roughness_m"]),
            "w": (float(tr["weights"]["step"]), float(tr["weights"]["slope"]),
                  float(tr["weights"]["roughness"])),
            "t_th": float(y["thresholds"]["t_threshold"]),
            "max_range": float(y["map"]["max_range_m"])}


class ElevationGrid:
    """A plain 2.5D elevation grid: 0.1 m cells holding the highest point of any scan that fell
    in them (every point within the robot's max range, labels unused). Each cell's window is the
    occupied cells whose centres lie within 0.3 m of its own: a least-squares plane z = a x +
    b y + c through their heights (the least-norm one where they lie on a line) gives the slope,
    the RMS of the heights about it the roughness, the largest |height difference| to the cell
    the step; equation (1) with the robot's critical values and weights (t = 1 when one reaches
    its critical value), traversable when t < t_th. Fewer than 3 cells in the window, or no
    point in the cell: unknown. A 2.5D grid has one height per column: the query's z is not
    used."""

    CELL = 0.1
    WINDOW = 0.3
    MIN_CELLS = 3

    def __init__(self, seq, robot):
        keep = (seq.range3 > 0) & (seq.range3 <= robot["max_range"]) & \
            np.isfinite(seq.xyz).all(axis=1)
        p = seq.xyz[keep]
        ij = np.floor(p[:, :2] / self.CELL).astype(np.int64)
        self.lo = ij.min(axis=0) - 4
        ij -= self.lo
        shape = tuple(ij.max(axis=0) + 5)
        top = np.full(shape, -np.inf)
        np.maximum.at(top, (ij[:, 0], ij[:, 1]), p[:, 2])
        occ = np.isfinite(top)
        z = np.where(occ, top, 0.0)
        w = int(round(self.WINDOW / self.CELL))
        offsets = [(di, dj) for di in range(-w, w + 1) for dj in range(-w, w + 1)
                   if di * di + dj * dj <= w * w + 1e-9]
        sums = {k: np.zeros(shape) for k in ("n", "x", "y", "z", "xx", "xy", "yy", "xz", "yz",
                                             "zz")}
        step = np.zeros(shape)
        H, W = shape
        for di, dj in offsets:
            # Neighbour (i + di, j + dj) of each cell (i, j), inside the array.
            src = (slice(max(di, 0), H + min(di, 0)), slice(max(dj, 0), W + min(dj, 0)))
            dst = (slice(max(-di, 0), H + min(-di, 0)), slice(max(-dj, 0), W + min(-dj, 0)))
            m = occ[src] & occ[dst]
            dz = np.where(m, z[src] - z[dst], 0.0)     # relative to the cell's own height
            x, y = di * self.CELL, dj * self.CELL
            sums["n"][dst] += m
            sums["x"][dst] += m * x
            sums["y"][dst] += m * y
            sums["z"][dst] += dz
            sums["xx"][dst] += m * x * x
            sums["xy"][dst] += m * x * y
            sums["yy"][dst] += m * y * y
            sums["xz"][dst] += x * dz
            sums["yz"][dst] += y * dz
            sums["zz"][dst] += dz * dz
            step[dst] = np.maximum(step[dst], np.abs(dz))
        n = np.maximum(sums["n"], 1)
        mean = {k: sums[k] / n for k in ("x", "y", "z")}
        cov = lambda a, b, ab: sums[ab] / n - mean[a] * mean[b]
        cxx, cxy, cyy = cov("x", "x", "xx"), cov("x", "y", "xy"), cov("y", "y", "yy")
        cxz, cyz, czz = cov("x", "z", "xz"), cov("y", "z", "yz"), cov("z", "z", "zz")
        A = np.stack([np.stack([cxx, cxy], -1), np.stack([cxy, cyy], -1)], -2)
        ab = np.einsum("...ij,...j->...i", np.linalg.pinv(A, rcond=1e-3, hermitian=True),
                       np.stack([cxz, cyz], -1))
        slope = np.degrees(np.arctan(np.hypot(ab[..., 0], ab[..., 1])))
        rough = np.sqrt(np.maximum(0.0, czz - ab[..., 0] * cxz - ab[..., 1] * cyz))
        wh, ws, wr = robot["w"]
        t = wh * step / robot["step"] + ws * slope / robot["slope"] + wr * rough / robot["rough"]
        t = np.where((step >= robot["step"]) | (slope >= robot["slope"]) |
                     (rough >= robot["rough"]), 1.0, t)
        self.state = np.where(t < robot["t_th"], 0, 1).astype(np.int8)
        self.state[~occ | (sums["n"] < self.MIN_CELLS)] = 2
        self.t = np.where(self.state == 2, np.nan, t)
        self.top = np.where(occ, top, np.nan)

    def query(self, pts):
        ij = np.floor(pts[:, :2] / self.CELL).astype(np.int64) - self.lo
        inside = (ij >= 0).all(axis=1) & (ij[:, 0] < self.state.shape[0]) & \
            (ij[:, 1] < self.state.shape[1])
        out = Answers(len(pts))
        i, j = ij[inside, 0], ij[inside, 1]
        out.state[inside] = self.state[i, j]
        out.t[inside] = self.t[i, j]
        out.z[inside] = self.top[i, j]
        return out


# ---------------------------------------------------------------------------------------------
# Scoring

class Tally:
    """Counts of one measure: places, answered traversable / non_traversable / unknown."""

    def __init__(self, states=None):
        self.c = np.zeros(3, np.int64)
        if states is not None:
            self.c += np.bincount(states, minlength=3)[:3]

    def __iadd__(self, o):
        self.c += o.c
        return self

    @property
    def n(self):
        return int(self.c.sum())

    def share(self, k=0):
        return self.c[k] / self.n if self.n else float("nan")


def score(places, ground_ans, unsafe_ans):
    """Tallies of the four measures from the answers on the ground and on the unsafe places."""
    t = {k: Tally(ground_ans.state[places.sets[k]]) for k in ("open", "margin", "footprint")}
    t["unsafe"] = Tally(unsafe_ans.state[places.sets["unsafe"]])
    return t


def pct(v, digits=1):
    return "-" if v != v else f"{100 * v:.{digits}f}%"


class Table:
    def __init__(self, head):
        self.head, self.rows = head, []

    def add(self, *row):
        self.rows.append([str(x) for x in row])

    def show(self, out=sys.stdout):
        widths = [max(len(r[i]) for r in self.rows + [self.head]) for i in range(len(self.head))]
        line = lambda r: "| " + " | ".join(c.ljust(w) for c, w in zip(r, widths)) + " |"
        print(line(self.head), file=out)
        print("|" + "|".join("-" * (w + 2) for w in widths) + "|", file=out)
        for r in self.rows:
            print(line(r), file=out)
        print(file=out)


def measure_rows(table, name, ours, grid):
    ok_all = True
    for key, label, target, passes in MEASURES:
        o = ours[key]
        v = o.share(0)
        ok = o.n > 0 and passes(v)
        ok_all &= ok
        digits = 1 if key in ("open", "margin") else 2
        g = pct(grid[key].share(0), digits) if grid else "-"
        table.add(name, label, pct(v, digits), o.n, pct(o.share(2), 1), g, target,
                  "yes" if ok else "**no**")
    return ok_all


def state_row(table, first, tally, extra=()):
    table.add(*first, tally.n, *(pct(tally.share(k)) for k in range(3)), *extra)


# ---------------------------------------------------------------------------------------------
# Diagnostics: the failing places as CSV and a top-down picture

def failing(places, ground_ans, unsafe_ans):
    """(measure, indices) of the places each measure counts against us."""
    g, u = ground_ans.state, unsafe_ans.state
    return [("open", places.sets["open"][g[places.sets["open"]] != 0]),
            ("margin", places.sets["margin"][g[places.sets["margin"]] != 0]),
            ("unsafe", places.sets["unsafe"][u[places.sets["unsafe"]] == 0]),
            ("footprint", places.sets["footprint"][g[places.sets["footprint"]] == 0])]


def dump_csv(path, name, seq, places, ground_ans, unsafe_ans, grid_g, grid_u, write_header):
    with open(path, "a", newline="") as f:
        w = csv.writer(f)
        if write_header:
            w.writerow(["x", "y", "z", "seq", "measure", "state", "t", "sigma2", "inferred",
                        "answer_dz_m", "label", "class", "range_m", "scan", "block_dist_m",
                        "block_label", "block_class", "grid_state"])
        for measure, idx in failing(places, ground_ans, unsafe_ans):
            for i in idx:
                if measure == "unsafe":
                    p = places.block[i]
                    x, y = seq.xyz[p, :2]
                    z = places.block_ground_z[i]
                    a, lab, dist, bl, gs = unsafe_ans, seq.cls[p], 0.0, seq.cls[p], grid_u.state[i]
                else:
                    p = places.ground[i]
                    x, y, z = seq.xyz[p]
                    nb = places.ground_nearest[i]
                    a, lab, gs = ground_ans, seq.cls[p], grid_g.state[i]
                    dist = places.ground_dist[i]
                    bl = seq.cls[nb] if nb >= 0 else -1
                # The surface voxel that answered, over or under the place (empty: none did).
                dz = a.z[i] - z if np.isfinite(a.t[i]) else np.nan
                w.writerow([f"{x:.3f}", f"{y:.3f}", f"{z:.3f}", name, measure, STATES[a.state[i]],
                            f"{a.t[i]:.4f}", f"{a.sigma2[i]:.6f}", int(a.inferred[i]),
                            "" if dz != dz else f"{dz:.3f}", lab, NAMES.get(int(lab), "?"),
                            f"{seq.range[p]:.2f}", seq.scan[p], f"{dist:.3f}", bl,
                            NAMES.get(int(bl), "-"), STATES[gs]])


def picture(path, name, seq, places, ground_ans, unsafe_ans, grid_g):
    """Three top-down panels of the ground 3-30 m from the sensor: what OctoTrav answered, what
    the 2.5D grid answered, and the places each measure counts against OctoTrav; blocking points
    black, the sensor's path a black line."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    gxy = seq.xyz[places.ground, :2]
    if not len(gxy):
        return
    lo, hi = gxy.min(axis=0) - 1, gxy.max(axis=0) + 1
    bxy = seq.xyz[places.block, :2]
    bxy = bxy[((bxy >= lo) & (bxy <= hi)).all(axis=1)]
    colours = np.array([[0.20, 0.70, 0.25], [0.85, 0.15, 0.15], [0.55, 0.55, 0.60]])
    aspect = (hi[1] - lo[1]) / (hi[0] - lo[0])
    fig, axes = plt.subplots(1, 3, figsize=(27, 9 * min(2.0, max(0.5, aspect)) + 0.8), dpi=100,
                             sharex=True, sharey=True)
    dot = lambda label, c, m="o": Line2D([], [], ls="", marker=m, color=c, markerfacecolor=c,
                                         label=label)
    state_handles = [dot(f"ground: {STATES[k]}", colours[k]) for k in range(3)] + \
        [dot("blocking point", "k")]
    for ax, ans, title in ((axes[0], ground_ans, "OctoTrav"), (axes[1], grid_g, "2.5D grid")):
        # Traversable drawn first, then unknown, non_traversable on top: the misses show.
        order = np.argsort(np.array([0, 2, 1])[ans.state], kind="stable")
        ax.scatter(gxy[order, 0], gxy[order, 1], s=0.2, c=colours[ans.state[order]],
                   linewidths=0, rasterized=True)
        ax.set_title(f"{title}: the ground's answers")
        ax.legend(handles=state_handles, loc="upper left", fontsize=9, framealpha=0.85)
    ax = axes[2]
    ax.scatter(gxy[:, 0], gxy[:, 1], s=0.2, c=[[0.85, 0.85, 0.85]], linewidths=0,
               rasterized=True)
    handles = [dot("ground (any answer)", [0.8, 0.8, 0.8])]
    for measure, idx in failing(places, ground_ans, unsafe_ans):
        if measure in ("open", "margin"):
            # Recall misses, by what was answered: non_traversable or unknown.
            for k, c in ((1, "#d01010"), (2, "#2050e0")):
                sel = idx[ground_ans.state[idx] == k]
                xy = seq.xyz[places.ground[sel], :2]
                ax.scatter(xy[:, 0], xy[:, 1], s=1.5 if measure == "open" else 4,
                           marker="o" if measure == "open" else "s", c=c, linewidths=0,
                           rasterized=True)
                handles.append(dot(f"{measure} ground answered {STATES[k]} ({len(sel)})", c,
                                   "o" if measure == "open" else "s"))
        else:
            xy = seq.xyz[(places.block if measure == "unsafe" else places.ground)[idx], :2]
            c = "#e000e0" if measure == "unsafe" else "#ff8c00"
            m = "x" if measure == "unsafe" else "+"
            ax.scatter(xy[:, 0], xy[:, 1], s=30, marker=m, c=c, linewidths=1.2)
            handles.append(Line2D([], [], ls="", marker=m, color=c,
                                  label=f"{measure} answered traversable ({len(idx)})"))
    ax.set_title("failing places (OctoTrav)")
    ax.legend(handles=handles + [dot("blocking point", "k")], loc="upper left", fontsize=9,
              framealpha=0.85)
    for ax in axes:
        ax.scatter(bxy[:, 0], bxy[:, 1], s=0.8, c="k", linewidths=0, rasterized=True)
        ax.plot(seq.sensors[:, 0], seq.sensors[:, 1], "k-", lw=1.5)
        ax.plot(seq.sensors[:1, 0], seq.sensors[:1, 1], "k^", ms=8)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.grid(True, lw=0.3, alpha=0.5)
    axes[0].set_ylabel("y [m]")
    fig.suptitle(f"sequence {name}: labelled ground {DIAG_RANGE[0]:g}-{DIAG_RANGE[1]:g} m from "
                 f"the sensor, blocking points (black), the sensor's path (black line)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


# ---------------------------------------------------------------------------------------------

def header(octotrav):
    try:
        commit = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True).stdout.strip() or "-"
        dirty = subprocess.run(["git", "-C", HERE, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        commit += " (modified)" if dirty else ""
    except OSError:
        commit = "-"
    cpu = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return (f"OctoTrav labelled LiDAR benchmark, {time.strftime('%Y-%m-%d')}, commit {commit}, "
            f"{cpu}, {os.cpu_count()} cores")


def main():
    argv = sys.argv[1:]
    build_args = []
    if "--" in argv:
        build_args = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    ap = argparse.ArgumentParser(
        prog="kitti_labels.py", description=__doc__.split("\n\n")[0],
        usage="%(prog)s --octotrav OCTOTRAV ROOT [SEQ ...] [options] [-- BUILD_ARGS]",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="BUILD_ARGS after `--` are passed to `octotrav build` (e.g. -- --resolution 0.1).")
    ap.add_argument("root", help="folder of sequence folders")
    ap.add_argument("seqs", nargs="*", help="sequences (default: every folder with a poses.csv)")
    ap.add_argument("--octotrav", required=True, help="the octotrav command line program")
    ap.add_argument("--robot", help="robot config for build, query and the grid (default: the "
                    "shipped config/robots/tracked_rescue.yaml)")
    ap.add_argument("--out", help="folder for the maps (default: a temporary folder, removed)")
    ap.add_argument("--dump", metavar="DIR", help="write the failing places (failing.csv) and a "
                    "top-down picture per sequence (SEQ.png) into DIR")
    ap.add_argument("--sample", type=int, metavar="N", help="at most N places of each measure, "
                    "drawn at random (default: every place)")
    ap.add_argument("--seed", type=int, default=1, help="seed of --sample (default 1)")
    ap.add_argument("--no-grid", action="store_true", help="leave out the 2.5D grid baseline")
    ap.add_argument("--exit-zero", action="store_true", help="exit 0 when a target is missed "
                    "(the figures only; bad input still exits 2)")
    a = ap.parse_args(argv)

    if not (os.path.isfile(a.octotrav) and os.access(a.octotrav, os.X_OK)):
        fail(f"--octotrav {a.octotrav}: not an executable file")
    if a.sample is not None and a.sample < 1:
        fail("--sample needs a number above 0")
    robot = a.robot or os.path.join(HERE, "..", "config", "robots", "tracked_rescue.yaml")
    if not os.path.isfile(robot):
        fail(f"robot config {robot}: no such file (give --robot)")
    robot_args = ["--robot", a.robot] if a.robot else []
    try:
        crit = read_robot(robot)
    except (OSError, KeyError, TypeError, ValueError) as e:
        fail(f"robot config {robot}: cannot read equation (1)'s figures ({e})")
    if not os.path.isdir(a.root):
        fail(f"{a.root}: not a folder")
    seqs = a.seqs or sorted(d for d in os.listdir(a.root)
                            if os.path.isfile(os.path.join(a.root, d, "poses.csv")))
    if not seqs:
        fail(f"{a.root}: no sequence folder (with a poses.csv)")
    for s in seqs:
        if not os.path.isfile(os.path.join(a.root, s, "poses.csv")):
            fail(f"{os.path.join(a.root, s)}: no poses.csv")

    tmp = None
    out_dir = a.out
    if not out_dir:
        tmp = tempfile.TemporaryDirectory(prefix="octotrav-kitti-")
        out_dir = tmp.name
    os.makedirs(out_dir, exist_ok=True)
    if a.dump:
        os.makedirs(a.dump, exist_ok=True)
        dump_path = os.path.join(a.dump, "failing.csv")
        if os.path.exists(dump_path):
            os.remove(dump_path)

    print(header(a.octotrav))
    print(f"octotrav build {' '.join(shlex.quote(x) for x in robot_args + build_args)}"
          f"{' ' if robot_args or build_args else ''}(robot {os.path.basename(robot)})"
          + (f"; at most {a.sample} places a measure, seed {a.seed}" if a.sample else
             "; every place"))
    print()
    results = []   # (name, ours tallies, grid tallies, per-sequence diagnostics)
    for name in seqs:
        folder = os.path.join(a.root, name)
        t0 = time.monotonic()
        seq = Sequence(folder)
        places = Places(seq)
        ground_idx = (places.sample(a.sample, a.seed + int(name) if name.isdigit() else a.seed)
                      if a.sample else np.arange(len(places.ground)))
        map_path = os.path.join(out_dir, f"{name}.ot")
        summary = build_map(a.octotrav, build_args + robot_args, folder, map_path)
        # Ground queried: the measures' places and, for the breakdown, the ground of 3-30 m.
        g_ans_sub = query(a.octotrav, robot_args, map_path, seq.xyz[places.ground[ground_idx]])
        ground_ans = Answers(len(places.ground))
        for f in ("state", "z", "t", "sigma2", "inferred"):
            getattr(ground_ans, f)[ground_idx] = getattr(g_ans_sub, f)
        queried = np.zeros(len(places.ground), bool)
        queried[ground_idx] = True
        ui = places.sets["unsafe"]
        upts = np.column_stack([seq.xyz[places.block[ui], :2], places.block_ground_z[ui]])
        u_sub = query(a.octotrav, robot_args, map_path, upts)
        unsafe_ans = Answers(len(places.block))
        for f in ("state", "z", "t", "sigma2", "inferred"):
            getattr(unsafe_ans, f)[ui] = getattr(u_sub, f)
        ours = score(places, ground_ans, unsafe_ans)
        grid = None
        if not a.no_grid:
            eg = ElevationGrid(seq, crit)
            grid_g = eg.query(seq.xyz[places.ground])
            grid_u = eg.query(np.column_stack([seq.xyz[places.block, :2], places.block_ground_z]))
            grid = score(places, grid_g, grid_u)
        else:
            grid_g, grid_u = Answers(len(places.ground)), Answers(len(places.block))
        if a.dump:
            dump_csv(dump_path, name, seq, places, ground_ans, unsafe_ans, grid_g, grid_u,
                     not os.path.exists(dump_path))
            picture(os.path.join(a.dump, f"{name}.png"), name, seq,
                    places, ground_ans, unsafe_ans, grid_g)
        results.append((name, ours, grid, dict(seq=seq, places=places, ans=ground_ans,
                                               uans=unsafe_ans, queried=queried,
                                               grid_g=grid_g, grid_u=grid_u)))
        print(f"seq {name}: {seq.scans} scans, {len(seq.cls)} points, build "
              f"{float(summary.get('seconds', 'nan')):.1f} s in octotrav ("
              f"{summary['wall_s']:.1f} s whole process), {summary.get('surface_voxels', '?')} "
              f"surface voxels, {int(queried.sum()) + len(ui)} places queried, "
              f"{time.monotonic() - t0:.0f} s in all", file=sys.stderr)

    # The table: per sequence and pooled (counts summed over the sequences).
    table = Table(["seq", "measure", "ours", "places", "ours unknown", "2.5D grid", "target",
                   "met"])
    pooled_o = {k: Tally() for k, *_ in MEASURES}
    pooled_g = {k: Tally() for k, *_ in MEASURES}
    for name, ours, grid, _ in results:
        measure_rows(table, name, ours, grid)
        for k in pooled_o:
            pooled_o[k] += ours[k]
            if grid:
                pooled_g[k] += grid[k]
    ok = measure_rows(table, "pooled", pooled_o, None if a.no_grid else pooled_g)
    print("Measures (ours: answered traversable; unknown: share answered unknown)\n")
    table.show()

    # Diagnostics: range and class breakdowns, pooled over the sequences.
    bins = [(3, 10), (10, 20), (20, 25)]
    rt = Table(["places", "range [m]", "places n", "traversable", "non_traversable", "unknown",
                "inferred", "2.5D grid traversable"])
    for what in ("open", "margin", "footprint", "all"):
        for lo, hi in bins + ([(10, 30), (25, 30)] if what == "all" else []):
            t, tg, inf = Tally(), Tally(), [0, 0]
            for _, _, _, d in results:
                s, p, an = d["seq"], d["places"], d["ans"]
                r = s.range[p.ground]
                if what == "all":
                    sel = np.flatnonzero(d["queried"] & (r > lo) & (r < hi))
                else:
                    sel = p.sets[what][(r[p.sets[what]] > lo) & (r[p.sets[what]] < hi)]
                t += Tally(an.state[sel])
                tg += Tally(d["grid_g"].state[sel])
                inf[0] += int(an.inferred[sel].sum())
                inf[1] += len(sel)
            label = {"open": "open ground", "margin": "margin ground",
                     "footprint": "footprint band", "all": "all labelled ground"}[what]
            state_row(rt, (label, f"{lo}-{hi}"), t,
                      (pct(inf[0] / inf[1]) if inf[1] else "-",
                       "-" if a.no_grid else pct(tg.share(0))))
    print("By range from the sensor of the scan that saw the point (pooled)\n")
    rt.show()

    ct = Table(["places", "class", "places n", "traversable", "non_traversable", "unknown",
                "2.5D grid traversable"])
    for what in ("open", "margin"):
        for c in GROUND:
            t, tg = Tally(), Tally()
            for _, _, _, d in results:
                s, p = d["seq"], d["places"]
                sel = p.sets[what][s.cls[p.ground[p.sets[what]]] == c]
                t += Tally(d["ans"].state[sel])
                tg += Tally(d["grid_g"].state[sel])
            if t.n:
                state_row(ct, ({"open": "open ground", "margin": "margin ground"}[what],
                               f"{c} {GROUND[c]}"), t, ("-" if a.no_grid else pct(tg.share(0)),))
    # Unsafe by the blocking point's class, footprint unsafe by the nearest blocking point's.
    for what in ("unsafe", "footprint"):
        for c in STATIC_OBJECTS:
            t, tg = Tally(), Tally()
            for _, _, _, d in results:
                s, p = d["seq"], d["places"]
                if what == "unsafe":
                    sel = p.sets["unsafe"][s.cls[p.block[p.sets["unsafe"]]] == c]
                    t += Tally(d["uans"].state[sel])
                    tg += Tally(d["grid_u"].state[sel])
                else:
                    sel = p.sets["footprint"][s.cls[p.ground_nearest[p.sets["footprint"]]] == c]
                    t += Tally(d["ans"].state[sel])
                    tg += Tally(d["grid_g"].state[sel])
            if t.n:
                state_row(ct, ({"unsafe": "under blocking points",
                                "footprint": "footprint band, nearest blocking"}[what],
                               f"{c} {STATIC_OBJECTS[c]}"), t,
                          ("-" if a.no_grid else pct(tg.share(0)),))
    print("By class (pooled): ground places by their class; unsafe places by the blocking "
          "point's class;\nfootprint band by the nearest blocking point's class\n")
    ct.show()
    if a.dump:
        print(f"failing places: {os.path.join(a.dump, 'failing.csv')}, pictures: "
              f"{', '.join(os.path.join(a.dump, n + '.png') for n, *_ in results)}")
    if tmp:
        tmp.cleanup()
    return 0 if ok or a.exit_zero else 1


if __name__ == "__main__":
    sys.exit(main())
