"""The public client: numpy in and out over the compiled octotrav._core."""

from __future__ import annotations

import time
from typing import Dict, Iterator, Optional, Sequence

import numpy as np

from octotrav import _core

#: Traversability states (docs/design.md section 2), as in the ``state`` field.
TRAVERSABLE = 0
NON_TRAVERSABLE = 1
UNKNOWN = 2
#: Flag bit of the ``flags`` field: a tactile contact touched the voxel.
TOUCHED = 0x01

#: One answering voxel: its centre [m, map frame] (the query point when none answered),
#: its state, score ``t`` in [0, 1] and variance (NaN when unknown) and flags.
VOXEL_DTYPE = np.dtype(
    [
        ("x", np.float64),
        ("y", np.float64),
        ("z", np.float64),
        ("state", np.int8),
        ("t", np.float32),
        ("sigma2", np.float32),
        ("flags", np.uint8),
    ]
)


def _voxels(columns: dict) -> np.ndarray:
    """Turns the compiled module's columns into a structured array."""
    xyz = columns["xyz"]
    out = np.empty(len(columns["state"]), dtype=VOXEL_DTYPE)
    out["x"] = xyz[:, 0]
    out["y"] = xyz[:, 1]
    out["z"] = xyz[:, 2]
    out["state"] = columns["state"]
    out["t"] = columns["t"]
    out["sigma2"] = columns["sigma2"]
    out["flags"] = columns["flags"]
    return out


def _points(points, what: str) -> np.ndarray:
    a = np.asarray(points, dtype=np.float64)
    if a.ndim == 1 and a.size == 3:
        a = a.reshape(1, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{what}: expected an N x 3 array of points, got shape {a.shape}")
    return np.ascontiguousarray(a)


def _pose(pose, what: str) -> list:
    p = [float(v) for v in pose]
    if len(p) != 7:
        raise ValueError(f"{what}: expected (x, y, z, qw, qx, qy, qz), got {len(p)} numbers")
    return p


def _stamp(stamp: Optional[float]) -> float:
    return time.time() if stamp is None else float(stamp)


class Client:
    """A connection to ``octotrav-server`` in one DDS domain.

    :param domain: the DDS domain id of the server (``--domain``).
    :param timeout: seconds each call waits for the server, matching included.

    Every call is synchronous. A call that the server refuses raises :class:`octotrav.Error`
    with the server's message; no answer within ``timeout`` raises :class:`octotrav.Timeout`.
    """

    def __init__(self, domain: int = 0, timeout: float = 5.0) -> None:
        self._timeout = float(timeout)
        self._c = _core.Client(int(domain), self._timeout)

    @property
    def timeout(self) -> float:
        """Seconds each call waits."""
        return self._timeout

    def wait_for_server(self, timeout: Optional[float] = None) -> bool:
        """Waits until every endpoint has matched the server's; False on timeout."""
        return self._c.wait_for_server(self._timeout if timeout is None else float(timeout))

    # --- queries -------------------------------------------------------------------------
    def query_points(self, points) -> np.ndarray:
        """The surface voxel answering for each ground point.

        :param points: N x 3 array of points [m, map frame].
        :returns: structured array of :data:`VOXEL_DTYPE`, one row per point, in order.
        """
        return _voxels(self._c.query_points(_points(points, "query_points")))

    def query_column(self, x: float, y: float) -> np.ndarray:
        """Every surface voxel of the column at (x, y) [m], bottom up."""
        return _voxels(self._c.query_column(float(x), float(y)))

    def query_box(
        self, lo: Sequence[float], hi: Sequence[float], offset: int = 0, limit: Optional[int] = None
    ) -> np.ndarray:
        """Surface voxels whose centre lies in the box [lo, hi] [m, map frame].

        With ``limit`` None every page is fetched and joined; otherwise one page of at most
        ``limit`` voxels from ``offset`` (see :meth:`query_box_page` for the paging data).
        """
        if limit is not None:
            return self.query_box_page(lo, hi, offset, limit)["voxels"]
        pages = []
        while True:
            page = self.query_box_page(lo, hi, offset, 0)
            pages.append(page["voxels"])
            if not page["more"]:
                break
            offset = page["next_offset"]
        return np.concatenate(pages) if pages else np.empty(0, dtype=VOXEL_DTYPE)

    def query_box_page(
        self, lo: Sequence[float], hi: Sequence[float], offset: int = 0, limit: int = 0
    ) -> Dict:
        """One page of :meth:`query_box`: a dict ``voxels``, ``total``, ``next_offset``,
        ``more``, ``revision``. ``limit`` 0 is the server's page size."""
        lo3 = [float(v) for v in lo]
        hi3 = [float(v) for v in hi]
        if len(lo3) != 3 or len(hi3) != 3:
            raise ValueError("query_box: lo and hi are (x, y, z)")
        page = self._c.query_box(lo3, hi3, int(offset), int(limit))
        page["voxels"] = _voxels(page["voxels"])
        return page

    def path_cost(self, polyline) -> Dict:
        """The cost of driving along a polyline (N x 3 [m, map frame]), sampled at the map
        resolution: a dict ``cost`` (sum of t times step length), ``max_t``, ``blocked``,
        ``first_blocked`` (x, y, z, NaN when not blocked), ``touched_share``, ``length`` [m]."""
        return self._c.path_cost(_points(polyline, "path_cost"))

    def grid2d(self, height: float, bounds: Optional[Sequence[float]] = None) -> Dict:
        """The 2D projection at ``height`` [m]: a dict ``data`` (rows x width int8 array laid
        out as nav_msgs/OccupancyGrid: round(100 t), -1 unknown), ``origin`` (x, y, height of
        cell (0, 0)'s lower-left corner) and ``resolution`` [m]. ``bounds`` is (min_x, min_y,
        max_x, max_y) [m]; without it, the surface voxels' bounds."""
        b = None if bounds is None else [float(v) for v in bounds]
        if b is not None and len(b) != 4:
            raise ValueError("grid2d: bounds are (min_x, min_y, max_x, max_y)")
        return self._c.grid2d(float(height), b)

    # --- files and the whole map ------------------------------------------------------------
    def save(self, path: str = "") -> str:
        """Saves the map on the server's machine (atomically); returns the file written."""
        return self._c.save(str(path))

    def load(self, path: str) -> int:
        """Replaces the server's map by a TravOcTree file; returns its surface voxel count."""
        return self._c.load(str(path))

    def stats(self) -> Dict:
        """The map's and the server's status as a dict (revision, counts, rates, refusals)."""
        return self._c.stats()

    def clear(self) -> None:
        """Empties the map."""
        self._c.clear()

    def latest_status(self, timeout: Optional[float] = None) -> Optional[Dict]:
        """The last sample of rt/octotrav/status, or None when none came in time."""
        return self._c.latest_status(self._timeout if timeout is None else float(timeout))

    # --- inputs -----------------------------------------------------------------------------
    def publish_scan(self, points, sensor_pose, stamp: Optional[float] = None) -> None:
        """Publishes a scan: N x 3 points [m, sensor frame] and the sensor pose in the map
        frame (x, y, z, qw, qx, qy, qz); ``stamp`` [s], default now."""
        a = np.ascontiguousarray(np.asarray(points, dtype=np.float32))
        if a.ndim != 2 or a.shape[1] != 3:
            raise ValueError(f"publish_scan: expected an N x 3 array of points, got {a.shape}")
        self._c.publish_scan(a, _pose(sensor_pose, "publish_scan"), _stamp(stamp))

    def publish_pose(self, pose, stamp: Optional[float] = None) -> None:
        """Publishes the base pose in the map frame (x, y, z, qw, qx, qy, qz)."""
        self._c.publish_pose(_pose(pose, "publish_pose"), _stamp(stamp))

    def publish_flippers(self, angles_rad: Sequence[float], stamp: Optional[float] = None) -> None:
        """Publishes the flipper angles fl, fr, bl, br [rad]."""
        a = [float(v) for v in angles_rad]
        if len(a) != 4:
            raise ValueError("publish_flippers: expected 4 angles (fl, fr, bl, br)")
        self._c.publish_flippers(a, _stamp(stamp))

    def publish_tactile(self, module_id: str, raw, stamp: Optional[float] = None) -> None:
        """Publishes one tactile frame: the module's id and its rows x cols raw readings."""
        a = np.ascontiguousarray(np.asarray(raw, dtype=np.float32))
        if a.ndim != 2:
            raise ValueError(f"publish_tactile: expected a rows x cols array, got {a.shape}")
        self._c.publish_tactile(str(module_id), a, _stamp(stamp))

    # --- outputs ----------------------------------------------------------------------------
    def updates(self, timeout: Optional[float] = None) -> Iterator[Dict]:
        """Iterates over map updates as they come: dicts ``revision``, ``resolution`` and
        ``voxels`` (a structured array with ``key``-ordered changed voxels). Stops when none
        comes within ``timeout`` seconds (default: the client's)."""
        wait = self._timeout if timeout is None else float(timeout)
        while True:
            u = self._c.next_update(wait)
            if u is None:
                return
            cols = u["voxels"]
            u["voxels"] = _voxels(cols)
            u["keys"] = cols["key"]
            u["found"] = cols["found"].astype(bool)
            yield u

    def __repr__(self) -> str:
        return f"octotrav.Client(timeout={self._timeout})"
