"""Shared helpers: the repository, the CLI binary (to compare against), and
the shared robots (tests skip, saying so, where ../shared/robots is absent)."""
import json
import os
import subprocess

import numpy as np
import pytest

import eom

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples")
ROBOTS = os.environ.get("EOM_ROBOTS_DIR", os.path.join(ROOT, "..", "shared", "robots"))
EOM = os.environ.get("EOM_BINARY", os.path.join(ROOT, "build", "eom"))


def example(name):
    return os.path.join(EXAMPLES, name)


def robot(name):
    path = os.path.join(ROBOTS, name)
    if not os.path.exists(path):
        pytest.skip(f"{path} is absent (the shared robots live in ../shared/robots)")
    return path


def cli_json(*args):
    """Runs the eom command line with --format json and parses its output."""
    out = subprocess.run([EOM, *args, "--format", "json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def numbers(v):
    return " ".join(repr(float(x)) for x in v)


def random_state(model, rng):
    """A random configuration (unit quaternions for free joints) and rates."""
    q = rng.uniform(-1.2, 1.2, model.nq)
    q, _ = eom.normalize_configuration(model, q)
    return q, rng.uniform(-1, 1, model.nv), rng.uniform(-1, 1, model.nv)


@pytest.fixture
def rng():
    return np.random.default_rng(20261217)


def pytest_configure(config):
    # Debian's Dask 2022.12 on its Tornado 6.2: a deprecation inside tornado, not ours
    config.addinivalue_line("filterwarnings", "ignore:make_current is deprecated:DeprecationWarning")
