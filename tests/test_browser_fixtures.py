"""The fixture the browser code's tests decode (tests/js/fixtures/run.json) is what the protocol makes now."""

import importlib.util
import json
from pathlib import Path

from app.bench import protocol

MAKER = Path(__file__).parent / "js" / "make_fixtures.py"


def _maker():
    spec = importlib.util.spec_from_file_location("make_fixtures", MAKER)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_run_fixture_equals_what_the_protocol_makes():
    maker = _maker()
    assert maker.FIXTURE.read_text() == maker.fixture_text(), "run `python3 tests/js/make_fixtures.py`"


def test_the_pages_requests_in_the_fixture_parse_as_the_server_parses_them():
    # The JS test checks the page sends exactly these; here the server must take them as the requests they are.
    fixture = json.loads(_maker().FIXTURE.read_text())
    requests = [reply["request"] for reply in fixture["replies"]] + list(fixture["requests"].values())
    for request in requests:
        assert protocol.as_message(protocol.parse_request(request)) == request
