"""octotrav.Client against the real server over Cyclone DDS on loopback."""

import math
import os
import subprocess
import sys

import numpy as np
import pytest

import octotrav
from conftest import REPO, SENSOR_POSE, floor_scan, wait_for_revision, wait_until


def test_scan_then_query_points(client):
    client.publish_scan(floor_scan(), SENSOR_POSE, stamp=1.0)
    wait_for_revision(client, 1)
    v = client.query_points(np.array([[0.0, 0.0, 0.0], [40.0, 40.0, 0.0]]))
    assert v.dtype == octotrav.VOXEL_DTYPE
    assert v.shape == (2,)
    assert v["state"][0] == octotrav.TRAVERSABLE
    assert abs(v["z"][0]) < 0.05
    assert 0.0 <= v["t"][0] < 0.5
    assert v["state"][1] == octotrav.UNKNOWN
    assert math.isnan(v["t"][1]) and math.isnan(v["sigma2"][1])
    assert v["x"][1] == 40.0
    assert v["flags"][0] & octotrav.TOUCHED == 0


def test_every_request_kind(client, tmp_path):
    client.publish_scan(floor_scan(), SENSOR_POSE, stamp=1.0)
    wait_for_revision(client, 1)
    col = client.query_column(0.2, 0.2)
    assert len(col) == 1 and abs(col["z"][0]) < 0.05
    box = client.query_box((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5))
    page = client.query_box_page((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5), offset=0, limit=100)
    assert page["total"] == len(box) and len(page["voxels"]) == 100 and page["more"]
    assert np.array_equal(page["voxels"]["x"], box["x"][:100])
    cost = client.path_cost([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    assert cost["length"] == pytest.approx(2.0)
    assert not cost["blocked"]
    assert 0.0 <= cost["cost"] < 1.0
    assert set(cost) >= {"cost", "max_t", "blocked", "first_blocked", "touched_share", "length"}
    grid = client.grid2d(0.0)
    assert grid["data"].dtype == np.int8 and grid["data"].ndim == 2
    assert grid["resolution"] == pytest.approx(0.05)
    assert len(grid["origin"]) >= 2
    path = str(tmp_path / "py.ot")
    assert client.save(path) == path
    stats = client.stats()
    assert stats["scans"] == 1 and stats["surface_voxels"] > 0
    client.clear()
    assert client.stats()["surface_voxels"] == 0
    assert client.load(path) == stats["surface_voxels"]
    assert client.query_points([[0.0, 0.0, 0.0]])["state"][0] == octotrav.TRAVERSABLE


def test_errors_carry_the_server_message(client, tmp_path):
    with pytest.raises(octotrav.Error, match="not finite"):
        client.query_points([[float("nan"), 0.0, 0.0]])
    with pytest.raises(octotrav.Error, match="outside the octree's range"):
        client.query_points([[1e7, 0.0, 0.0]])
    bad = tmp_path / "bad.ot"
    bad.write_text("not a map\n")
    with pytest.raises(octotrav.Error, match="bad.ot") as info:
        client.load(str(bad))
    assert info.value.status != 0
    with pytest.raises(ValueError, match="N x 3"):
        client.query_points([1.0, 2.0])
    assert client.stats()["refused"]["nonfinite_point"] >= 1


def test_no_server_times_out(domain):
    c = octotrav.Client(domain=domain, timeout=0.3)
    with pytest.raises(octotrav.Timeout):
        c.stats()


def test_updates_iterator(client):
    client.stats()  # one round trip: the server knows this client's endpoints
    client.publish_scan(floor_scan(), SENSOR_POSE, stamp=1.0)
    it = client.updates(timeout=10.0)
    u = next(it)
    assert u["revision"] == 1
    assert len(u["voxels"]) > 1000
    assert u["voxels"].dtype == octotrav.VOXEL_DTYPE
    assert u["keys"].shape == (len(u["voxels"]), 3)
    assert u["found"].all()


def test_publish_inputs_and_refusals(client):
    client.publish_pose(SENSOR_POSE, stamp=1.0)
    client.publish_flippers([0.0, 0.5, 1.0, 1.5], stamp=1.0)
    client.publish_tactile("ff:ff:ff:ff:ff:ff", np.zeros((15, 15)), stamp=1.0)
    client.publish_pose((0, 0, 0, 2.0, 0, 0, 0), stamp=1.1)  # not a unit quaternion
    client.publish_pose(SENSOR_POSE, stamp=1.2)
    # The topics arrive independently: wait for every input to be counted, not the poses alone
    # (the tactile frame can come in after the last pose).
    s = wait_until(
        client,
        lambda st: st["poses"] >= 2
        and st["flipper_states"] >= 1
        and st["refused"].get("unknown_module", 0) >= 1
        and st["refused"].get("bad_quaternion", 0) >= 1,
    )
    assert s["poses"] == 2
    assert s["flipper_states"] == 1
    assert s["refused"]["unknown_module"] == 1
    assert s["refused"]["bad_quaternion"] == 1
    assert s["revision"] == 0
    with pytest.raises(ValueError):
        client.publish_flippers([0.0, 1.0])


def test_large_grid_over_one_mebibyte(client):
    client.publish_scan(floor_scan(), SENSOR_POSE, stamp=1.0)
    wait_for_revision(client, 1)
    grid = client.grid2d(0.0, bounds=(-30.0, -30.0, 30.0, 30.0))
    assert grid["data"].nbytes > 1 << 20
    assert (grid["data"] == -1).mean() > 0.9


def test_example_script_draws_both_pictures(client, domain, tmp_path):
    client.publish_scan(floor_scan(), SENSOR_POSE, stamp=1.0)
    wait_for_revision(client, 1)
    script = REPO / "clients" / "python" / "examples" / "plot_grid_and_tactile.py"
    out = tmp_path / "pictures.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run(
        [sys.executable, str(script), "--domain", str(domain), "--out", str(out)],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
