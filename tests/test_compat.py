"""app/compat.py: each private name of Panel, Bokeh or Tornado still exists and still does what its helper needs;
and the public replacements of the names given up still do the same."""

import asyncio
import importlib
import inspect
import shutil
import socket
import subprocess
import threading
import time

import panel.io
import param
import pytest
from bokeh.client import pull_session
from bokeh.document import Document
from bokeh.models import ColumnDataSource, Div
from bokeh.server.server import Server
from panel.custom import JSComponent
from panel.reactive import Syncable
from tornado.ioloop import IOLoop

from app.compat import (
    answer_after,
    certificates_unchecked,
    client_stream,
    loads_its_own_files,
    run_until_closed,
    send_to_page,
    sent_together,
)

# Run on CI's second stack too: the newest Panel and Bokeh allowed are where a private name disappears first.
pytestmark = pytest.mark.smoke


def test_panel_waits_for_the_debounce_that_answer_after_sets():
    assert isinstance(Syncable._debounce, int), "Panel's wait before a browser's change [ms]"
    assert "self._debounce" in inspect.getsource(Syncable._server_change), "the name Panel waits for"

    @answer_after(3)
    class Box(panel.widgets.FloatInput):
        pass

    assert Box._debounce == 3
    assert panel.widgets.FloatInput._debounce == Syncable._debounce, "the decorated class only"


def test_sent_together_is_panels_unlocked():
    assert "unlocked" in panel.io.__all__
    ran = []
    with sent_together():  # outside a server session: the block runs as it is
        ran.append(True)
    assert ran == [True]
    with pytest.raises(ValueError, match="inside"), sent_together():
        raise ValueError("inside")


class Carrier(JSComponent):
    source = param.ClassSelector(class_=ColumnDataSource)
    _esm = "export function render() {}"


def test_a_model_in_tags_joins_the_document():
    """What BenchCanvas needs of its data sources, by Panel's public ``tags``: Bokeh follows no parameter of
    a JSComponent that holds a model (Panel declares it ``Any``), but it follows the model's tags."""
    for tagged in (False, True):
        source = ColumnDataSource({"x": [1.0]})
        document = Document()
        document.add_root(Carrier(source=source, tags=[source] if tagged else []).get_root(document))
        assert (document.get_model_by_id(source.id) is source) is tagged


def test_send_to_page_sends_an_esm_event_to_the_components_model():
    component = Carrier()
    document = Document()
    root = component.get_root(document)
    document.add_root(root)
    sent = []
    document.callbacks.send_event = sent.append
    send_to_page(component, {"kind": "answered", "id": 3})
    [event] = sent
    assert (event.event_name, event.model, event.data) == ("esm_event", root, {"kind": "answered", "id": 3})


def test_the_figures_are_one_document_of_rows():
    """app/bench/plots.py serialises with the public ``Document.to_json``: every root, every model."""
    document = Document()
    rows = [Div(text="legend"), Div(text="figure", tags=[ColumnDataSource({"x": [1.0]}, name="live")])]
    for row in rows:
        document.add_root(row)
    spec = document.to_json(deferred=False)
    assert [root["id"] for root in spec["roots"]] == [row.id for row in rows]
    assert spec["roots"][1]["attributes"]["tags"][0]["attributes"]["name"] == "live"


def counting_page(document):
    count = Div(text="0", name="count")
    document.add_root(count)
    document.add_periodic_callback(lambda: setattr(count, "text", str(int(count.text) + 1)), 50)


@pytest.fixture(scope="module")
def tls_url(tmp_path_factory):
    """A Bokeh server over TLS with a self-signed certificate, on its own thread; its page counts up."""
    if shutil.which("openssl") is None:
        pytest.skip("openssl makes the self-signed certificate")
    folder = tmp_path_factory.mktemp("tls")
    cert, key = folder / "cert.pem", folder / "key.pem"
    subprocess.run(
        ["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-subj", "/CN=localhost", "-days", "1"]
        + ["-keyout", str(key), "-out", str(cert)],
        check=True,
        capture_output=True,
    )
    started, servers = threading.Event(), []

    def serve():
        asyncio.set_event_loop(asyncio.new_event_loop())
        server = Server(
            {"/": counting_page},
            port=0,
            address="127.0.0.1",
            ssl_certfile=str(cert),
            ssl_keyfile=str(key),
        )
        server.start()
        servers.append(server)
        started.set()
        server.io_loop.start()

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    assert started.wait(30), "the Bokeh server started"
    [server] = servers
    yield f"https://localhost:{server.port}/"

    def stop():
        server.stop()
        server.io_loop.stop()

    server.io_loop.add_callback(stop)
    thread.join(10)


def test_certificates_unchecked_lets_pull_session_trust_a_self_signed_certificate(tls_url):
    with pytest.raises(OSError):
        pull_session(url=tls_url, io_loop=IOLoop())
    with certificates_unchecked():
        session = pull_session(url=tls_url, io_loop=IOLoop())
    assert session.connected
    session.close()
    with pytest.raises(OSError):
        pull_session(url=tls_url, io_loop=IOLoop())


def test_client_stream_and_run_until_closed_drive_a_session(tls_url):
    loop = IOLoop()
    with certificates_unchecked():
        session = pull_session(url=tls_url, io_loop=loop)
    stream = client_stream(session)
    stream.set_nodelay(True)
    assert stream.socket.getsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY)
    count = session.document.get_model_by_name("count")
    first = int(count.text)
    loop.call_later(0.5, session.close)
    start = time.monotonic()
    run_until_closed(session)
    assert time.monotonic() - start >= 0.5, "it ran until the session closed"
    assert not session.connected
    assert int(count.text) > first, "the server's changes were handled meanwhile"


EXTENSION_MODELS = [("panel.models.katex", "KaTeX"), ("panel.models.file_dropper", "FileDropper")]


@pytest.mark.parametrize("module, name", EXTENSION_MODELS)
def test_an_extension_model_loads_its_own_files_or_declares_them_for_the_page(module, name):
    model = getattr(importlib.import_module(module), name)
    if loads_its_own_files(model):
        assert model().external_resources, "a model that loads its own files says which"
    else:
        assert model.__javascript__ and not hasattr(model(), "external_resources")
