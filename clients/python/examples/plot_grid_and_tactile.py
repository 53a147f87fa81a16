#!/usr/bin/env python3
"""Draws what an operator sees: the server's 2D traversability grid at a height of interest,
beside a tactile frame (here a synthetic chassis-pad frame: a pressure bump under the tracks).

    PYTHONPATH=build/python /usr/bin/python3 clients/python/examples/plot_grid_and_tactile.py \
        --domain 0 --height 0.0 --out grid_and_tactile.png
"""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import octotrav  # noqa: E402


def synthetic_chassis_frame(rows: int = 15, cols: int = 15) -> np.ndarray:
    """A 15 x 15 chassis-pad frame [kPa]: two track-shaped pressure bands, seeded noise."""
    rng = np.random.default_rng(7)
    y = np.linspace(-1, 1, cols)
    bands = np.exp(-((np.abs(y) - 0.7) ** 2) / 0.02)
    frame = 20.0 * np.tile(bands, (rows, 1)) + rng.normal(0, 0.5, (rows, cols))
    return np.clip(frame, 0, None)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domain", type=int, default=0)
    ap.add_argument("--height", type=float, default=0.0, help="height of interest [m]")
    ap.add_argument("--out", default="grid_and_tactile.png")
    args = ap.parse_args()

    try:
        grid = octotrav.Client(domain=args.domain, timeout=10.0).grid2d(args.height)
    except (octotrav.Error, octotrav.Timeout) as e:
        print(f"plot_grid_and_tactile: {e}", file=sys.stderr)
        return 1
    data = grid["data"].astype(float)
    data[data < 0] = np.nan  # unknown cells drawn as background
    rows, width = grid["data"].shape
    x0, y0 = grid["origin"][0], grid["origin"][1]
    res = grid["resolution"]

    fig, (ax_grid, ax_tactile) = plt.subplots(1, 2, figsize=(11, 5))
    cmap = plt.get_cmap("RdYlGn_r").copy()
    cmap.set_bad("lightgrey")
    im = ax_grid.imshow(
        data,
        origin="lower",
        cmap=cmap,
        vmin=0,
        vmax=100,
        extent=(x0, x0 + width * res, y0, y0 + rows * res),
    )
    ax_grid.set_title(f"traversability at z = {args.height:.2f} m (100 t)")
    ax_grid.set_xlabel("x [m]")
    ax_grid.set_ylabel("y [m]")
    fig.colorbar(im, ax=ax_grid, label="cost (grey: unknown)")

    frame = synthetic_chassis_frame()
    im2 = ax_tactile.imshow(frame, origin="lower", cmap="viridis")
    ax_tactile.set_title("tactile frame, chassis pad 15 x 15")
    ax_tactile.set_xlabel("column")
    ax_tactile.set_ylabel("row")
    fig.colorbar(im2, ax=ax_tactile, label="pressure [kPa]")
    fig.tight_layout()
    fig.savefig(args.out, dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main())
