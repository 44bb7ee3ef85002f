"""The scripts loaded on demand (``app/on_demand.py``): the files Panel itself would put on the page, and what
waits for them."""

import json
import subprocess
import sys
import typing

import pytest

from app.bench import protocol
from app.compat import loads_its_own_files
from app.i18n import render
from app.on_demand import MODELS, OnDemand, extension_files
from model import ModelInputError

PAGE_FILES = """
import json, sys
import panel as pn
from bokeh.document import Document
from panel.io.resources import Resources
from panel.io.state import set_curdoc
import app.dashboard
with set_curdoc(Document()):
    pn.extension(*sys.argv[1:])
    resources = Resources(mode="server")
    print(json.dumps([resources.js_files, resources.css_files]))
"""
"""The scripts and styles Panel links into a page of the dashboard's server (every model imported), for a
session that declares the extensions argv[1:]."""


def page_files(*extensions):
    command = [sys.executable, "-c", PAGE_FILES, *extensions]
    return json.loads(subprocess.run(command, capture_output=True, text=True, check=True).stdout)


# On CI's second stack too: the newest Panel may link, or name, its bundled files otherwise.
@pytest.mark.smoke
@pytest.mark.parametrize("name", typing.get_args(protocol.Extension))
def test_an_extension_loaded_on_demand_is_the_files_panel_links_into_a_page_declaring_it(name):
    if loads_its_own_files(MODELS[name]):
        assert extension_files(name) is None
        pytest.skip(f"this Panel's {name} loads its files itself as it renders")
    without, declared = page_files(), page_files(name)
    files = extension_files(name)
    assert files.scripts, "an extension with no script would load nothing"
    assert [url for url in declared[0] if url not in without[0]] == files.scripts
    assert [url for url in declared[1] if url not in without[1]] == files.styles


class Page:
    """What OnDemand asks the page to load, and the errors it tells."""

    def __init__(self):
        self.asked, self.errors = [], []
        self.on_demand = OnDemand(publish=self.asked.append, fail=self.errors.append)


def test_a_part_waits_for_its_extension_then_runs_once_and_later_parts_at_once():
    page, ran = Page(), []
    page.on_demand.need("katex", lambda: ran.append("lesson"))
    page.on_demand.need("katex", lambda: ran.append("again"))
    assert ran == [] and list(page.asked[-1]) == ["katex"]
    assert page.asked[-1]["katex"] == protocol.as_message(extension_files("katex"))
    page.on_demand.loaded("katex")
    assert ran == ["lesson", "again"]
    page.on_demand.need("katex", lambda: ran.append("at once"))
    assert ran == ["lesson", "again", "at once"] and page.errors == []


def test_a_file_that_failed_is_named_and_the_extension_asked_for_again_by_the_next_part():
    page, ran = Page(), []
    page.on_demand.need("filedropper", lambda: ran.append("card"))
    page.on_demand.loaded("filedropper", failed="static/filepond.js")
    assert ran == [] and page.asked[-1] == {}
    assert render(page.errors[0], "en") == "The page could not load static/filepond.js: try again, or reload the page."
    page.on_demand.need("filedropper", lambda: ran.append("card"))
    assert list(page.asked[-1]) == ["filedropper"]
    page.on_demand.loaded("filedropper")
    assert ran == ["card"]


def test_the_pages_answer_is_checked_like_any_request():
    assert protocol.parse_request({"kind": "loaded", "name": "katex", "failed": None}) == protocol.Loaded(
        kind="loaded", name="katex"
    )
    with pytest.raises(ModelInputError, match="one of katex, filedropper"):
        protocol.parse_request({"kind": "loaded", "name": "plotly"})
    with pytest.raises(ModelInputError, match="a text or null"):
        protocol.parse_request({"kind": "loaded", "name": "katex", "failed": 3})
