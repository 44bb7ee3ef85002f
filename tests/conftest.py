import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

DATA = Path(__file__).parent / "data"


def reference_table(kind):
    """A table of the reference runs in tests/data by case: their ``parameters``, their ``scenarios`` (tables
    for ``model.simulate``) or their located ``events``."""
    return json.loads((DATA / f"reference_{kind}.json").read_text())


@pytest.fixture(scope="session")
def reference_parameters():
    """The parameter sets of the reference runs in tests/data, by case."""
    return reference_table("parameters")


def read_reference(name):
    """A reference run of tests/data as a structured array."""
    return np.genfromtxt(DATA / f"reference_{name}.csv", delimiter=",", names=True)


def page_loaded(dashboard):
    """Answer what a Dashboard asked its page to load, as the page's loader does (``app/bench/js/loader.js``).

    Without a page nothing answers, and the parts that need KaTeX or FilePond wait for them."""
    for name in dashboard.bench.canvas.extensions:
        dashboard.bench._on_request(SimpleNamespace(data={"kind": "loaded", "name": name}))
