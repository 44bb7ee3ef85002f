"""The compiled bench follows its physics modules: an edit to one of them recompiles its callers."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from model import bench, compiled, integrators

PACKAGE = Path(compiled.__file__).parent
PROBE = """
import json, sys
import numpy as np
from model import bench, make_parameters, simulator
y = np.zeros(bench.N_STATE)
y[bench.S.fluid_velocity], y[bench.S.pump_speed], y[bench.S.fill] = 1.0, 150.0, 0.8
m = np.zeros(len(bench.MODES), dtype=np.int64)
dydt, obs = np.empty(bench.N_STATE), np.empty(bench.N_OBS)
bench.evaluate(y, simulator.pack(make_parameters()), m, dydt, obs)
hits = sum(bench.evaluate.stats.cache_hits.values())
print(json.dumps({"fluid_torque": obs[bench.OBS.fluid_torque], "cache_hits": hits}))
"""


def _probe(root):
    done = subprocess.run(
        [sys.executable, "-c", PROBE],
        cwd=root,
        capture_output=True,
        text=True,
        timeout=300,
        env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(root), "HOME": str(root)},
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_an_edit_to_a_physics_module_recompiles_the_bench(tmp_path):
    shutil.copytree(PACKAGE, tmp_path / "model", ignore=shutil.ignore_patterns("__pycache__"))
    first = _probe(tmp_path)
    again = _probe(tmp_path)
    assert first["cache_hits"] == 0 and again["cache_hits"] > 0, "the second process must load the cache"
    assert again["fluid_torque"] == first["fluid_torque"]

    physics = tmp_path / "model" / "coupling.py"
    source = physics.read_text()
    forward = "        return rho * area * c2 * (r2_sq * w1 - r1e_sq * w2)\n"
    assert forward in source
    physics.write_text(source.replace(forward, "        return 2.0 * rho * area * c2 * (r2_sq * w1 - r1e_sq * w2)\n"))
    edited = _probe(tmp_path)
    assert edited["cache_hits"] == 0
    assert edited["fluid_torque"] == pytest.approx(2.0 * first["fluid_torque"], rel=1e-12)


def test_every_compiled_function_is_in_a_listed_module():
    """``compiled.jit`` refuses a function from an unlisted module, whose edits would leave stale callers."""
    dispatchers = [
        value for module in (bench, integrators) for value in vars(module).values() if hasattr(value, "py_func")
    ]
    assert len(dispatchers) > 15
    assert {d.py_func.__module__.rpartition(".")[2] for d in dispatchers} <= set(compiled.COMPILED_MODULES)

    def stray():
        return 0

    stray.__module__ = "model.cli"
    with pytest.raises(RuntimeError, match="COMPILED_MODULES"):
        compiled.jit(stray)
