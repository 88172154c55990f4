"""The gait sweep on a Dask LocalCluster of 2 worker processes agrees with
the plain loop: the same numbers, point by point, in the same order."""
import importlib.util
import math
import os

import pytest

import eom
from conftest import EXAMPLES

distributed = pytest.importorskip("dask.distributed")


def load_sweep():
    import sys
    sys.path.insert(0, os.path.join(EXAMPLES, "python"))  # its _eom_path helper
    spec = importlib.util.spec_from_file_location("gait_sweep", os.path.join(EXAMPLES, "python", "gait_sweep.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_small_sweep_on_two_workers_agrees_with_the_serial_loop(tmp_path):
    sweep = load_sweep()
    system = eom.load_hybrid(sweep.WALKING)
    _, _, points = sweep.grid(2, 4)  # 8 points, stable and unstable
    serial = sweep.run_serial(system, points)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        parallel = sweep.run_dask(client, system, points)
        hosts = client.run(os.getpid)
    assert len(set(hosts.values())) == 2  # two processes did the work
    assert [(r["m_torso"], r["epsilon"]) for r in parallel] == points
    for a, b in zip(parallel, serial):
        assert a["found"] == b["found"]
        if a["found"]:
            # the same system, rebuilt on the workers from its pickled sources: the same numbers
            assert a["spectral_radius"] == b["spectral_radius"]
            assert a["speed"] == b["speed"]
        else:
            assert math.isnan(a["spectral_radius"])
    assert any(r["stable"] for r in serial) and not all(r["stable"] for r in serial)
    sweep.plot(parallel, *sweep.grid(2, 4)[:2], str(tmp_path / "map.png"))
    assert (tmp_path / "map.png").stat().st_size > 10000
