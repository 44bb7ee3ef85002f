"""Load test: a class of concurrent sessions against a real dashboard server, through the real protocol.

    python benchmarks/load.py [--sessions 100] [--seconds 60] [--browsers 3] [--url URL] [--budgets]

It starts ``python -m app`` on a free port (or uses ``--url``; give ``--pids`` for the
server's CPU and memory, and ``--status-urls`` for each backend's ``/status`` behind a
balancer) and drives ``--sessions`` concurrent sessions for ``--seconds``:

- the bulk as ``bokeh.client`` sessions, each a student who plays, presses a bench
  button mid-run, changes the fill while playing and once the run has finished, and
  starts again, over the websocket exactly as the page does (the requests of
  ``app/bench/js/``, with their playback times);
- ``--browsers`` of them as headless Chromium pages that upload the sample recording,
  play, and measure in the browser how long a change takes to be redrawn and how
  evenly the frames come while playing.

Then it closes every session and waits for the server to destroy them.  It ends with
one line of ``key=value`` pairs and exits 1 on any error or leak.  ``--budgets`` first
measures the budgets of the classroom issue against a one-figure Panel app
(``benchmarks/baseline_app.py``) served beside it in the same run: server CPU per page
open, per change and while playing, and memory per idle session.

The browser is the CHROMIUM variable or /usr/bin/chromium.  Every figure is printed
with the load average it was taken at.
"""

import argparse
import asyncio
import json
import os
import random
import re
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path

import numpy as np
from bokeh.client import pull_session
from bokeh.events import DocumentReady
from bokeh.protocol.message import Message
from panel.models.esm import DataEvent, ESMEvent
from playwright.async_api import async_playwright
from playwright.sync_api import sync_playwright
from tornado.ioloop import IOLoop

import app.dashboard  # noqa: F401  (registers the dashboard's Bokeh models, so that bokeh.client can read its pages)
from app.compat import client_stream, run_until_closed

# bokeh.client formats every message it receives, and every value it applies, for a debug log whether or not
# the log is on (f-strings in bokeh.client.connection and HasProps.set_from_json): printing every array of a
# run costs about 10 ms a message, a cost no browser has. Short reprs keep the driver from starving the server.
Message.__repr__ = lambda self: f"Message {self.msgtype!r}"
SHORT_REPRS = {"threshold": 8, "edgeitems": 2}
"""NumPy's print options, which are per thread: each student's thread sets them."""

ROOT = Path(__file__).resolve().parents[1]
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-dev-shm-usage",
]
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
SAMPLE = ROOT / "assets" / "synthetic-braking.csv"
TIMEOUT = 15.0
"""Longest wait [s] for an answer of the server before it counts as an error."""
FILLS = (60.0, 70.0, 80.0)
RUN_END = 6.0
"""End [s] of the default (braking) run the students play."""
MEMORY_MARGIN_PCT = 10.0
"""After the class has left, the server's memory is back within this of the baseline, or the run fails."""
PAUSE = (2.0, 5.0)
"""A student's pause [s] between two actions: every few seconds a change or a bench button."""
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")

TURBINE = "window.Bokeh.documents.map((d) => d.get_model_by_name('turbine_speed_rpm')).find((m) => m)"
LIVE = f"{TURBINE}?.data_source"
READY = (
    f"() => {{ const turbine = {TURBINE}; return turbine !== undefined && "
    "turbine.data_source.data.time_s.length > 0 && "
    "window.Bokeh.index.find_one(turbine)?.has_finished() === true; }"
)
"""The page is ready: the run's data are in the browser, and the turbine's line has been painted with them."""
BASELINE_READY = """() => {
  const doc = window.Bokeh?.documents[0], line = doc?.get_model_by_name('line');
  const renderer = line && [...doc.all_models].find((m) => m.type === 'GlyphRenderer' && m.data_source === line);
  return line?.data.x.length > 0 && window.Bokeh.index.find_one(renderer)?.has_finished() === true;
}"""
"""As load.READY, for the baseline app's line."""
FIND_FILL = "[...window.Bokeh.documents[0].all_models].find((m) => m.type === 'Spinner' && m.title === 'Oil fill [%]')"
"""The fill's number box (its slider has the same title)."""
CHANGE = f"""async (value) => {{
  const rows = window.Bokeh.documents[0].get_model_by_name('run_rows');
  const input = {FIND_FILL};
  return await new Promise((resolve) => {{
    const start = performance.now();
    const done = () => {{ rows.change.disconnect(done); const arrived = performance.now() - start;
      setTimeout(() => requestAnimationFrame(() => resolve([arrived, performance.now() - start])), 0); }};
    rows.change.connect(done);
    input.value = value;
  }});
}}"""
"""Set the fill in the page; resolves with when the new run arrived and when it was painted [ms]."""
FRAMES = f"""async (ms) => {{
  const times = [], rows = [];
  const start = performance.now();
  await new Promise((resolve) => {{
    const step = (now) => {{ times.push(now); rows.push({LIVE}.data.time_s.length);
      if (now - start < ms) requestAnimationFrame(step); else resolve(); }};
    requestAnimationFrame(step);
  }});
  return [times.slice(1).map((t, i) => t - times[i]), rows.at(-1) - rows[0]];
}}"""


def fill_box(document):
    """The fill's number box in a session's document (its slider has the same title)."""
    return next(m for m in document.models if type(m).__name__ == "Spinner" and m.title == "Oil fill [%]")


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def load_average():
    return os.getloadavg()[0]


def percentile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def cpu_seconds(pids):
    total = 0.0
    for pid in pids:
        with open(f"/proc/{pid}/stat") as stat:
            fields = stat.read().rsplit(")", 1)[1].split()
        total += (int(fields[11]) + int(fields[12])) / CLOCK_TICKS
    return total


def chromium_pids():
    pids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if "chrom" in (entry / "comm").read_text():
                    pids.append(int(entry.name))
            except OSError:
                continue
    return pids


def browser_cpu_seconds():
    """CPU [s] of the Chromium processes now alive (those that ended are not counted)."""
    total = 0.0
    for pid in chromium_pids():
        try:
            total += cpu_seconds([pid])
        except OSError:
            continue
    return total


def rss_mib(pids):
    total = 0.0
    for pid in pids:
        with open(f"/proc/{pid}/status") as status:
            total += next(int(line.split()[1]) for line in status if line.startswith("VmRSS:")) / 1024
    return total


def get_json(url):
    with urllib.request.urlopen(url, timeout=10) as response:
        return json.loads(response.read())


def wait_for(url, process=None, seconds=120):
    deadline = time.monotonic() + seconds
    while True:
        try:
            with urllib.request.urlopen(url, timeout=5) as response:
                if response.status == 200:
                    return
        except OSError:
            if (process is not None and process.poll() is not None) or time.monotonic() > deadline:
                raise SystemExit(f"load.py: {url} did not answer") from None
            time.sleep(0.3)


class Server:
    """A server process of ours (``python -m app`` or the baseline app), its CPU, memory and log."""

    def __init__(self, command, port, log_dir, cwd=ROOT):
        self.url = f"http://localhost:{port}/"
        self.log = Path(log_dir) / f"server-{port}.log"
        with open(self.log, "w") as out:
            self.process = subprocess.Popen(command, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
        wait_for(self.url + "liveness", self.process)
        self.pids = [self.process.pid]

    def tracebacks(self):
        return self.log.read_text().count("Traceback")

    def stop(self):
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()


class Phase:
    """The class's timetable: everyone comes in (``all_in``), then works until ``stop_at``."""

    def __init__(self, seconds):
        self.seconds = seconds
        self.all_in = threading.Event()
        self.stop_at = float("inf")

    def start(self):
        self.stop_at = time.monotonic() + self.seconds
        self.all_in.set()

    async def wait_for_all(self):
        while not self.all_in.is_set():
            await asyncio.sleep(0.1)

    def working(self):
        return time.monotonic() < self.stop_at


class Record:
    """What the sessions measured; lists are appended from many threads (atomic in CPython)."""

    def __init__(self):
        self.opens, self.changes, self.browser_opens, self.browser_changes, self.frames = [], [], [], [], []
        self.browser_arrivals = []
        self.errors = []
        self.arrived = 0
        self.open_now = 0
        self.peak = 0
        self._lock = threading.Lock()

    def error(self, where, what):
        self.errors.append(f"{where}: {what}")

    def arrive(self):
        """A session has opened, or failed to."""
        with self._lock:
            self.arrived += 1

    def opened(self):
        with self._lock:
            self.open_now += 1
            self.peak = max(self.peak, self.open_now)

    def closed(self):
        with self._lock:
            self.open_now -= 1


class Student:
    """One bokeh.client session that does what a student's page does, on its own thread and IOLoop."""

    def __init__(self, url, name, phase, record, seed):
        self.url, self.name, self.phase, self.record = url, name, phase, record
        self.random = random.Random(seed)
        self.seq = 0
        self.session = None

    def run(self):
        np.set_printoptions(**SHORT_REPRS)
        loop = IOLoop()
        start = time.perf_counter()
        try:
            self.session = pull_session(url=self.url, io_loop=loop)
        except Exception as error:  # noqa: BLE001  (any failure to open is an error of the run)
            self.record.error(self.name, f"open failed: {error!r}")
            self.record.arrive()
            return
        if not self.session.connected:
            self.record.error(self.name, f"open failed: {self.session.error_reason} {self.session.error_detail}")
            self.record.arrive()
            return
        self.record.opens.append(time.perf_counter() - start)
        # A browser sends at once; bokeh.client's socket would hold small messages back for Nagle's algorithm.
        client_stream(self.session).set_nodelay(True)
        self.record.opened()
        self.record.arrive()
        loop.add_callback(self.script)
        run_until_closed(self.session)
        self.record.closed()

    async def script(self):
        try:
            await self._script()
        except TimeoutError:
            self.record.error(self.name, f"no answer within {TIMEOUT:g} s")
        except Exception as error:  # noqa: BLE001
            self.record.error(self.name, repr(error))
        finally:
            self.session.close()

    async def _script(self):
        document = self.session.document
        # What a page sends once it has rendered: until then Panel holds back its components' changes.
        document.callbacks.send_event(DocumentReady())
        # Panel renders a component as two models: its parameters (a DataModel named after the class, which
        # holds ``directive``) and the ReactiveESM that carries messages, whose ``data`` they are.
        self.parameters = next(m for m in document.models if type(m).__name__.startswith("BenchCanvas"))
        self.canvas = next(m for m in document.models if getattr(m, "data", None) is self.parameters)
        self.fill = fill_box(document)
        self.events = {name: asyncio.Event() for name in ("answered", "directive")}
        self.answered = 0
        self.parameters.on_change("directive", lambda _attr, _old, _new: self.events["directive"].set())
        # Not ``canvas.on_event``: bokeh.client subscribes a model to events only when it is attached.
        document.callbacks.on_message("bokeh_event", self.on_event)
        self.playing_since = None
        await self.phase.wait_for_all()
        await asyncio.sleep(self.random.uniform(0.0, PAUSE[1]))
        while self.phase.working():
            await self.request("play", time=0.0)
            self.playing_since = time.monotonic()
            await self.pause(1.0)
            await self.timed(
                self.request(
                    "act", action=self.random.choice(["brake_release", "brake_lock"]), time=self.playback_time()
                )
            )
            await self.pause(1.0)
            await self.timed(self.set_fill())
            await self.pause(1.0)
            self.playing_since = None
            await self.request("finished", time=RUN_END)
            await self.pause()
            await self.timed(self.set_fill())
            await self.pause()

    async def pause(self, longest=None):
        """A student's pause between two actions; shorter while the 6-s run plays."""
        low, high = PAUSE
        await asyncio.sleep(self.random.uniform(low, min(high, longest or high)))

    def playback_time(self):
        return min(time.monotonic() - self.playing_since, RUN_END - 0.1)

    async def until(self, predicate, name):
        deadline = time.monotonic() + TIMEOUT
        while not predicate():
            self.events[name].clear()
            await asyncio.wait_for(self.events[name].wait(), max(0.0, deadline - time.monotonic()))

    def send(self, request):
        """Send a request as the page does (``model.send_msg``, app/bench/protocol.py)."""
        self.session.document.callbacks.send_event(DataEvent(model=self.canvas, data=request))

    async def request(self, kind, **fields):
        """Send a request with an id, and wait for the server to answer it."""
        self.seq += 1
        seq = self.seq
        self.send({"kind": kind, "id": seq, **fields})
        await self.until(lambda: self.answered >= seq, "answered")

    def on_event(self, event):
        if isinstance(event, ESMEvent) and event.model is self.canvas:
            self.on_command(event.data)

    def on_command(self, command):
        if command["kind"] == "answered":
            self.answered = max(self.answered, command["id"])
            self.events["answered"].set()
        elif command["kind"] == "hold":
            status = "playing" if self.playing_since is not None else "finished"
            time_now = self.playback_time() if self.playing_since is not None else RUN_END
            self.send({"kind": "held", "status": status, "time": time_now})

    async def set_fill(self):
        self.fill.value = self.random.choice([fill for fill in FILLS if fill != self.fill.value])

    async def timed(self, action):
        """Do ``action`` and wait for the new run it brings; its latency is a change's."""
        revision = self.parameters.directive["revision"]
        start = time.perf_counter()
        await action
        await self.until(lambda: self.parameters.directive["revision"] > revision, "directive")
        self.record.changes.append(time.perf_counter() - start)


async def browser_change(page, fill, record):
    arrived, painted = await page.evaluate(CHANGE, fill)
    record.browser_arrivals.append(arrived / 1000)
    record.browser_changes.append(painted / 1000)


async def browser_student(browser, url, name, phase, record):
    """A real page: upload the sample, play, change the fill, measure redraws and frames."""
    context = await browser.new_context(viewport={"width": 1400, "height": 1000})
    page = await context.new_page()
    page.on("pageerror", lambda error: record.error(name, f"page error: {error}"))
    arrived = False
    try:
        await page.goto(url)
        await page.wait_for_function(READY, timeout=TIMEOUT * 1000)
        record.browser_opens.append(await page.evaluate("() => performance.now()") / 1000)
        record.opened()
        record.arrive()
        arrived = True
        await page.get_by_role("button", name="Measured data: upload, compare, fit").click()
        await page.locator("input[type=file]").first.set_input_files(str(SAMPLE))
        await page.wait_for_function(
            "() => window.Bokeh.documents.map((d) => d.get_model_by_name('measured')).find((m) => m)"
            "?.data.time_s.length > 0",
            timeout=TIMEOUT * 1000,
        )
        # The card opens above the bench: the student scrolls down to the bench and its plots, which are fed
        # only while in view.
        await page.get_by_role("button", name="Play", exact=True).evaluate("(b) => b.scrollIntoView({block: 'start'})")
        fills = iter(FILLS * 1000)
        await phase.wait_for_all()
        while phase.working():
            # A burst of playback with a change in it (the page holds, the server continues the run), then a
            # pause and a change of the paused run: a page that played all the time would take a core of the
            # two that the server and the other students share, as no student's own laptop would.
            await page.get_by_role("button", name="Play", exact=True).click()
            intervals, grown = await page.evaluate(FRAMES, 1500)
            record.frames.extend(intervals)
            if grown <= 0:
                record.error(name, "the curves did not grow while playing")
            await browser_change(page, next(fills), record)
            await page.get_by_role("button", name="Pause", exact=True).click()
            await page.wait_for_timeout(1000 * random.uniform(*PAUSE))
            await browser_change(page, next(fills), record)
            await page.wait_for_timeout(1000 * random.uniform(*PAUSE))
    except Exception as error:  # noqa: BLE001
        record.error(name, repr(error))
        if not arrived:
            record.arrive()
    finally:
        await context.close()
        record.closed()


BROWSER_NICENESS = 10
"""The pages' browser runs at a lower priority: a student's browser draws on the student's own machine, so
here it takes only the CPU that the server and the other students leave."""
DRIVER_NICENESS = 5
"""So does this process, which plays the other students' computers, once the servers it measures are started."""


async def browsers(url, count, phase, record, ramp):
    async with async_playwright() as playwright:
        browser = await playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        for pid in chromium_pids():  # its page processes, started later, inherit the priority
            os.setpriority(os.PRIO_PROCESS, pid, BROWSER_NICENESS)
        tasks = []
        for index in range(count):
            tasks.append(asyncio.ensure_future(browser_student(browser, url, f"browser {index}", phase, record)))
            await asyncio.sleep(ramp / max(1, count))
        await asyncio.gather(*tasks)
        await browser.close()


def status(urls):
    """Open sessions and callbacks summed over the backends, and the worst event-loop lag among them."""
    totals = {
        "sessions": 0,
        "session_callbacks": 0,
        "dashboards_alive": 0,
        "loop_lag_p95_ms": 0.0,
        "loop_lag_max_ms": 0.0,
    }
    for url in urls:
        for key, value in get_json(url + "status").items():
            totals[key] = max(totals[key], value) if key.startswith("loop_lag") else totals[key] + value
    return totals


def wait_until_destroyed(urls, seconds=60, keep=0):
    """Wait for the server to destroy the closed sessions and free their dashboards, all but ``keep`` open
    ones; returns what is left."""
    deadline = time.monotonic() + seconds
    while True:
        left = status(urls)
        if left["sessions"] == left["dashboards_alive"] == keep or time.monotonic() > deadline:
            return left
        time.sleep(1.0)


def run_class(args, url, pids, seconds, record, name):
    """``args.sessions`` students arrive over ``args.ramp`` s, work ``seconds`` once all are in, and leave.

    Returns what was measured of the working phase; ``record`` holds the rest.
    """
    bulk = args.sessions - args.browsers
    phase = Phase(seconds)
    threads = [
        threading.Thread(target=Student(url, f"{name} {i}", phase, record, seed=hash((name, i))).run, daemon=True)
        for i in range(bulk)
    ]
    browser_thread = threading.Thread(
        target=lambda: asyncio.run(browsers(url, args.browsers, phase, record, args.ramp)), daemon=True
    )
    arrival = time.monotonic()
    browser_thread.start()
    for thread in threads:
        thread.start()
        time.sleep(args.ramp / max(1, bulk))
    while record.arrived < args.sessions and time.monotonic() < arrival + 600:
        time.sleep(0.2)
    figures = {"all_in_s": time.monotonic() - arrival}
    phase.start()
    start, cpu_start = time.monotonic(), cpu_seconds(pids) if pids else None
    driver_start, browser_start = time.process_time(), browser_cpu_seconds()
    loads = []
    while phase.working():
        loads.append(load_average())
        time.sleep(1.0)
    steady = time.monotonic() - start
    figures["driver_cpu_pct"] = 100 * (time.process_time() - driver_start) / steady
    figures["browser_cpu_pct"] = 100 * (browser_cpu_seconds() - browser_start) / steady
    figures["load_average"] = statistics.mean(loads) if loads else load_average()
    if pids:
        figures["server_cpu_pct"] = 100 * (cpu_seconds(pids) - cpu_start) / steady
        figures["rss_peak_mib"] = rss_mib(pids)
    for thread in (*threads, browser_thread):
        thread.join(timeout=TIMEOUT * 4)
    return figures


def load(args, url, pids, status_urls):
    """A warm-up class, then the measured one; returns the summary line's values and the errors."""
    cold = rss_mib(pids) if pids else None
    errors = []
    if args.warm_up:
        # A first, short class sets the baseline: the server's caches and its allocator's high-water mark are
        # then those of a class this size, so that memory left after the measured class is a leak, if any.
        warm = Record()
        run_class(args, url, pids, min(10.0, args.seconds), warm, "warm-up")
        errors += warm.errors
        wait_until_destroyed(status_urls)
    baseline = rss_mib(pids) if pids else None
    record = Record()
    figures = run_class(args, url, pids, args.seconds, record, "session")
    lag = status(status_urls)
    left = wait_until_destroyed(status_urls)
    errors += record.errors
    sessions = record.peak
    summary = {
        "sessions": sessions,
        "errors": len(errors),
        "change_p50_ms": 1000 * percentile(record.changes, 0.5),
        "change_p95_ms": 1000 * percentile(record.changes, 0.95),
        "browser_change_p50_ms": 1000 * percentile(record.browser_changes, 0.5),
        "browser_change_p95_ms": 1000 * percentile(record.browser_changes, 0.95),
        "browser_arrival_p95_ms": 1000 * percentile(record.browser_arrivals, 0.95),
        "open_p50_ms": 1000 * percentile(record.opens, 0.5),
        "open_p95_ms": 1000 * percentile(record.opens, 0.95),
        "browser_open_p95_ms": 1000 * percentile(record.browser_opens, 0.95),
        "frame_p50_ms": percentile(record.frames, 0.5),
        "frame_p95_ms": percentile(record.frames, 0.95),
        "changes": len(record.changes) + len(record.browser_changes),
        "all_in_s": figures["all_in_s"],
        "driver_cpu_pct": figures["driver_cpu_pct"],
        "browser_cpu_pct": figures["browser_cpu_pct"],
        "loop_lag_p95_ms": lag["loop_lag_p95_ms"],
        "loop_lag_max_ms": lag["loop_lag_max_ms"],
        "leaked_sessions": left["sessions"],
        "leaked_callbacks": left["session_callbacks"],
        "leaked_dashboards": left["dashboards_alive"],
        "load_average": figures["load_average"],
    }
    if pids:
        after = rss_mib(pids)
        summary.update(
            {
                "server_cpu_pct": figures["server_cpu_pct"],
                "server_cpu_per_session_pct": figures["server_cpu_pct"] / max(1, sessions),
                "rss_cold_mib": cold,
                "rss_baseline_mib": baseline,
                "rss_per_session_mib": (figures["rss_peak_mib"] - baseline) / max(1, sessions),
                "rss_after_close_mib": after,
                "rss_after_close_pct": 100 * (after / baseline - 1),
            }
        )
    return summary, errors


# --- budgets of part 1 --------------------------------------------------------------------------


def page_open_cpu(page_factory, url, pids, ready, count):
    """Server CPU [s] per page open, from navigation to the plots drawn with data (and 0.5 s of settling)."""
    costs = []
    for _ in range(count):
        context, page = page_factory()
        before = cpu_seconds(pids)
        page.goto(url)
        page.wait_for_function(ready, timeout=30_000)
        time.sleep(0.5)
        costs.append(cpu_seconds(pids) - before)
        context.close()
    return costs


def change_cpu(url, pids, set_value, count):
    """Server CPU [s] of each of ``count`` changes made by a bokeh.client session, each answered before the next.

    The clock ticks in 10 ms, so the mean of many is the figure, not their median.
    """
    session = pull_session(url=url, io_loop=IOLoop())
    client_stream(session).set_nodelay(True)
    document = session.document
    document.callbacks.send_event(DocumentReady())
    costs = []
    for index in range(count):
        before = cpu_seconds(pids)
        set_value(document, index)
        session.force_roundtrip()
        time.sleep(0.2)
        costs.append(cpu_seconds(pids) - before)
    session.close()
    return costs


def set_fill(document, index):
    fill_box(document).value = FILLS[index % 3]


def set_baseline_input(document, index):
    next(m for m in document.models if getattr(m, "title", None) == "a").value = 1.0 + 0.1 * (index + 1)


def idle_memory(url, pids, count):
    """Server memory [MiB] per idle open session (bokeh.client sessions that only open)."""
    before = rss_mib(pids)
    sessions = [pull_session(url=url, io_loop=IOLoop()) for _ in range(count)]
    time.sleep(1.0)
    per_session = (rss_mib(pids) - before) / count
    for session in sessions:
        session.close()
    return per_session


def budgets(dashboard, log_dir, loads):
    port = free_port()
    baseline = Server([sys.executable, str(ROOT / "benchmarks" / "baseline_app.py"), str(port)], port, log_dir)
    rows = []
    try:
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)

            def new_page():
                context = browser.new_context(viewport={"width": 1400, "height": 1000})
                return context, context.new_page()

            opens = {"baseline": [], "dashboard": []}
            for _ in range(2):  # warm both
                page_open_cpu(new_page, baseline.url, baseline.pids, BASELINE_READY, 1)
                page_open_cpu(new_page, dashboard.url, dashboard.pids, READY, 1)
            for _ in range(loads):  # interleaved, so that both see the same machine
                opens["baseline"] += page_open_cpu(new_page, baseline.url, baseline.pids, BASELINE_READY, 1)
                opens["dashboard"] += page_open_cpu(new_page, dashboard.url, dashboard.pids, READY, 1)
            base_open, dash_open = statistics.median(opens["baseline"]), statistics.median(opens["dashboard"])
            rows.append(
                (
                    "server CPU per page open",
                    f"{1000 * dash_open:.0f} ms",
                    f"{1000 * base_open:.0f} ms",
                    f"{dash_open / base_open:.2f}x",
                    "<= 2.5x",
                )
            )

            context, page = new_page()
            page.goto(dashboard.url)
            page.wait_for_function(READY)
            page.get_by_label("Mode").select_option("Run-up")
            page.wait_for_function(f"() => {LIVE}.data.time_s.length === 1001")
            time.sleep(1.0)
            # The pages opened above are destroyed and collected first, not on this session's account.
            wait_until_destroyed([dashboard.url], keep=1)
            page.get_by_role("button", name="Play", exact=True).click()
            time.sleep(0.5)
            before, start = cpu_seconds(dashboard.pids), time.monotonic()
            time.sleep(8.0)
            playing = 100 * (cpu_seconds(dashboard.pids) - before) / (time.monotonic() - start)
            context.close()
            rows.append(("server CPU of a playing session", f"{playing:.2f} % of a core", "-", "-", "<= 1 %"))

        dash_change = statistics.mean(change_cpu(dashboard.url, dashboard.pids, set_fill, 60))
        base_change = statistics.mean(change_cpu(baseline.url, baseline.pids, set_baseline_input, 60))
        rows.append(
            (
                "server CPU per change",
                f"{1000 * dash_change:.1f} ms",
                f"{1000 * base_change:.1f} ms",
                f"{dash_change / base_change:.2f}x" if base_change else "-",
                "<= 20 ms",
            )
        )
        dash_memory = idle_memory(dashboard.url, dashboard.pids, 20)
        base_memory = idle_memory(baseline.url, baseline.pids, 20)
        rows.append(
            (
                "memory per idle session",
                f"{dash_memory:.2f} MiB",
                f"{base_memory:.2f} MiB",
                f"{dash_memory / base_memory:.2f}x" if base_memory > 0 else "-",
                "<= 2 MiB",
            )
        )
    finally:
        baseline.stop()
    print(f"\nBudgets (load average {load_average():.2f}; baseline: the one-figure app, same run)")
    print(f"{'figure':34} {'dashboard':>20} {'baseline':>10} {'ratio':>7}  budget")
    for name, value, base, ratio, budget in rows:
        print(f"{name:34} {value:>20} {base:>10} {ratio:>7}  {budget}")
    print()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sessions", type=int, default=100, help="concurrent sessions, browsers included")
    parser.add_argument("--seconds", type=float, default=60.0, help="how long they work once all are in")
    parser.add_argument("--browsers", type=int, default=2, help="how many of them are Chromium pages")
    parser.add_argument("--ramp", type=float, default=5.0, help="seconds over which the sessions arrive")
    parser.add_argument("--url", help="a running server (default: start python -m app)")
    parser.add_argument("--pids", default="", help="with --url: the server's process ids, for CPU and memory")
    parser.add_argument("--status-urls", default="", help="with --url: each backend's base URL, for /status")
    parser.add_argument("--budgets", action="store_true", help="first measure the budgets against the baseline app")
    parser.add_argument(
        "--no-warm-up",
        dest="warm_up",
        action="store_false",
        help="skip the class that first comes and goes, setting the memory baseline",
    )
    args = parser.parse_args()
    if not 0 <= args.browsers <= args.sessions:
        parser.error("--browsers must be between 0 and --sessions")
    with tempfile.TemporaryDirectory() as log_dir:
        server = None
        if args.url:
            url = args.url.rstrip("/") + "/"
            pids = [int(pid) for pid in re.split(r"[,\s]+", args.pids) if pid]
            status_urls = [u.rstrip("/") + "/" for u in args.status_urls.split(",") if u] or [url]
        else:
            port = free_port()
            server = Server(
                [
                    sys.executable,
                    *os.environ.get("LOAD_SERVER", "-m app").split(),
                    "--port",
                    str(port),
                    "--max-sessions",
                    str(args.sessions + 50),
                ],
                port,
                log_dir,
            )
            url, pids, status_urls = server.url, server.pids, [server.url]
        print(
            f"load.py: {args.sessions} sessions ({args.browsers} in Chromium) for {args.seconds:g} s against "
            f"{url} (load average {load_average():.2f})",
            flush=True,
        )
        try:
            if args.budgets:
                if server is None:
                    parser.error("--budgets needs the server started by load.py (no --url)")
                budgets(server, log_dir, loads=10)
            os.nice(DRIVER_NICENESS)
            summary, errors = load(args, url, pids, status_urls)
            if server is not None and server.tracebacks():
                errors.append(f"the server logged {server.tracebacks()} tracebacks:\n{server.log.read_text()[-3000:]}")
                summary["errors"] = len(errors)
        finally:
            if server is not None:
                server.stop()
    for error in errors[:20]:
        print("error:", error)
    print(
        " ".join(
            f"{key}={value:.3g}" if isinstance(value, float) else f"{key}={value}" for key, value in summary.items()
        )
    )
    leaks = summary["leaked_sessions"] + summary["leaked_callbacks"] + summary["leaked_dashboards"]
    failed = (
        summary["errors"]
        or leaks
        or summary["sessions"] < args.sessions
        or (summary.get("rss_after_close_pct", 0.0) > MEMORY_MARGIN_PCT)
    )
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
