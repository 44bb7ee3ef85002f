import json
from pathlib import Path

import numpy as np
import pytest

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="session")
def reference_parameters():
    """The parameter sets of the reference runs in tests/data, by case."""
    return json.loads((DATA / "reference_parameters.json").read_text())


def read_reference(name):
    """A reference run of tests/data as a structured array."""
    return np.genfromtxt(DATA / f"reference_{name}.csv", delimiter=",", names=True)
