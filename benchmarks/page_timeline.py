"""Where a page's load goes: the server's answer, the scripts, the page's own build, for the dashboard and the
one-figure app.

    python benchmarks/page_timeline.py [--rounds 6]

Serves both (``python -m app`` and ``benchmarks/baseline_app.py``) and opens fresh pages of each in turn in one
headless Chromium, until each is ready as ``bench_browser.py`` counts it.  From the browser's Navigation and
Resource Timing it prints, as medians from the navigation's start [ms]: the first byte of the HTML
(the server's answer), the last script or stylesheet of the HTML's own arrived, DOMContentLoaded (the scripts
evaluated), and ready; then the resources of the last dashboard page, with when each was asked for and had
arrived and its size.  With the load average.
"""

import argparse
import statistics
import sys
import tempfile
import time

from load import ARGS, BASELINE_READY, CHROMIUM, READY, ROOT, Server, free_port, load_average
from playwright.sync_api import sync_playwright

TIMELINE = """() => {
  const navigation = performance.getEntriesByType("navigation")[0];
  const resources = performance.getEntriesByType("resource");
  const own = resources.filter((entry) => entry.startTime < navigation.responseEnd + 50);
  return {
    first_byte: navigation.responseStart,
    html_resources: Math.max(...own.map((entry) => entry.responseEnd)),
    scripts_run: navigation.domContentLoadedEventEnd,
    resources: resources.map((entry) => [entry.name.split("/").pop().split("?")[0], entry.startTime,
      entry.responseEnd, entry.transferSize / 1024]),
  };
}"""
"""The page's timeline [ms from the navigation's start], and its resources (name, asked, arrived, KiB)."""
PHASES = ("first_byte", "html_resources", "scripts_run", "ready")


def open_page(browser, url, ready):
    page = browser.new_page()
    start = time.perf_counter()
    page.goto(url)
    page.wait_for_function(ready, timeout=60_000)
    timeline = {**page.evaluate(TIMELINE), "ready": 1000 * (time.perf_counter() - start)}
    page.close()
    return timeline


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=6)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as logs:
        ports = free_port(), free_port()
        apps = {
            "dashboard": (Server([sys.executable, "-m", "app", "--port", str(ports[0])], ports[0], logs), READY),
            "baseline": (
                Server([sys.executable, str(ROOT / "benchmarks" / "baseline_app.py"), str(ports[1])], ports[1], logs),
                BASELINE_READY,
            ),
        }
        try:
            timelines = {name: [] for name in apps}
            with sync_playwright() as playwright:
                browser = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
                for _ in range(args.rounds + 1):  # the first round warms both servers up
                    for name, (server, ready) in apps.items():
                        timelines[name].append(open_page(browser, server.url, ready))
                browser.close()
        finally:
            for server, _ in apps.values():
                server.stop()
    print(f"{args.rounds} rounds, load average {load_average():.2f}; medians [ms from the navigation's start]")
    print(f"{'':10s}" + "".join(f"{phase:>16s}" for phase in PHASES))
    for name, rows in timelines.items():
        medians = [statistics.median(row[phase] for row in rows[1:]) for phase in PHASES]
        print(f"{name:10s}" + "".join(f"{value:16.0f}" for value in medians))
    print("\nthe last dashboard page's resources: asked, arrived [ms], size [KiB]")
    for resource, asked, arrived, size in timelines["dashboard"][-1]["resources"]:
        print(f"  {resource:40s} {asked:6.0f} {arrived:6.0f} {size:7.0f}")


if __name__ == "__main__":
    main()
