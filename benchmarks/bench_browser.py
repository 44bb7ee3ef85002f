"""Page ready, a change redrawn and a slider drag, in the browser, against the one-figure Panel app.

    python benchmarks/bench_browser.py [--rounds 15] [--changes 2]

Serves the dashboard (``python -m app``) and the one-figure baseline app
(``benchmarks/baseline_app.py``) side by side and, in one headless Chromium,
alternates between them ``--rounds`` times:

- page ready: a fresh page, from ``goto`` until its data are in the browser and painted;
- a plot scrolled to: the dashboard builds a plot below the first screen once it comes near the
  view; from a scroll to the end of the page until the last plot is built and painted (the dashboard
  only);
- change redrawn: the oil fill (the baseline's one input) set in the page, until
  the new run has arrived and a frame has been painted after it, ``--changes``
  times per page (2 by default: the first after the load, and one more);
- a drag: the fill slider moved in 20 steps, each as soon as the previous is drawn
  (the dashboard only; it prints the time per step).

It prints the medians, the dashboard's over the baseline's, and the load average.
The budgets of the learning issue: page ready at most 1.5 times, a change at most
1.3 times the baseline's.
"""

import argparse
import statistics
import sys
import tempfile

from load import ARGS, BASELINE_READY, CHANGE, CHROMIUM, READY, ROOT, Server, free_port, load_average
from playwright.sync_api import sync_playwright

BASELINE_CHANGE = """async (value) => {
  const line = window.Bokeh.documents[0].get_model_by_name('line');
  const input = [...window.Bokeh.documents[0].all_models].find((m) => m.title === 'a');
  return await new Promise((resolve) => {
    const start = performance.now();
    const done = () => { line.change.disconnect(done); const arrived = performance.now() - start;
      setTimeout(() => requestAnimationFrame(() => resolve([arrived, performance.now() - start])), 0); };
    line.change.connect(done);
    input.value = value;
  });
}"""
"""As load.CHANGE, for the baseline app's input and line."""
DRAG = """async (steps) => {
  const rows = window.Bokeh.documents[0].get_model_by_name('run_rows');
  const slider = [...window.Bokeh.documents[0].all_models].find((m) => m.type === 'Slider');
  const times = [];
  for (let step = 1; slider !== undefined && step <= steps; step++) {
    await new Promise((resolve) => {
      const start = performance.now();
      const done = () => { rows.change.disconnect(done);
        setTimeout(() => requestAnimationFrame(() => { times.push(performance.now() - start); resolve(); }), 0); };
      rows.change.connect(done);
      slider.value = 80 - step;
    });
  }
  return times;
}"""
"""Move the fill slider down one percent at a time, each step once the previous is drawn [ms per step]."""
SCROLLED_TO = """async () => {
  const last = window.Bokeh.documents.map((d) => d.get_model_by_name('characteristic')).find((m) => m);
  const start = performance.now();
  window.scrollTo(0, document.documentElement.scrollHeight);
  return await new Promise((resolve) => {
    const look = () => window.Bokeh.index.find_one(last)?.has_finished() ? resolve(performance.now() - start) :
      requestAnimationFrame(look);
    requestAnimationFrame(look);
  });
}"""
"""Scroll to the end of the page; resolves when the last plot has been built and painted [ms]."""


APPS = {"baseline": (BASELINE_READY, BASELINE_CHANGE, (2.0, 3.0)), "dashboard": (READY, CHANGE, (60.0, 70.0))}
"""What each app is measured by: when its page is ready, how its fill is changed, the fill's two values."""


def measure_page(browser, url, app, changes):
    """A fresh page of ``app`` (a key of APPS) at ``url``: the context and page, left open, the seconds until
    it was ready, and ``changes`` fill changes redrawn [s], the fill alternating between its two values."""
    ready, change, values = APPS[app]
    context = browser.new_context(viewport={"width": 1366, "height": 768})
    page = context.new_page()
    page.goto(url)
    page.wait_for_function(ready, timeout=60_000)
    seconds = page.evaluate("() => performance.now()") / 1000
    page.wait_for_timeout(500)
    redrawn = [page.evaluate(change, values[index % 2])[1] / 1000 for index in range(changes)]
    return context, page, seconds, redrawn


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--changes", type=int, default=2, help="fill changes per page, on both apps")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as logs:
        ports = free_port(), free_port()
        dashboard = Server([sys.executable, "-m", "app", "--port", str(ports[0])], ports[0], logs)
        baseline = Server([sys.executable, str(ROOT / "benchmarks" / "baseline_app.py"), str(ports[1])], ports[1], logs)
        figures = {name: {"ready": [], "change": []} for name in ("dashboard", "baseline")}
        drag, scrolled = [], []
        try:
            with sync_playwright() as playwright:
                browser = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
                for round_ in range(args.rounds + 1):
                    for name, url in (("baseline", baseline.url), ("dashboard", dashboard.url)):
                        context, page, seconds, changes = measure_page(browser, url, name, args.changes)
                        if name == "dashboard":
                            steps = page.evaluate(DRAG, 20)
                            scrolled_to = page.evaluate(SCROLLED_TO)
                        context.close()
                        if round_ == 0:
                            continue  # the first round warms caches on both sides
                        figures[name]["ready"].append(seconds)
                        figures[name]["change"] += changes
                        if name == "dashboard":
                            drag += [step / 1000 for step in steps]
                            scrolled.append(scrolled_to / 1000)
                browser.close()
        finally:
            dashboard.stop()
            baseline.stop()
    print(f"{args.rounds} rounds, {args.changes} changes per page, load average {load_average():.2f}")
    for figure, budget in (("ready", 1.5), ("change", 1.3)):
        ours, theirs = (statistics.median(figures[name][figure]) for name in ("dashboard", "baseline"))
        print(
            f"  {'page ready' if figure == 'ready' else 'change redrawn':15} dashboard {1e3 * ours:7.0f} ms   "
            f"baseline {1e3 * theirs:7.0f} ms   ratio {ours / theirs:5.2f}   budget {budget}"
        )
    if drag:
        print(
            f"  {'drag step':15} dashboard {1e3 * statistics.median(drag):7.0f} ms   (median of {len(drag)} "
            "steps, each sent once the previous was drawn)"
        )
        print(
            f"  {'plot scrolled to':15} dashboard {1e3 * statistics.median(scrolled):7.0f} ms   (from a scroll to "
            "the end of the page until its last plot, built then, is painted)"
        )


if __name__ == "__main__":
    main()
