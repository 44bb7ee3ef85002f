"""A dashboard server and a headless Chromium for the browser tests.

The browser is the ``CHROMIUM`` variable, else Debian's /usr/bin/chromium,
else Playwright's own where one is installed.
"""

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-dev-shm-usage",
]
ROOT = Path(__file__).resolve().parents[2]


def chromium_path():
    for candidate in (os.environ.get("CHROMIUM"), "/usr/bin/chromium", shutil.which("chromium")):
        if candidate and Path(candidate).exists():
            return candidate
    return None


@pytest.fixture(scope="session")
def home(tmp_path_factory):
    return tmp_path_factory.mktemp("home")


VIEWPORT = {"width": 1280, "height": 2400}
"""Every plot of the page in view: a plot below the view is built once scrolled near it, and filled and
painted only once in view (app/bench/js/rows.js); the tests of that open pages of their own size."""


@pytest.fixture(scope="session")
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": VIEWPORT}


@pytest.fixture(scope="session")
def browser_type_launch_args(browser_type_launch_args, home):
    args = {**browser_type_launch_args, "args": CHROMIUM_ARGS, "env": {**os.environ, "HOME": str(home)}}
    path = chromium_path()
    if path:
        args["executable_path"] = path
    return args


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class AppServer:
    """A dashboard server on a free port (``python -m app``, or ``code`` run before the app's main), with its
    log, its process and an empty TMPDIR of its own."""

    def __init__(self, folder, home, code=None):
        self.port = free_port()
        self.url = f"http://localhost:{self.port}/"
        self.log = folder / "server.log"
        self.tmp = folder / "tmp"
        self.tmp.mkdir(parents=True)
        start = ["-m", "app"] if code is None else ["-c", f"{code}\nfrom app.serving.server import main\nmain()"]
        with open(self.log, "w") as out:
            self.process = subprocess.Popen(
                [sys.executable, *start, "--port", str(self.port)],
                cwd=ROOT,
                stdout=out,
                stderr=subprocess.STDOUT,
                env={**os.environ, "HOME": str(home), "TMPDIR": str(self.tmp)},
            )
        deadline = time.monotonic() + 90
        while True:
            try:
                with urllib.request.urlopen(self.url, timeout=5) as response:
                    if response.status == 200:
                        return
            except OSError:
                if self.process.poll() is not None or time.monotonic() > deadline:
                    self.process.kill()
                    pytest.fail(f"the dashboard server did not start:\n{self.log.read_text()}")
                time.sleep(0.3)

    def status(self):
        with urllib.request.urlopen(self.url + "status", timeout=5) as response:
            return json.loads(response.read())

    def stop(self):
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        return self.log.read_text()


@pytest.fixture
def own_server(tmp_path, home):
    """A server of this test's own, so that its counts are this test's sessions only."""
    servers = []

    def start(code=None):
        servers.append(AppServer(tmp_path / f"server{len(servers)}", home, code=code))
        return servers[-1]

    yield start
    for server in servers:
        server.stop()


SLOW_WORKERS = "import app.serving.workers\napp.serving.workers.PRELOAD.append('tests.ui.slow_workers')"
"""``own_server`` code for a server whose workers wait before each simulation (``tests/ui/slow_workers.py``)."""


@pytest.fixture(scope="session")
def app_server(home, tmp_path_factory):
    """``python -m app`` for the browser tests."""
    server = AppServer(tmp_path_factory.mktemp("server"), home)
    yield server
    text = server.stop()
    # Tornado may log a closed-websocket write when a page closes mid-message (bokeh/bokeh#7619);
    # a traceback through this project's code is a failure.
    assert f'File "{ROOT}/' not in text, text


@pytest.fixture(scope="session")
def server(app_server):
    """The base URL of ``app_server``."""
    return app_server.url


@pytest.fixture
def dashboard(page, server):
    """The page, loaded, with its run's data in the browser."""
    page.set_default_timeout(20_000)
    page.goto(server)
    wait_for_data(page)
    yield page
    page.get_by_role("button", name="Pause", exact=True).click()


def named(name):
    """JavaScript for the model called ``name`` in any of the page's documents (the page draws its own)."""
    return f"window.Bokeh.documents.map((d) => d.get_model_by_name('{name}')).find((m) => m)"


def live(name):
    """JavaScript for the live data source of the line of column ``name`` (each plot has its own)."""
    return f"{named(name)}.data_source"


LIVE = live("turbine_speed_rpm")
ALL_MODELS = "window.Bokeh.documents.flatMap((d) => [...d.all_models])"


def wait_for_data(page):
    """Until the run's data are in the browser and the turbine's line has been painted with them."""
    page.wait_for_function(
        f"() => window.Bokeh && window.Bokeh.documents.length > 0 && "
        f"{named('turbine_speed_rpm')} && {LIVE}.data.time_s.length > 0 && "
        f"window.Bokeh.index.find_one({named('turbine_speed_rpm')})?.has_finished() === true"
    )


def column(page, name, source=None):
    """A column as the browser holds it: by default from the live source of its line (the time: the speeds')."""
    source = source or (LIVE if name == "time_s" else live(name))
    return page.evaluate(f"() => Array.from({source}.data['{name}'])")


def ghost_column(page, name):
    """A column of the ghost (the previous run as it was shown), from the source of its dashed line."""
    return column(
        page,
        name,
        source=f"{ALL_MODELS}.find((m) => m.type === 'GlyphRenderer' && "
        f"m.data_source.name?.startsWith('ghost-') && m.glyph.y.field === '{name}')"
        ".data_source",
    )
