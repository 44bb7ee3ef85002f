"""A lesson in a real browser: it pauses at each stop, asks, shades the phase, and ends with a score."""

import re

import numpy as np
import pytest
from playwright.sync_api import expect

from app.bench.setups import lesson_run
from app.bench.state import BenchSession
from app.lessons.files import lessons
from app.lessons.state import LessonSession, filled
from tests.ui.conftest import column, live, named, wait_for_data

LESSON = "mode2"


def test_a_lesson_runs_to_its_end_pausing_at_each_phase_with_its_questions_answered(page, server):
    outside = []
    page.on(
        "request",
        lambda request: (
            outside.append(request.url) if not re.match(r"(blob:)?http://localhost:\d+/", request.url) else None
        ),
    )
    page.set_default_timeout(20_000)
    page.goto(f"{server}?lesson={LESSON}&speed=4")
    wait_for_data(page)
    lesson = filled(LESSON)
    panel = page.locator(".bench-lesson")
    panel.get_by_text(lesson.title["en"]).wait_for()
    # The intro's $M_T$ is typeset by KaTeX, from the server's own copy: nothing is fetched from elsewhere.
    assert panel.locator(".katex").count() > 0
    panel.get_by_role("button", name="Begin").click()
    right = 0
    for number, step in enumerate(lesson.steps):
        panel.get_by_text("Predict, then press Continue").wait_for()
        assert f"t = {step.start:.2f} s" in page.locator(".bench-clock").inner_text()
        shown = column(page, "time_s")
        assert step.start - 0.011 <= shown[-1] <= step.start + 1e-9, "the run is shown up to the stop, no further"
        choice = step.answer if number != 1 else (step.answer + 1) % len(step.choices)
        right += choice == step.answer
        panel.get_by_role("button", name=step.choices[choice]["en"], exact=True).click()
        panel.get_by_role("button", name="Continue").click()
        verdict = "Right" if choice == step.answer else "Not this time"
        panel.get_by_text(re.compile(f"^{verdict}")).wait_for()
        assert f"t = {step.end:.2f} s" in page.locator(".bench-clock").inner_text()
        phases = page.evaluate(
            f"() => {{ const d = {named('phases')}.data; "
            "return [Array.from(d.start_s), Array.from(d.end_s), Array.from(d.label)]; }"
        )
        assert phases == [
            [s.start for s in lesson.steps[: number + 1]],
            [s.end for s in lesson.steps[: number + 1]],
            [s.phase["en"] for s in lesson.steps[: number + 1]],
        ]
        panel.get_by_role("button", name="Continue").click()
    panel.get_by_text(f"Lesson finished: {right} of {len(lesson.steps)} predictions right.").wait_for()
    assert "Finished" in page.locator(".bench-clock").inner_text()
    assert outside == []
    panel.get_by_role("button", name="Close the lesson").click()
    page.wait_for_function("() => new URLSearchParams(location.search).get('lesson') === 'none'")
    assert not panel.is_visible()


def test_space_plays_and_pauses_unless_a_control_has_the_focus(dashboard):
    clock = dashboard.locator(".bench-clock")
    dashboard.locator("body").press(" ")
    expect(clock).to_have_text(re.compile("^Playing"))
    dashboard.locator("body").press(" ")
    expect(clock).to_have_text(re.compile("^Paused"))
    box = dashboard.get_by_label("Oil fill [%]", exact=True)
    box.focus()
    box.press(" ")
    dashboard.wait_for_timeout(300)
    assert clock.inner_text().startswith("Paused")


def test_a_lesson_shows_nothing_past_its_open_question_whatever_the_page_is_asked(page, server):
    page.set_default_timeout(20_000)
    page.goto(f"{server}?lesson=mode2&speed=4&seed=7")
    wait_for_data(page)
    lesson, panel = filled("mode2"), page.locator(".bench-lesson")
    panel.get_by_text(lesson.title["en"]).wait_for()
    assert column(page, "time_s")[-1] <= 1e-9, "the intro shows the bench at t = 0, not the finished run"
    notice = page.locator(".bench-notice")
    page.get_by_role("button", name="Play", exact=True).click()
    expect(notice).to_contain_text("The lesson waits for your prediction")
    panel.get_by_role("button", name="Begin").click()
    panel.get_by_text("Predict, then press Continue").wait_for()
    start = lesson.steps[0].start
    page.locator(".bench-clock").click()  # the page, not a control, has the focus: Space is the page's
    page.keyboard.press("Space")
    page.get_by_role("button", name="Play", exact=True).click()
    expect(page.get_by_role("button", name="Brake lock")).to_be_disabled()
    # The line the question is about (M_T) is drawn above the others, and thicker.
    top_line = f"{named('torques')}.renderers.at(-1)"
    on_top = page.evaluate(f"() => [{top_line}.name, {top_line}.glyph.line_width.value]")
    assert on_top == [lesson.steps[0].check["column"], 4]
    page.wait_for_timeout(1000)  # at 4× real time, 4 s of the run had the page played
    assert column(page, "time_s")[-1] <= start + 1e-9
    assert f"t = {start:.2f} s" in page.locator(".bench-clock").inner_text()
    # The choices in the order the seed gives, kept when the language changes.
    order = LessonSession(BenchSession(lesson="mode2"), seed=7).choice_order(0)
    buttons = panel.locator(".choices button")
    assert buttons.all_inner_texts() == [lesson.steps[0].choices[index]["en"] for index in order]
    page.get_by_role("button", name="Français").click()
    expect(buttons.first).to_have_text(lesson.steps[0].choices[order[0]]["fr"])
    assert buttons.all_inner_texts() == [lesson.steps[0].choices[index]["fr"] for index in order]
    panel.get_by_role("button", name="Passer cette question").click()
    panel.get_by_role("button", name="Continuer").click()
    answer = lesson.steps[0].choices[lesson.steps[0].answer]["fr"]
    expect(panel.get_by_text(f"Question passée. Le banc montre : {answer}")).to_be_visible()
    assert column(page, "time_s")[-1] >= lesson.steps[0].end - 0.011


def test_the_landing_page_invites_a_lesson_in_its_language(page, server):
    page.set_default_timeout(20_000)
    page.goto(f"{server}?lang=fr")
    wait_for_data(page)
    first = lessons()[0]
    page.get_by_role("button", name="Commencer une leçon").click()
    expect(page.locator(".bench-lesson").get_by_text(first.title["fr"])).to_be_visible()
    expect(page.get_by_role("button", name="Commencer une leçon")).to_be_hidden()


FOCUS_BOX = f"""(column) => {{
  const line = {named("turbine_speed_rpm")}.document.get_model_by_name(column);
  const figure = [...line.document.all_models].find((m) => m.type === 'Figure' && m.renderers.includes(line));
  const box = window.Bokeh.index.find_one(figure)?.el.getBoundingClientRect();
  const range = figure.y_range;
  return {{name: figure.name, top: box?.top, bottom: box?.bottom, on_top: figure.renderers.at(-1) === line,
    range: [range.start, range.end]}};
}}"""
"""JavaScript: where the plot of a column's live line is, whether the line is drawn above the others, and its
y range."""


@pytest.mark.parametrize(("width", "height"), [(1366, 768), (768, 1024)])
def test_the_plot_a_question_asks_about_is_in_view_with_it(browser, server, width, height):
    page = browser.new_page(viewport={"width": width, "height": height})
    page.set_default_timeout(20_000)
    page.goto(f"{server}?lesson=braking&speed=8&seed=3")
    lesson, panel = filled("braking"), page.locator(".bench-lesson")
    run = lesson_run(lesson.mode, lesson.settings)
    panel.get_by_role("button", name="Begin").click()
    for number, step in enumerate(lesson.steps):
        for shown in ("Predict, then press Continue", re.compile("^(Right|Not this time)")):
            panel.get_by_text(shown).wait_for()
            page.wait_for_timeout(300)  # the page brings the plot up after the panel's new text is laid out
            box, plot = panel.bounding_box(), page.evaluate(FOCUS_BOX, step.check["column"])
            assert box["y"] >= 0 and box["y"] + box["height"] <= height, "the lesson's panel is in view"
            assert plot["top"] >= box["y"] + box["height"] - 1 and plot["bottom"] <= height + 1, (plot, box)
            assert plot["on_top"]
            if shown != "Predict, then press Continue":
                break
            if number == 0:
                # Its axis spans the run so far, not what is to come: M_T's peak would give its rise away.
                ahead = run[step.check["column"]][run["time_s"] > step.start + 0.05]
                assert plot["range"][1] < ahead.max(), (plot["range"], ahead.max())
            buttons = panel.locator(".choices button")
            buttons.nth(1).click()
            expect(buttons.nth(1)).to_have_attribute("aria-pressed", "true")
            expect(buttons.nth(0)).to_have_attribute("aria-pressed", "false")
            panel.get_by_role("button", name="Continue").click()
        if step.check["column"] == "oil_temperature_C":
            # The oil's rise of a few degrees fills its axis: the plug's limit, far above, is off it.
            low, high = plot["range"]
            temperature = np.array(column(page, "oil_temperature_C", source=live("oil_temperature_C")))
            assert high < 100 and np.ptp(temperature) > 0.3 * (high - low), (plot["range"], np.ptp(temperature))
        panel.get_by_role("button", name="Continue").click()
    page.close()
