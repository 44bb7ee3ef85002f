"""The dashboard's document, checked as Bokeh would check it on every page."""

from pathlib import Path

import panel as pn
from bokeh.core.validation import check_integrity
from bokeh.core.validation.warnings import MISSING_RENDERERS
from bokeh.document import Document
from bokeh.plotting import figure

from app.dashboard import Dashboard
from tests.conftest import page_loaded

ASSETS = Path(__file__).resolve().parents[1] / "assets"


def issues_of(viewable):
    """Bokeh's errors and warnings for the document of ``viewable``, as the server would check it."""
    doc = Document()
    pn.panel(viewable).server_doc(doc)
    issues = check_integrity(list(doc.models))
    return [issue.code for issue in issues.error + issues.warning]


def test_bokehs_checks_find_a_faulty_plot():
    assert issues_of(pn.pane.Bokeh(figure())) == [MISSING_RENDERERS.code]


def test_dashboard_document_passes_bokehs_checks():
    # The server skips Bokeh's per-page validation for speed; this is where it is done.
    dashboard = Dashboard()
    assert issues_of(dashboard) == []
    dashboard.open_measured.value = True
    page_loaded(dashboard)
    dashboard.measured.load("synthetic-braking.csv", (ASSETS / "synthetic-braking.csv").read_bytes())
    assert dashboard.measured.error == ""
    assert issues_of(dashboard) == []
