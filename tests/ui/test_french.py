"""The French page in a real browser: every string a person reads, hears or hovers over is French, its numbers
written with a decimal comma.

What the page shows is read from its shadow roots too (Panel renders inside them), with the attributes a tooltip
or a screen reader says, the document's title, and what Bokeh paints on its canvases from its models: figure
titles, axis labels, tick labels (as the axes' formatters write them), legend labels, the label sets' texts and
the hover tooltips.  A text fails on a word from ``ENGLISH``, or on a number with a decimal point.
"""

import re

import pytest
from playwright.sync_api import expect

from app.i18n import word
from model.importer import read_recording
from tests.test_importer import ROOT
from tests.ui.conftest import wait_for_data

SAMPLE = "synthetic-braking.csv"

ENGLISH = frozenset(
    """
    play playing paused ready finished reset brake braking motor clutch coupling flywheel speed speeds torque
    torques time fill drag drop browse your files example phi loss pump oil plug power energy slip velocity fluid
    steady characteristic induction paper loop meter axis left right temperature measured recording mapping offset
    samples upload uploading remove item undo retry abort cancel loading waiting size tap complete error hover save
    wheel box pan value off of the and with run runs sweep swept pin pinned shown fit fitted skip lesson step steps
    begin predict wrong now kinetic hydraulic efficiency locked released engaged tripped melted drained inputs
    units view language download projector presentation families family blocked released
    """.split()
)
"""Words of the English page that are no French words (so not "turbine", "mode", "pause", "table", "zoom",
"constant", "point", "figure", "continue", "file", "or", "on", which French writes too), matched whole and in any
case: a part of an identifier (``turbine_torque_Nm``) is no word."""

DECIMAL_POINT = re.compile(r"\d\.\d")
QUOTED = re.compile(r"'[^']*'")
"""A file's own words, which the messages quote: its columns' headers, a cell it could not read."""

VISIBLE_TEXT = """() => {
  const found = [];
  const add = (where, text) => {
    if (text !== null && text !== undefined && String(text).trim()) found.push([where, String(text).trim()]);
  };
  const walk = (root) => {
    for (const node of root.querySelectorAll("*")) {
      if (node.shadowRoot) walk(node.shadowRoot);
      const tag = node.tagName.toUpperCase();
      if (["STYLE", "SCRIPT", "TEMPLATE", "OPTION"].includes(tag)) continue;
      // An SVG's <title> is not drawn: it is the drawing's tooltip and its name for a screen reader.
      if (tag === "TITLE") {
        add("svg title", node.textContent);
        continue;
      }
      if (!node.checkVisibility({visibilityProperty: true})) continue;
      for (const child of node.childNodes) {
        if (child.nodeType === Node.TEXT_NODE) add("text", child.textContent);
      }
      for (const attribute of ["title", "aria-label", "placeholder", "alt", "aria-valuetext"]) {
        add(attribute, node.getAttribute(attribute));
      }
      if (tag === "SELECT") for (const option of node.options) add("option", option.textContent);
      if (tag === "INPUT" && node.type === "text") add("number box", node.value);
    }
  };
  walk(document);
  add("document title", document.title);
  for (const doc of window.Bokeh.documents) {
    for (const model of doc.all_models) {
      const type = model.type ?? "";
      if (type === "Title") add("figure title", model.text);
      if (type.endsWith("Axis")) {
        add("axis label", model.axis_label);
        const view = window.Bokeh.index.find_one(model);
        if (view) for (const tick of model.formatter.doFormat(view.tick_coords.major[view.dimension], {loc: 0})) {
          add("tick label", tick);
        }
      }
      if (type === "LegendItem") {
        if (model.label?.value !== undefined) add("legend", model.label.value);
        for (const renderer of model.label?.field ? model.renderers : []) {
          for (const text of renderer.data_source.data[model.label.field] ?? []) add("legend", text);
        }
      }
      if (type === "LabelSet" && model.text?.field) {
        for (const text of model.source.data[model.text.field] ?? []) add("plot label", text);
      }
      if (type === "HoverTool") {
        const tips = typeof model.tooltips === "string" ? [[model.tooltips, ""]] : model.tooltips ?? [];
        for (const [label, value] of tips) add("hover tooltip", `${label}: ${value}`);
      }
      if (type.endsWith("Tool")) add("tool", model.description);
    }
  }
  return found;
}"""
"""``[where, text]`` of every text the page shows, says or paints (module docstring)."""

BOKEH_POINTS = ("number box", "aria-valuetext")
"""Where Bokeh writes a number with a point whatever the language, and no option changes it (app/decimals.py):
a number box's text, and what a slider's handle tells a screen reader."""
NUMBER_FORMAT = re.compile(r"\{0\.0+\}|\{0\.\[0+\]\}")
"""A hover tooltip's numbro format that writes a decimal point: a number as it would show it."""


def faults(texts, allowed=()):
    """What of ``texts`` (``VISIBLE_TEXT``'s) is not French: ``(where, text, why)``; the ``allowed`` whole texts
    (a file's name) and a file's quoted words aside, and Bokeh's logo, which names its version."""
    found = []
    for where, text in texts:
        if re.fullmatch(r"Bokeh \d+\.\d+\.\d+", text):
            continue
        plain = QUOTED.sub(" ", text)
        for whole in allowed:
            plain = plain.replace(whole, " ")
        english = sorted({token for token in re.findall(r"\w+", plain) if token.lower() in ENGLISH})
        if english:
            found.append((where, text, f"English: {', '.join(english)}"))
        if where not in BOKEH_POINTS and (DECIMAL_POINT.search(plain) or NUMBER_FORMAT.search(plain)):
            found.append((where, text, "decimal point"))
    return sorted(set(found))


def _open(page, url):
    page.set_default_timeout(30_000)
    page.goto(url)
    wait_for_data(page)


def _read(page, allowed=()):
    """What of the page as it is is not French (``faults``)."""
    texts = page.evaluate(VISIBLE_TEXT)
    assert len(texts) > 100
    assert ["document title", word("dashboard.title", "fr")] in texts
    return faults(texts, allowed)


def _assert_french(*found):
    found = sorted(set().union(*found))
    assert found == [], "\n".join(f"{where}: {text!r} ({why})" for where, text, why in found)


def test_the_check_finds_english_words_and_decimal_points():
    texts = [
        ("text", "Drag & Drop your files or Browse"),
        ("text", "t = 1.00 s sur 6 s"),
        ("tick label", "0.5"),
        ("hover tooltip", "value: $y{0.000}"),
        ("number box", "0.35"),
        ("text", "turbine_torque_Nm : 'Motor speed' -> motor_speed_rpm"),
        ("title", "Bokeh 3.9.2"),
        ("text", "Moteur en marche · embrayage en prise · frein serré · t = 1,00 s"),
    ]
    assert sorted((text, why) for _, text, why in faults(texts)) == [
        ("0.5", "decimal point"),
        ("Drag & Drop your files or Browse", "English: Browse, Drag, Drop, files, your"),
        ("t = 1.00 s sur 6 s", "decimal point"),
        ("value: $y{0.000}", "English: value"),
        ("value: $y{0.000}", "decimal point"),
    ]


def test_the_landing_page_and_its_energy_plot_are_french(page, server):
    _open(page, f"{server}?lang=fr&mode=braking")
    page.get_by_role("button", name="Lecture", exact=True).click()
    expect(page.locator(".bench-clock strong")).to_have_text("Terminé", timeout=30_000)
    page.get_by_role("button", name="Bilan d'énergie", exact=True).click()
    _assert_french(_read(page))


def test_a_lesson_at_its_question_is_french(page, server):
    _open(page, f"{server}?lang=fr&lesson=braking&speed=8&seed=3")
    panel = page.locator(".bench-lesson")
    panel.get_by_role("button", name="Commencer", exact=True).click()
    panel.get_by_text("Prédisez, puis appuyez sur Continuer").wait_for()
    _assert_french(_read(page))


def test_the_upload_card_its_metrics_and_its_fit_are_french(page, server):
    _open(page, f"{server}?lang=fr&mode=braking")
    page.get_by_role("button", name="Données mesurées : importer, comparer, ajuster").click()
    expect(page.locator("input[type=file]")).to_have_count(1)
    expect(page.locator(".filepond--drop-label")).to_be_visible()
    before = _read(page)
    page.locator("input[type=file]").first.set_input_files(str(ROOT / "assets" / SAMPLE))
    expect(page.locator("table")).to_be_visible()
    page.get_by_role("button", name="Ajuster", exact=True).click()
    expect(page.get_by_text("RMSE avant -> après :")).to_be_visible(timeout=60_000)
    # The file's own: its name, and its units as the importer (pint) names them.
    recording = read_recording(ROOT / "assets" / SAMPLE)
    units = {str(note.values["unit"]) for note in recording.conversions if "unit" in note.values}
    _assert_french(before, _read(page, allowed=(SAMPLE, *units)))


def test_the_families_card_is_french(page, server):
    _open(page, f"{server}?lang=fr&mode=braking")
    page.get_by_role("button", name="Familles d'essais : épingler, balayer").click()
    page.get_by_role("button", name="Épingler cet essai").click()
    expect(page.locator("pre").get_by_text("par défaut", exact=True)).to_be_visible()
    _assert_french(_read(page))


@pytest.mark.parametrize("query", ["present=1&mode=braking", "present=1&lesson=mode2&speed=8&seed=3"])
def test_the_projector_view_is_french(page, server, query):
    _open(page, f"{server}?lang=fr&{query}")
    _assert_french(_read(page))
