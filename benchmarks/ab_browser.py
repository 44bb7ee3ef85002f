"""Two versions of the dashboard against each other and the one-figure app, page after page, in one Chromium.

    git worktree add /tmp/before <commit>
    python benchmarks/ab_browser.py /tmp/before [--rounds 8] [--changes 8]

Serves ``python -m app`` from the other source tree and from this one, and the
baseline app (``benchmarks/baseline_app.py``), and opens a fresh page of each in
turn, ``--rounds`` times: page ready and ``--changes`` fill changes redrawn, as
``bench_browser.py`` measures them (the same ``READY`` for both versions).
Interleaving lets both versions see the same machine, which drifts about 2x
from one hour to the next.  Prints medians, ratios to the baseline, and the
load average.
"""

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

from bench_browser import measure_page
from load import ARGS, CHROMIUM, ROOT, Server, free_port, load_average
from playwright.sync_api import sync_playwright


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("other", type=Path, help="the other version's source tree")
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--changes", type=int, default=8)
    args = parser.parse_args()
    trees = {"other": args.other.resolve(), "this": ROOT}
    with tempfile.TemporaryDirectory() as logs:
        servers = {}
        try:
            for name, tree in trees.items():
                port = free_port()
                servers[name] = Server([sys.executable, "-m", "app", "--port", str(port)], port, logs, cwd=tree)
            port = free_port()
            servers["baseline"] = Server(
                [sys.executable, str(ROOT / "benchmarks" / "baseline_app.py"), str(port)], port, logs
            )
            figures = {name: {"ready": [], "change": []} for name in servers}
            with sync_playwright() as playwright:
                browser = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
                for round_ in range(args.rounds + 1):
                    for name, server in servers.items():
                        app = "baseline" if name == "baseline" else "dashboard"
                        context, _, seconds, changes = measure_page(browser, server.url, app, args.changes)
                        context.close()
                        if round_ > 0:  # the first round warms caches on every side
                            figures[name]["ready"].append(seconds)
                            figures[name]["change"] += changes
                browser.close()
        finally:
            for server in servers.values():
                server.stop()
    print(f"{args.rounds} rounds, {args.changes} changes per page, load average {load_average():.2f}")
    medians = {
        name: {figure: statistics.median(values) for figure, values in by.items()} for name, by in figures.items()
    }
    for name, tree in (*trees.items(), ("baseline", "benchmarks/baseline_app.py")):
        ready, change = medians[name]["ready"], medians[name]["change"]
        print(
            f"  {name:8} page ready {ready:5.2f} s ({ready / medians['baseline']['ready']:.2f}x)   "
            f"change redrawn {1e3 * change:4.0f} ms ({change / medians['baseline']['change']:.2f}x)   {tree}"
        )


if __name__ == "__main__":
    main()
