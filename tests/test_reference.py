"""The simulator against independent high-accuracy reference runs (tests/reference/make_reference.py)."""

import numpy as np
import pytest

from model import simulate
from tests.conftest import DATA, read_reference

CASES = {"runup": "runup", "reverse_flow": str(DATA / "reverse_flow.toml")}


@pytest.mark.parametrize("name", CASES)
def test_default_method_matches_reference(name, reference_parameters):
    reference = read_reference(name)
    result = simulate(CASES[name], duration=reference["time_s"][-1], sample_interval=0.05,
                      **reference_parameters[name])
    assert np.allclose(result["time_s"], reference["time_s"], atol=1e-9)
    for column in reference.dtype.names[1:]:
        scale = np.max(np.abs(reference[column])) or 1.0
        error = np.max(np.abs(result[column] - reference[column])) / scale
        assert error < 1e-4, f"{column}: relative error {error:.2e}"


def test_reference_is_sensitive_to_the_physics(reference_parameters):
    """A 1 % change of the loss coefficient is far outside the tolerance above."""
    reference = read_reference("runup")
    changed = dict(reference_parameters["runup"], L=reference_parameters["runup"]["L"] * 1.01)
    result = simulate("runup", duration=5.0, sample_interval=0.05, **changed)
    error = np.max(np.abs(result["turbine_speed_rpm"] - reference["turbine_speed_rpm"]))
    assert error / np.max(reference["turbine_speed_rpm"]) > 1e-3
