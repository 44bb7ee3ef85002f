"""Measure the dashboard's budgets in headless Chromium against a server in this process.

    python benchmarks/bench_dashboard.py [--loads 20] [--changes 30] [--sessions 20]

- page load: navigation to every plot drawn with data, fresh browser context each time;
- interaction: a fill change sent from the browser until the recomputed data are
  painted (the browser's own clock), p50 and p95;
- streaming: ColumnDataSource.stream batches per second received while playing;
- memory: server memory per idle open session (process RSS and traced Python heap);
- garbage collection: the server process's full collections, which stall every session;
- cleanup: live sessions, periodic callbacks and BenchSession objects left, and traced
  memory, once the pages are closed and Bokeh has destroyed the sessions.

The server runs in a thread of this process so that its sessions can be counted.
The browser is the CHROMIUM variable or /usr/bin/chromium.
"""

import argparse
import gc
import os
import socket
import statistics
import time
import tracemalloc

import panel as pn
from playwright.sync_api import sync_playwright

from app.server import SESSION_CHECK_MS, SESSION_LIFETIME_MS, serve
from app.state import BenchSession

ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--no-first-run", "--disable-dev-shm-usage"]
LIVE = "window.Bokeh.documents[0].get_model_by_name('turbine_speed_rpm').data_source"
READY = ("() => { const roots = Object.values(window.Bokeh?.index ?? {});"
         f" return roots.length > 0 && roots.every((v) => v.has_finished()) && {LIVE}.data.time_s.length === 601; }}")
CHANGE = """async (value) => {
  const doc = window.Bokeh.documents[0];
  const source = doc.get_model_by_name('turbine_speed_rpm').data_source;
  const input = [...doc.all_models].find((m) => m.title === 'Oil fill [%]');
  return await new Promise((resolve) => {
    const start = performance.now();
    source.change.connect(() => requestAnimationFrame(() => resolve(performance.now() - start)));
    input.value = value;
  });
}"""
COUNT_STREAMS = f"""async (seconds) => {{
  const source = {LIVE};
  let batches = 0;
  source.streaming.connect(() => batches++);
  const rows = source.data.time_s.length;
  await new Promise((resolve) => setTimeout(resolve, 1000 * seconds));
  return [batches, source.data.time_s.length - rows];
}}"""


def rss_mib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def live_bench_sessions():
    gc.collect()
    return sum(isinstance(obj, BenchSession) for obj in gc.get_objects())


def page_loads(browser, url, count):
    """Seconds from navigation to every plot drawn with its data, in fresh browser contexts."""
    loads = []
    for _ in range(count):
        context = browser.new_context(viewport={"width": 1400, "height": 1000})
        page = context.new_page()
        page.goto(url)
        page.wait_for_function(READY, polling=10, timeout=30_000)
        loads.append(page.evaluate("() => performance.now()") / 1000)
        context.close()
    return loads


class FullCollections:
    """Durations of the garbage collector's full (generation 2) collections inside the block [s]."""

    def __init__(self):
        self.durations = []
        self._start = None

    def __enter__(self):
        gc.callbacks.append(self)
        return self

    def __exit__(self, *_):
        gc.callbacks.remove(self)

    def __call__(self, phase, info):
        if info["generation"] != 2:
            return
        if phase == "start":
            self._start = time.perf_counter()
        elif self._start is not None:
            self.durations.append(time.perf_counter() - self._start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loads", type=int, default=20)
    parser.add_argument("--changes", type=int, default=30)
    parser.add_argument("--sessions", type=int, default=20)
    args = parser.parse_args()
    # The figures stretch with whatever else runs on the machine: the load says how quiet it was.
    load_before = os.getloadavg()[0]
    port = free_port()
    server = serve(port=port, address="127.0.0.1", threaded=True)
    url = f"http://127.0.0.1:{port}/"
    time.sleep(1.0)
    executable = os.environ.get("CHROMIUM", "/usr/bin/chromium")
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=executable, args=ARGS)

        warm = browser.new_page()
        warm.goto(url)
        warm.wait_for_function(READY)
        warm.close()

        # The server's full collections while pages load, change, stream and close.
        with FullCollections() as collections:
            loads = page_loads(browser, url, args.loads)

            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(url)
            page.wait_for_function(READY)
            changes = [page.evaluate(CHANGE, 60.0 + (i % 2) * 10.0) for i in range(args.changes)]

            page.get_by_role("button", name="Play", exact=True).click()
            page.wait_for_function(f"() => {LIVE}.data.time_s.length < 100")
            batches, rows = page.evaluate(COUNT_STREAMS, 3.0)
            page.get_by_role("button", name="Pause", exact=True).click()
            page.close()
            time.sleep(2 * (SESSION_CHECK_MS + SESSION_LIFETIME_MS) / 1000)

        gc.collect()
        tracemalloc.start()
        base_rss, base_traced = rss_mib(), tracemalloc.get_traced_memory()[0]
        base_sessions = live_bench_sessions()
        context = browser.new_context()
        pages = []
        for _ in range(args.sessions):
            idle = context.new_page()
            idle.goto(url)
            idle.wait_for_function(READY, timeout=30_000)
            pages.append(idle)
        time.sleep(2.0)
        gc.collect()
        open_rss, open_traced = rss_mib(), tracemalloc.get_traced_memory()[0]
        open_sessions = live_bench_sessions() - base_sessions
        context.close()
        time.sleep(2 * (SESSION_CHECK_MS + SESSION_LIFETIME_MS) / 1000)
        gc.collect()
        closed_rss, closed_traced = rss_mib(), tracemalloc.get_traced_memory()[0]
        closed_sessions = live_bench_sessions() - base_sessions
        callbacks = len(pn.state._periodic)
        tracemalloc.stop()
        browser.close()
    server.stop()

    mib = 1024 * 1024
    print(f"machine: {os.cpu_count()} cores, 1-minute load average {load_before:.2f} before the run")
    print(f"page load, {args.loads} fresh contexts: median {statistics.median(loads):.2f} s, "
          f"p95 {percentile(loads, 0.95):.2f} s   (budget 1.5 s)")
    print(f"interaction, {args.changes} fill changes: p50 {statistics.median(changes):.0f} ms, "
          f"p95 {percentile(changes, 0.95):.0f} ms   (budget 150 ms at p95)")
    print(f"streaming: {batches / 3.0:.1f} batches/s, {rows / 3.0:.0f} rows/s while playing at 1x   (budget >= 10/s)")
    print(f"memory, {args.sessions} idle sessions: {(open_rss - base_rss) / args.sessions:.2f} MiB RSS and "
          f"{(open_traced - base_traced) / mib / args.sessions:.2f} MiB traced per session   (budget 5 MiB)")
    pauses = collections.durations or [0.0]
    print(f"garbage collection: {len(collections.durations)} full collections while serving, longest "
          f"{1000 * max(pauses):.0f} ms")
    print(f"cleanup after close: {closed_sessions} of {open_sessions} BenchSessions left, {callbacks} periodic "
          f"callbacks, traced heap {(closed_traced - base_traced) / mib:+.1f} MiB "
          f"(RSS {closed_rss - base_rss:+.1f} MiB; the allocator keeps freed pages)")


if __name__ == "__main__":
    main()
