"""Faults one session meets must stay in that session.

- a page closed mid-play leaves no session, callback or dashboard behind;
- an exception in one session's callback is told to that user and logged with its traceback, and the
  other sessions go on;
- a 19 MiB upload being parsed, or a fit running, does not hold up another session's change;
- an upload over the limit gets a message.
"""

import time

import pytest
from playwright.sync_api import expect

from tests.test_importer import ROOT
from tests.ui.conftest import LIVE, SLOW_WORKERS, VIEWPORT, live, wait_for_data
from tests.ui.test_measured import OVERLAY_ROWS, open_card, upload

TORQUES = live("turbine_torque_Nm")

REDRAW_BOUND_S = 1.5
"""A change redrawn in another session, bounded wide for a loaded CI machine: parsing the 19 MiB file on the
event loop would hold it about 4 s here, a fit far longer."""
LOADED_FACTOR = 2.5
"""On a machine so loaded that a quiet redraw takes more than REDRAW_BOUND_S / LOADED_FACTOR, the bound is this
many times the quiet redraw measured in the same test."""


def redraw_bound(page):
    """The bound on a redraw of ``page`` while another session works: REDRAW_BOUND_S, or LOADED_FACTOR times
    the median of three redraws of ``page`` with nothing else going on, if that is more."""
    quiet = sorted(change_fill_and_time_the_redraw(page, percent) for percent in (70, 75, 80))[1]
    return max(REDRAW_BOUND_S, LOADED_FACTOR * quiet)


FAILING_MOTOR_OFF = """
from app.bench.state import BenchSession
_act = BenchSession.act
def act(self, action, time):
    if action == "motor_off":
        raise RuntimeError("injected failure of motor_off")
    return _act(self, action, time)
BenchSession.act = act
"""


def open_page(browser, url):
    page = browser.new_context(viewport=VIEWPORT).new_page()
    page.set_default_timeout(30_000)
    page.goto(url)
    wait_for_data(page)
    return page


def wait_for_status(server, seconds, **expected):
    deadline = time.monotonic() + seconds
    while (status := server.status()) and any(status[key] != value for key, value in expected.items()):
        assert time.monotonic() < deadline, f"after {seconds} s the server still has {status}"
        time.sleep(0.5)


def change_fill_and_time_the_redraw(page, percent):
    """Seconds from entering a new fill to its run's last row in the page's curves."""
    last = page.evaluate(f"() => {TORQUES}.data.turbine_torque_Nm.at(-1)")
    fill = page.get_by_label("Oil fill [%]", exact=True)
    fill.fill(str(percent))
    start = time.monotonic()
    fill.press("Enter")
    page.wait_for_function(f"() => {TORQUES}.data.turbine_torque_Nm.at(-1) !== {last}", polling=10)
    return time.monotonic() - start


def test_a_page_closed_mid_play_leaves_nothing_behind(browser, own_server):
    server = own_server()
    before = server.status()  # the start-up probe's page is a session too, destroyed like the others
    page = open_page(browser, server.url)
    page.get_by_role("button", name="Play", exact=True).click()
    page.wait_for_function(f"() => {LIVE}.data.time_s.length > 50")
    playing = server.status()
    assert (playing["sessions"], playing["dashboards_alive"]) == (
        before["sessions"] + 1,
        before["dashboards_alive"] + 1,
    )
    page.context.close()
    # Bokeh destroys an unused session within twice its 10-s check; its cycles go at the compaction 5 s later.
    wait_for_status(server, 40, sessions=0, session_callbacks=0, dashboards_alive=0)


def test_an_exception_is_told_to_its_session_and_logged_and_others_go_on(browser, own_server):
    server = own_server(FAILING_MOTOR_OFF)
    failing, other = open_page(browser, server.url), open_page(browser, server.url)
    failing.get_by_role("button", name="Motor off").click()
    expect(failing.get_by_text("Something went wrong on the server (RuntimeError)", exact=False)).to_be_visible()
    change_fill_and_time_the_redraw(other, 60)
    expect(other.get_by_text("Something went wrong", exact=False)).to_have_count(0)
    change_fill_and_time_the_redraw(failing, 70)
    expect(failing.get_by_text("Something went wrong", exact=False)).to_have_count(0)
    log = server.stop()
    assert "Traceback" in log and "RuntimeError: injected failure of motor_off" in log, log


@pytest.fixture(scope="module")
def large_recording(tmp_path_factory):
    """The braking sample (two header lines, ``;`` and decimal commas) repeated to 19 MiB, time running on."""
    lines = (ROOT / "assets" / "synthetic-braking.csv").read_text(encoding="utf-8").splitlines()
    header, rows = lines[:2], [line.split(";", 1) for line in lines[2:]]
    period = float(rows[-1][0].replace(",", ".")) + 0.01
    path = tmp_path_factory.mktemp("large") / "large-braking.csv"
    with open(path, "w", encoding="utf-8") as out:
        out.write("\n".join(header) + "\n")
        repeat = 0
        while out.tell() < 19 * 2**20:
            out.writelines(
                f"{float(time.replace(',', '.')) + repeat * period:.4f};{rest}\n".replace(".", ",", 1)
                for time, rest in rows
            )
            repeat += 1
    return path


def test_a_large_upload_parsing_does_not_hold_up_another_session(browser, own_server, large_recording):
    server = own_server()
    uploading, other = open_page(browser, server.url), open_page(browser, server.url)
    bound = redraw_bound(other)
    open_card(uploading)
    uploading.locator("input[type=file]").first.set_input_files(str(large_recording))
    reading = uploading.get_by_text("Reading large-braking.csv", exact=False)
    expect(reading).to_be_visible(timeout=60_000)
    redraw = change_fill_and_time_the_redraw(other, 60)
    assert reading.is_visible(), "the parse was still running while the other session redrew"
    assert redraw < bound
    uploading.wait_for_function(f"() => ({OVERLAY_ROWS})() > 300_000", timeout=60_000)


def test_a_fit_does_not_hold_up_another_session(browser, own_server):
    server = own_server(SLOW_WORKERS)
    fitting, other = open_page(browser, server.url), open_page(browser, server.url)
    bound = redraw_bound(other)
    fitting.get_by_label("Mode").select_option("Mode 2")
    upload(fitting, "synthetic-mode2-ms.csv")
    fitting.wait_for_function(f"() => ({OVERLAY_ROWS})() === 1201")
    # All five parameters, as a user ticks them: the longest fit there is.
    for name in ("fill", "J1"):
        fitting.get_by_role("checkbox", name=name, exact=True).check()
    fitting.get_by_role("button", name="Fit", exact=True).click()
    running = fitting.get_by_text("fitting:", exact=False)
    expect(running).to_be_visible()
    redraws = []  # each change is made while the fit runs
    for percent in (60, 70, 75, 65, 85, 90):
        if not running.is_visible():
            break
        redraws.append(change_fill_and_time_the_redraw(other, percent))
    assert redraws, "the fit ended before the other session could change anything"
    assert max(redraws) < bound, (redraws, bound)
    expect(fitting.get_by_text("RMSE before -> after:")).to_be_visible(timeout=60_000)
    assert "J1 = " in fitting.get_by_text("RMSE before -> after:").inner_text(), "the five-parameter fit ran"


def test_an_upload_over_the_limit_gets_a_message(dashboard, tmp_path):
    oversized = tmp_path / "oversized.csv"
    with open(oversized, "wb") as out:
        out.truncate(21 * 2**20)
    open_card(dashboard)
    dashboard.locator("input[type=file]").first.set_input_files(str(oversized))
    expect(dashboard.get_by_text("File is too large", exact=True)).to_be_visible()
    expect(dashboard.locator(".filepond--file-status-sub")).to_contain_text("Maximum file size is 20")
    expect(dashboard.get_by_text("No recording yet", exact=False)).to_be_visible()
