"""Accessibility in a real browser: axe-core finds nothing of impact moderate or more on the landing page, at a
lesson's question and in presentation mode; a skip link brings Play within three Tab stops; every control shows
its focus at 3:1 against what lies behind it."""

import re
from pathlib import Path

import pytest
from playwright.sync_api import expect

from app.i18n import word
from app.lessons.files import by_name
from tests.ui.conftest import wait_for_data

ROOT = Path(__file__).resolve().parents[2]
AXE = ROOT / "node_modules" / "axe-core" / "axe.min.js"
"""axe-core's own bundle, a devDependency of package.json: `npm ci` brings it."""
FAILING_IMPACTS = ("moderate", "serious", "critical")
LESSON = "mode2"
DEEP_ACTIVE = """() => {
  let node = document.activeElement;
  while (node?.shadowRoot?.activeElement) node = node.shadowRoot.activeElement;
  return node;
}"""
"""The element that holds the focus, down through the shadow roots that hold it."""
SETTLED = """() => {
  const handles = [];
  const walk = (root) => {
    for (const node of root.querySelectorAll("*")) {
      if (node.shadowRoot) walk(node.shadowRoot);
      if (node.classList.contains("noUi-handle")) handles.push(node);
    }
  };
  walk(document);
  return handles.length > 0 && handles.every((handle) => handle.hasAttribute("aria-label"));
}"""
"""The page's script has named every slider's handle (js/controls.js labelControls, once the sidebar is in)."""


def open_page(page, server, view, language):
    """The page of ``view`` in ``language``, loaded and settled: at its first question for a lesson."""
    page.set_default_timeout(30_000)
    query = {"landing": "", "lesson": f"lesson={LESSON}&seed=7&speed=4&", "presentation": "present=1&mode=braking&"}
    page.goto(f"{server}?{query[view]}lang={language}")
    wait_for_data(page)
    if view == "lesson":
        panel = page.locator(".bench-lesson")
        panel.get_by_text(by_name(LESSON).title[language]).wait_for()
        panel.get_by_role("button", name=word("lesson.begin", language), exact=True).click()
        panel.get_by_text(word("lesson.predict", language)).wait_for()
        panel.get_by_role("button", name=by_name(LESSON).steps[0].choices[0][language], exact=True).wait_for()
    page.wait_for_function(SETTLED)


def axe_results(page):
    if not AXE.exists():
        pytest.fail("node_modules/axe-core is missing: run `npm ci` in the repository root")
    page.add_script_tag(path=str(AXE))
    return page.evaluate("() => axe.run(document)")


# Each view once, and the landing page in both languages: the rules are of the page's structure, which the
# language changes only in its words (their names and the page's lang).
@pytest.mark.parametrize(
    ("view", "language"), [("landing", "en"), ("landing", "fr"), ("lesson", "fr"), ("presentation", "en")]
)
def test_axe_finds_nothing_of_moderate_impact_or_more(page, server, view, language):
    open_page(page, server, view, language)
    results = axe_results(page)
    # Panel draws the page in shadow roots: axe looked inside them, down to the bench's own Play.
    named = next(rule for rule in results["passes"] if rule["id"] == "button-name")
    assert any('data-word="page.play"' in node["html"] and len(node["target"][0]) > 2 for node in named["nodes"])
    found = [
        f"{rule['id']} ({rule['impact']}, {len(rule['nodes'])}): {rule['help']}\n"
        + "\n".join(f"    {node['target']}" for node in rule["nodes"])
        for rule in results["violations"]
        if rule["impact"] in FAILING_IMPACTS
    ]
    assert found == [], "\n".join(found)


@pytest.mark.parametrize("language", ["en", "fr"])
def test_a_skip_link_is_the_first_tab_stop_and_brings_play_within_three(page, server, language):
    open_page(page, server, "landing", language)
    play = word("page.play", language)
    stops = []
    while len(stops) < 3:
        page.keyboard.press("Tab")
        stops.append(page.evaluate_handle(DEEP_ACTIVE).as_element())
        if stops[-1].evaluate("(node) => node.matches('a.bench-skip')"):
            page.keyboard.press("Enter")
            stops.append(page.evaluate_handle(DEEP_ACTIVE).as_element())
        if stops[-1].evaluate("(node) => node.matches('button.play')"):
            break
    assert stops[0].inner_text() == word("dashboard.skip_to_bench", language), "the skip link comes first"
    assert stops[-1].inner_text() == play and len(stops) <= 3, [stop.inner_text() for stop in stops]
    page.keyboard.press("Enter")  # Play itself, from the keyboard
    expect(page.locator(".bench-clock strong")).to_have_text(word("page.statuses.playing", language))
    page.get_by_role("button", name=word("page.pause", language), exact=True).click()


def luminance(rgb):
    """WCAG 2's relative luminance of an sRGB colour, 0-255 a channel."""
    linear = [c / 255 / 12.92 if c / 255 <= 0.04045 else ((c / 255 + 0.055) / 1.055) ** 2.4 for c in rgb]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def contrast(one, other):
    """WCAG 2's contrast ratio of two sRGB colours, 1 to 21."""
    light, dark = sorted((luminance(one), luminance(other)), reverse=True)
    return (light + 0.05) / (dark + 0.05)


def rgba(css):
    """``rgb(r, g, b)`` or ``rgba(r, g, b, a)`` as its channels and alpha."""
    numbers = [float(n) for n in re.findall(r"[\d.]+", css)]
    return numbers[:3], numbers[3] if len(numbers) > 3 else 1.0


def over(css, ground):
    """The colour ``css`` shows painted over the opaque ``ground``."""
    rgb, alpha = rgba(css)
    return [alpha * c + (1 - alpha) * g for c, g in zip(rgb, ground, strict=True)]


FOCUS_RING = f"""() => {{
  const node = ({DEEP_ACTIVE})();
  const style = getComputedStyle(node);
  // What the ring is drawn on, out through the shadow roots: the control's own ground too if it is drawn inside.
  const grounds = [];
  for (let at = parseFloat(style.outlineOffset) < 0 ? node : node.parentNode; at; at = at.parentNode ?? at.host) {{
    if (at.nodeType === Node.ELEMENT_NODE) grounds.push(getComputedStyle(at).backgroundColor);
  }}
  const name = node.getAttribute("aria-label") || node.textContent.trim() || node.title ||
    node.closest(".bk-input-group")?.querySelector("label")?.textContent.trim() || "";
  return {{
    control: `${{node.tagName.toLowerCase()}}${{node.role ? `[role=${{node.role}}]` : ""}} ${{name.slice(0, 40)}}`,
    style: style.outlineStyle, width: parseFloat(style.outlineWidth), color: style.outlineColor, grounds,
  }};
}}"""
"""The control that holds the focus, its outline and the grounds under it, innermost first."""
MARK = f"""() => {{
  const node = ({DEEP_ACTIVE})();
  const seen = "tabStop" in node.dataset;
  node.dataset.tabStop = "";
  return seen;
}}"""
"""Mark the control that holds the focus as visited; whether it was already."""


def ground_of(grounds):
    """The opaque colour behind a ring: the grounds innermost first, blended, over the page's white."""
    colour = [255.0, 255.0, 255.0]
    for css in reversed(grounds):
        colour = over(css, colour)
    return colour


@pytest.mark.parametrize("view", ["landing", "lesson"])
def test_every_control_shows_its_focus_at_three_to_one(page, server, view):
    open_page(page, server, view, "en")
    rings = []
    for _ in range(150):
        page.keyboard.press("Tab")
        if page.evaluate(f"() => ({DEEP_ACTIVE})() === document.body"):
            continue
        if page.evaluate(MARK):
            break
        rings.append(page.evaluate(FOCUS_RING))
    controls = [ring["control"] for ring in rings]
    assert len(rings) > 30 and "button Play" in controls and any("[role=slider]" in c for c in controls), controls
    poor = []
    for ring in rings:
        ground = ground_of(ring["grounds"])
        ratio = contrast(over(ring["color"], ground), ground) if ring["style"] not in ("none", "auto") else 0.0
        if ring["width"] < 2 or ratio < 3:
            poor.append(f"{ring['control']}: {ring['style']} {ring['width']} px {ring['color']}, {ratio:.2f}:1")
    assert poor == [], "\n".join(poor)
