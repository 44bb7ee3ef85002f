"""Take ``assets/energy-view.png``: the dashboard's braking run with its energy plot and power flow shown.

    python assets/make_screenshots.py

Starts ``python -m app`` on a free port and photographs the page in headless
Chromium (the CHROMIUM variable, else /usr/bin/chromium) at 1366 x 768.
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
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--no-first-run", "--disable-dev-shm-usage"]
LIVE = "window.Bokeh.documents.map((d) => d.get_model_by_name('turbine_speed_rpm')).find((m) => m)?.data_source"


def serve():
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        port = probe.getsockname()[1]
    server = subprocess.Popen([sys.executable, "-m", "app", "--port", str(port)], cwd=HERE.parent,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(600):
        try:
            urllib.request.urlopen(f"http://localhost:{port}/liveness", timeout=1)
            return server, f"http://localhost:{port}/"
        except OSError:
            time.sleep(0.1)
    server.kill()
    raise RuntimeError("the dashboard did not start")


def main():
    server, url = serve()
    try:
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=os.environ.get("CHROMIUM", "/usr/bin/chromium"),
                                                 args=ARGS)
            page = browser.new_page(viewport={"width": 1366, "height": 768})
            page.goto(url + "?mode=braking")
            page.wait_for_function(f"() => {LIVE}?.data.time_s.length === 601", timeout=60_000)
            page.get_by_role("button", name="Energy plot").click()
            page.wait_for_function("() => window.Bokeh.documents.map((d) => d.get_model_by_name('energy'))"
                                   ".find((m) => m)?.visible")
            page.wait_for_timeout(1000)  # the last frame painted
            page.screenshot(path=HERE / "energy-view.png", full_page=True)
            browser.close()
    finally:
        server.terminate()


if __name__ == "__main__":
    main()
