"""French and English in a real browser, and what a screen reader is told."""

import re

import pytest
from playwright.sync_api import expect

from tests.ui.conftest import named, wait_for_data


def _query(page):
    return page.evaluate("() => Object.fromEntries(new URLSearchParams(location.search))")


@pytest.mark.smoke
def test_a_french_link_shows_the_bench_in_french_and_the_switch_brings_english_back(page, server):
    page.set_default_timeout(20_000)
    page.goto(server + "?lang=fr&mode=braking")
    wait_for_data(page)
    expect(page.get_by_text("Banc d'essai du coupleur hydraulique")).to_be_visible()
    expect(page.get_by_role("button", name="Lecture", exact=True)).to_be_visible()
    expect(page.get_by_role("button", name="Bloquer le frein")).to_be_visible()
    expect(page.locator(".bench-status").first).to_contain_text("Moteur marche")
    expect(page.locator(".bench-clock")).to_contain_text("Freinage : la turbine bloquée en marche normale")
    title = page.evaluate(f"() => {named('speeds')}.title.text")
    events = page.evaluate(f"() => Array.from({named('events')}.data.label)")
    assert (title, events[0]) == ("Vitesses", "blocage du frein")
    box = page.get_by_label("Remplissage d'huile [%]", exact=True)
    box.fill("150")
    box.press("Enter")
    expect(page.get_by_text(re.compile("Remplissage d'huile = 150(\\.0)? est hors de sa plage valide"))).to_be_visible()
    # The link keeps its identifiers in every language.
    assert _query(page)["mode"] == "braking" and _query(page)["lang"] == "fr"

    page.get_by_role("button", name="English", exact=True).click()
    expect(page.get_by_role("button", name="Play", exact=True)).to_be_visible()
    expect(page.get_by_label("Oil fill [%]", exact=True)).to_be_visible()
    expect(page.get_by_text(re.compile("Oil fill = 150(\\.0)? is outside its valid range"))).to_be_visible()
    page.wait_for_function(f"() => {named('speeds')}.title.text === 'Speeds'")
    page.wait_for_function("() => new URLSearchParams(location.search).get('lang') === 'en'")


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
