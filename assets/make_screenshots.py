"""Take the README's and the docs' screenshots of the dashboard, at 1366 x 768 unless said:

- ``assets/energy-view.png``: the braking run with its energy plot and power flow shown;
- ``assets/lesson-question.png``: the braking lesson at its first question, as the window shows it: the
  question docked above the plot it asks about;
- ``assets/projector.png``: the projector view of the braking test at 1920 x 1080;
- ``assets/sweep-family.png``: a sweep of the fill over its default range in 5 steps, its family and summary plot.

    python assets/make_screenshots.py

Starts ``python -m app`` on a free port and photographs the pages in headless
Chromium (the CHROMIUM variable, else /usr/bin/chromium).
"""

import os
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

from playwright.sync_api import sync_playwright

HERE = Path(__file__).parent
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-dev-shm-usage",
]
LIVE = "window.Bokeh.documents.map((d) => d.get_model_by_name('turbine_speed_rpm')).find((m) => m)?.data_source"


def serve():
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        port = probe.getsockname()[1]
    server = subprocess.Popen(
        [sys.executable, "-m", "app", "--port", str(port)],
        cwd=HERE.parent,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    for _ in range(600):
        try:
            urllib.request.urlopen(f"http://localhost:{port}/liveness", timeout=1)
            return server, f"http://localhost:{port}/"
        except OSError:
            time.sleep(0.1)
    server.kill()
    raise RuntimeError("the dashboard did not start")


def energy_view(page, url):
    page.goto(url + "?mode=braking")
    page.wait_for_function(f"() => {LIVE}?.data.time_s.length === 601", timeout=60_000)
    page.get_by_role("button", name="Energy plot").click()
    page.wait_for_function(
        "() => window.Bokeh.documents.map((d) => d.get_model_by_name('energy')).find((m) => m)?.visible"
    )
    page.wait_for_timeout(1000)  # the last frame painted
    page.screenshot(path=HERE / "energy-view.png", full_page=True)


def lesson_question(page, url):
    page.goto(url + "?lesson=braking&speed=2&seed=1")
    page.get_by_role("button", name="Begin").click(timeout=60_000)
    page.get_by_text("Predict, then press Continue").wait_for(timeout=30_000)
    page.wait_for_timeout(800)
    page.screenshot(path=HERE / "lesson-question.png")


def projector(page, url):
    page.set_viewport_size({"width": 1920, "height": 1080})
    page.goto(url + "?mode=braking&present=1")
    page.wait_for_function(f"() => {LIVE}?.data.time_s.length === 601", timeout=60_000)
    page.wait_for_timeout(1000)
    page.screenshot(path=HERE / "projector.png")


def sweep_family(page, url):
    page.goto(url + "?mode=braking")
    page.wait_for_function(f"() => {LIVE}?.data.time_s.length === 601", timeout=60_000)
    page.get_by_role("button", name="Families of runs: pin, sweep").click()
    page.get_by_label("Steps").fill("5")
    page.get_by_label("Steps").press("Enter")
    page.get_by_role("button", name="Sweep", exact=True).click()
    page.get_by_text("5 of 5 runs").wait_for(timeout=60_000)
    page.set_viewport_size({"width": 1366, "height": 1100})
    page.get_by_role("button", name="Pin this run").evaluate("(button) => button.scrollIntoView()")
    page.wait_for_timeout(1000)
    page.screenshot(path=HERE / "sweep-family.png")


def main():
    server, url = serve()
    try:
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(
                executable_path=os.environ.get("CHROMIUM", "/usr/bin/chromium"), args=ARGS
            )
            for shoot in (energy_view, lesson_question, projector, sweep_family):
                page = browser.new_page(viewport={"width": 1366, "height": 768})
                shoot(page, url)
                page.close()
            browser.close()
    finally:
        server.terminate()


if __name__ == "__main__":
    main()
