"""Starts the real octotrav-server for each test, in the test's own DDS domain."""

import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]

# One DDS domain per test so that ctest can run the Python tests beside the C++ ones.
DOMAINS = {
    "test_scan_then_query_points": 150,
    "test_every_request_kind": 151,
    "test_errors_carry_the_server_message": 152,
    "test_no_server_times_out": 153,
    "test_updates_iterator": 154,
    "test_publish_inputs_and_refusals": 155,
    "test_large_grid_over_one_mebibyte": 156,
    "test_example_script_draws_both_pictures": 157,
}


def _server_path() -> str:
    path = os.environ.get("OCTOTRAV_SERVER")
    if not path:
        pytest.fail("OCTOTRAV_SERVER is not set (ctest sets it to the built octotrav-server)")
    return path


@pytest.fixture(autouse=True, scope="module")
def loopback_config():
    os.environ.setdefault(
        "CYCLONEDDS_URI", "file://" + str(REPO / "config" / "cyclonedds-loopback.xml")
    )


@pytest.fixture
def domain(request) -> int:
    return DOMAINS[request.node.name]


@pytest.fixture
def server(domain, tmp_path):
    """The running server; stopped with SIGTERM at the end, which must exit 0."""
    log = open(tmp_path / "server.log", "wb")
    proc = subprocess.Popen([_server_path(), "--domain", str(domain)], stdout=log, stderr=log)
    yield proc
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            code = proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            pytest.fail("octotrav-server did not stop on SIGTERM")
        assert code == 0, (tmp_path / "server.log").read_text()
    log.close()


@pytest.fixture
def client(server, domain):
    import octotrav

    c = octotrav.Client(domain=domain, timeout=10.0)
    assert c.wait_for_server(10.0), "server not found"
    return c


def floor_scan(half: float = 2.0, spacing: float = 0.025) -> np.ndarray:
    """A flat floor at z = 0 seen from a sensor 1 m above the origin (sensor frame)."""
    n = int(round(2 * half / spacing))
    g = -half + spacing * np.arange(n + 1)
    x, y = np.meshgrid(g, g, indexing="ij")
    return np.stack([x.ravel(), y.ravel(), np.full(x.size, -1.0)], axis=1).astype(np.float32)


SENSOR_POSE = (0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0)


def wait_until(c, condition, timeout: float = 10.0) -> dict:
    """Polls the stats service (each poll answered by the server) until condition(stats)."""
    deadline = time.monotonic() + timeout
    s = c.stats()
    while not condition(s) and time.monotonic() < deadline:
        s = c.stats()
    return s


def wait_for_revision(c, revision: int, timeout: float = 10.0) -> dict:
    s = wait_until(c, lambda st: st["revision"] >= revision, timeout)
    assert s["revision"] >= revision, f"map revision {s['revision']} never reached {revision}"
    return s


sys.path.insert(0, str(pathlib.Path(__file__).parent))
