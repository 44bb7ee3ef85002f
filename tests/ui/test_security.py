"""What a hostile page, link or file can do to the server: nothing.

- a websocket from another site is refused;
- markup in an upload's name, header or cells is shown as text;
- nothing uploaded is written to disk;
- a link's values get the widgets' checks, and a hostile link gives a message and the defaults.
"""

import base64
import http.client
import os

import pytest
from playwright.sync_api import expect

from tests.test_importer import ROOT
from tests.ui.conftest import LIVE, column, wait_for_data
from tests.ui.test_measured import OVERLAY_ROWS, open_card, upload


def websocket_handshake(port, origin):
    """The status of a websocket upgrade of ``/ws`` sent from ``origin``."""
    connection = http.client.HTTPConnection("localhost", port, timeout=10)
    connection.request(
        "GET",
        "/ws",
        headers={
            "Host": f"localhost:{port}",
            "Origin": origin,
            "Connection": "Upgrade",
            "Upgrade": "websocket",
            "Sec-WebSocket-Version": "13",
            "Sec-WebSocket-Key": base64.b64encode(os.urandom(16)).decode(),
            "Sec-WebSocket-Protocol": "bokeh",
        },
    )
    status = connection.getresponse().status
    connection.close()
    return status


@pytest.mark.smoke
def test_a_websocket_from_another_site_is_refused(app_server):
    assert websocket_handshake(app_server.port, "http://evil.example") == 403
    assert websocket_handshake(app_server.port, f"http://localhost:{app_server.port}") != 403, "the page's own"


def test_markup_in_an_upload_is_shown_as_text(dashboard, tmp_path):
    hostile = tmp_path / "<img src=x onerror=alert(1)>.csv"
    hostile.write_text(
        "Time [s],<b>bold</b>,Turbine speed [rpm]\n0,1,1386\n1,2,<script>alert(2)</script>\n", encoding="utf-8"
    )
    open_card(dashboard)
    dashboard.locator("input[type=file]").first.set_input_files(str(hostile))
    expect(dashboard.get_by_text("'<script>alert(2)</script>' is not a number")).to_be_visible()
    expect(dashboard.get_by_text("<img src=x onerror=alert(1)>.csv", exact=False).first).to_be_visible()
    assert dashboard.locator("script", has_text="alert(2)").count() == 0
    assert dashboard.locator("img[src=x]").count() == 0
    hostile.write_text("Time [s],<b>bold</b>,Turbine speed [rpm]\n0,1,1386\n1,2,1386\n", encoding="utf-8")
    dashboard.locator("input[type=file]").first.set_input_files(str(hostile))
    expect(dashboard.get_by_text("ignored columns: '<b>bold</b>'")).to_be_visible()
    assert dashboard.locator("b", has_text="bold").count() == 0


def test_nothing_uploaded_is_written_to_disk(dashboard, app_server):
    before = set(app_server.tmp.rglob("*"))
    upload(dashboard, "synthetic-braking.csv")
    dashboard.wait_for_function(f"() => ({OVERLAY_ROWS})() === 551")
    assert set(app_server.tmp.rglob("*")) == before, "no temporary file"
    written = [path for path in ROOT.rglob("*") if path.is_file() and "synthetic-braking" in path.name]
    assert {path.relative_to(ROOT).as_posix() for path in written} == {"assets/synthetic-braking.csv"}


def test_a_hostile_link_gets_a_message_and_the_defaults(page, server):
    page.goto(
        server + "?mode=%3Cscript%3Ealert(1)%3C/script%3E&fill=150&J1=__import__('os')&speed=1e999"
        "&L=/etc/passwd&torque_unit=kN"
    )
    wait_for_data(page)
    expect(page.get_by_text("could not be used", exact=False).first).to_be_visible()
    expect(page.get_by_text("fill = '150' is outside its valid range [0, 100] %", exact=False)).to_be_visible()
    for label, value in (
        ("Mode", "Braking"),
        ("Oil fill [%]", "80"),
        ("J1, pump side [kg·m²]", "0.06"),
        ("Loss coefficient L [-]", "2"),
        ("Playback speed [× real time]", "1"),
    ):
        expect(page.get_by_label(label, exact=True)).to_have_value(value)
    assert page.locator("script", has_text="alert(1)").count() == 0
    assert page.evaluate(f"() => {LIVE}.data.time_s.length") == 601
    assert column(page, "turbine_speed_rpm")[-1] == 0.0, "the default braking run"
