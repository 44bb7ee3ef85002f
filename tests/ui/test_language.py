"""French and English in a real browser, and what a screen reader is told."""

import re

import pytest
from playwright.sync_api import expect

from app.i18n import catalogue, is_english_only
from tests.test_catalogue import CLOSE, OPEN, PSEUDO, _lesson_texts, _toml, _unwrapped_words, _wrapped
from tests.ui.conftest import named, wait_for_data


def _query(page):
    return page.evaluate("() => Object.fromEntries(new URLSearchParams(location.search))")


@pytest.mark.smoke
def test_a_french_link_shows_the_bench_in_french_and_the_switch_brings_english_back(page, server):
    page.set_default_timeout(20_000)
    page.goto(server + "?lang=fr&mode=braking")
    wait_for_data(page)
    expect(page.get_by_role("heading", name="Banc d'essai du coupleur hydraulique")).to_be_visible()
    page.wait_for_function('() => document.title === "Banc d\'essai du coupleur hydraulique"')
    assert page.evaluate("() => document.documentElement.lang") == "fr"
    expect(page.get_by_role("button", name="Lecture", exact=True)).to_be_visible()
    expect(page.get_by_role("button", name="Serrer le frein", exact=True)).to_be_visible()
    expect(page.locator(".bench-status").first).to_contain_text("Moteur en marche")
    expect(page.locator(".bench-clock")).to_contain_text("Freinage : blocage de la turbine en marche normale")
    title = page.evaluate(f"() => {named('speeds')}.title.text")
    events = page.evaluate(f"() => Array.from({named('events')}.data.label)")
    assert (title, events[0]) == ("Vitesses", "serrage du frein")
    box = page.get_by_label("Remplissage d'huile [%]", exact=True)
    box.fill("150")
    box.press("Enter")
    expect(page.get_by_text(re.compile("Remplissage d'huile = 150(,0)? est hors de sa plage valide"))).to_be_visible()
    # The link keeps its identifiers in every language.
    assert _query(page)["mode"] == "braking" and _query(page)["lang"] == "fr"

    page.get_by_role("button", name="English", exact=True).click()
    expect(page.get_by_role("button", name="Play", exact=True)).to_be_visible()
    expect(page.get_by_label("Oil fill [%]", exact=True)).to_be_visible()
    expect(page.get_by_text(re.compile("Oil fill = 150(\\.0)? is outside its valid range"))).to_be_visible()
    page.wait_for_function(f"() => {named('speeds')}.title.text === 'Speeds'")
    page.wait_for_function("() => new URLSearchParams(location.search).get('lang') === 'en'")
    assert page.evaluate("() => [document.documentElement.lang, document.title]") == ["en", "Fluid-coupling test bench"]


def test_every_control_has_a_name_a_screen_reader_can_say(dashboard):
    for label in (
        "Oil fill [%]",
        "J1, pump side [kg·m²]",
        "J2, turbine side with flywheel [kg·m²]",
        "Loss coefficient L [-]",
        "Inertance length Φ [m]",
        "Motor torque, constant [N·m]",
        "Brake torque [N·m]",
    ):
        expect(dashboard.get_by_role("slider", name=f"{label}:", exact=True)).to_have_count(1)
    unnamed = dashboard.evaluate("""() => {
        const found = [];
        const walk = (root) => {
            for (const node of root.querySelectorAll("*")) {
                if (node.shadowRoot) walk(node.shadowRoot);
                const control = ["BUTTON", "SELECT", "INPUT"].includes(node.tagName) ||
                    node.getAttribute("role") === "slider";
                if (!control || node.type === "file" || node.offsetParent === null ||
                    node.getAttribute("aria-hidden") === "true") continue;
                const labelled = node.getAttribute("aria-label") || node.textContent.trim() || node.title ||
                    (node.id && root.querySelector(`label[for="${node.id}"]`)) || node.closest("label");
                if (!labelled) found.push(node.outerHTML.slice(0, 120));
            }
        };
        walk(document);
        return found;
    }""")
    assert unnamed == [], "\n".join(unnamed)


PAGE_TEXT = """() => {
  const texts = [];
  const walk = (root) => {
    for (const node of root.querySelectorAll("*")) {
      if (node.shadowRoot) walk(node.shadowRoot);
      if (["STYLE", "SCRIPT", "OPTION"].includes(node.tagName.toUpperCase()) || node.closest?.("[hidden]")) continue;
      for (const child of node.childNodes) {
        if (child.nodeType === Node.TEXT_NODE && child.textContent.trim()) texts.push(child.textContent.trim());
      }
      for (const attribute of ["aria-label", "title", "placeholder"]) {
        if (node.getAttribute(attribute)) texts.push(node.getAttribute(attribute));
      }
    }
  };
  walk(document);
  // What Bokeh paints on its canvases: titles, axis labels, legend labels, the event marks.
  for (const doc of window.Bokeh.documents) {
    for (const model of doc.all_models) {
      if (model.type === "Title" && model.text) texts.push(model.text);
      if (model.type?.endsWith("Axis") && model.axis_label) texts.push(model.axis_label);
      if (model.type === "LegendItem") texts.push(model.label.value);
    }
  }
  texts.push(...Array.from(window.Bokeh.documents.map((d) => d.get_model_by_name("events")).find((m) => m).data.label));
  return texts;
}"""
"""Every text of the page a person reads or hears, in its shadow roots too, and on its canvases."""


def test_a_language_added_by_one_file_is_the_whole_pages_in_a_browser(own_server, browser, tmp_path):
    """Its bench script, figures, schematic, events and clock included: a word the catalogue lacks, which the
    page would show as its key or in English, is a word outside ⟦...⟧."""
    catalogue_file = tmp_path / f"{PSEUDO}.toml"
    words = {key: _wrapped(text) for key, text in catalogue("en").items() if not is_english_only(key)}
    catalogue_file.write_text(_toml(words), encoding="utf-8")
    server = own_server(code=f"from app.i18n import add_catalogue\nadd_catalogue({str(catalogue_file)!r})")
    page = browser.new_page()
    page.set_default_timeout(30_000)
    page.goto(server.url + f"?lang={PSEUDO}&mode=mode4&speed=10")
    wait_for_data(page)
    page.get_by_role("button", name=f"{OPEN}Play{CLOSE}", exact=True).click()
    expect(page.locator(".bench-clock strong")).to_have_text(f"{OPEN}Finished{CLOSE}")
    page.get_by_role("button", name=f"{OPEN}Energy plot{CLOSE}", exact=True).click()
    texts = page.evaluate(PAGE_TEXT)
    assert len(texts) > 100
    # The time, the power's units, the schematic's tachometers and torque meters.
    symbols = {"t", "W", "kW", "n", "M_P", "M_T"}
    unwrapped = [(text, set(_unwrapped_words(text, _lesson_texts())) - symbols) for text in texts]
    assert [(text, words) for text, words in unwrapped if words] == []
    shown = " ".join(texts)
    assert f"{OPEN}motor on{CLOSE}" in shown and f"{OPEN}Where the energy goes{CLOSE}" in shown
    page.close()
