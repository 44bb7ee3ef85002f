"""The upload's and the lessons' scripts (FilePond, KaTeX) reach a page only once a part of it needs them."""

import pytest
from playwright.sync_api import expect

from tests.ui.conftest import wait_for_data
from tests.ui.test_measured import OVERLAY_ROWS, upload

FILES = {"filepond": "filedropper/", "katex": "katex/"}
"""Each extension, and what the URLs of its files hold (Panel's bundled copies)."""
FETCHED = "() => performance.getEntriesByType('resource').map((entry) => entry.name)"


def fetched(page):
    """The extensions whose files the page has fetched so far."""
    urls = page.evaluate(FETCHED)
    return {name for name, part in FILES.items() if any(part in url for url in urls)}


@pytest.mark.smoke
def test_the_upload_and_the_lessons_scripts_are_fetched_when_first_needed_and_then_work(page, own_server):
    server = own_server()
    page.set_default_timeout(20_000)
    page.goto(server.url)
    wait_for_data(page)
    assert fetched(page) == set()
    assert page.evaluate("() => [typeof window.FilePond, typeof window.katex]") == ["undefined", "undefined"]
    upload(page, "synthetic-braking.csv")
    page.wait_for_function(f"() => ({OVERLAY_ROWS})() === 551")
    assert fetched(page) == {"filepond"}
    page.get_by_label("Lesson").select_option("Mode 1: clutch start against a blocked turbine")
    lesson = page.locator(".bench-lesson")
    expect(lesson.locator(".katex").first).to_be_visible()
    assert fetched(page) == {"filepond", "katex"}
    # Declared to Panel as they were loaded: it would otherwise warn, as their models joined the page.
    log = server.stop()
    assert "extension was not loaded" not in log and "Traceback" not in log, log
