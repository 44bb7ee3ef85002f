"""Lessons: every file loads, its right answers are what its run shows, and a lesson plays to its end."""

import re

import numpy as np
import pytest

from app.bench.state import BenchSession, model_values, scenario_for
from app.dashboard import Dashboard
from app.i18n import LANGUAGES
from app.inputs import BY_KEY
from app.lessons.state import LessonError, LessonSession, by_name, lessons, parse_lesson, shows, to_html
from model import simulate
from model.summary import time_to_stop

EXPECTED = {"mode1", "mode2", "mode3", "mode4", "braking", "runup", "fill"}


def test_every_built_in_mode_and_the_fill_have_a_lesson():
    assert {lesson.name for lesson in lessons()} == EXPECTED
    assert {lesson.mode for lesson in lessons()} >= {"mode1", "mode2", "mode3", "mode4", "braking", "runup"}


@pytest.mark.parametrize("lesson", lessons(), ids=lambda lesson: lesson.name)
def test_a_lesson_stops_inside_its_run_and_its_answers_are_what_the_run_shows(lesson):
    run = simulate(lesson.mode, **model_values(lesson.settings))
    duration = scenario_for(lesson.mode).duration
    for number, step in enumerate(lesson.steps, start=1):
        assert 0.0 <= step.start < step.end <= duration, f"step {number}"
        assert shows(run, step.start, step.end, step.check), f"step {number}: the run does not show {step.check}"


def _run(values, step=0.01):
    return {"time_s": np.arange(len(values)) * step, "turbine_torque_Nm": np.asarray(values, dtype=float)}


@pytest.mark.parametrize(
    ("values", "trend"),
    [
        (np.linspace(0.0, 10.0, 101), "rises"),
        (np.linspace(10.0, 0.0, 101), "falls"),
        (np.full(101, 3.0), "holds"),
        (np.concatenate([np.linspace(0.0, 10.0, 51), np.linspace(9.8, 5.0, 50)]), "peaks"),
    ],
)
def test_a_trend_is_shown_by_its_shape_and_by_no_other(values, trend):
    run = _run(np.concatenate([[0.0, 10.0], values]))  # the run's range is [0, 10] whatever the shape
    checks = {
        name: shows(run, 0.02, 1.02, {"column": "turbine_torque_Nm", "trend": name})
        for name in ("rises", "falls", "holds", "peaks")
    }
    assert checks == {name: name == trend for name in checks}


def test_a_level_bounds_the_phase_mean():
    run = _run(np.full(50, 3.0))
    check = {"column": "turbine_torque_Nm", "trend": "holds"}
    assert shows(run, 0.0, 0.4, {**check, "below": 3.5}) and not shows(run, 0.0, 0.4, {**check, "below": 2.5})
    assert shows(run, 0.0, 0.4, {**check, "above": 2.5}) and not shows(run, 0.0, 0.4, {**check, "above": 3.5})


def _lesson(**step):
    texts = {"en": "x", "fr": "x"}
    base = {
        "phase": texts,
        "start": 1.0,
        "end": 2.0,
        "question": texts,
        "choices": [texts, texts],
        "answer": 0,
        "text": texts,
        "check": {"column": "turbine_torque_Nm", "trend": "rises"},
    }
    return {"mode": "mode1", "title": texts, "intro": texts, "steps": [{**base, **step}]}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"start": 2.0}, "start 2 s is not before end 2 s"),
        ({"answer": 2}, "answer must index"),
        ({"question": {"fr": "en français seulement"}}, "question needs a table of texts by language, English (en)"),
        ({"question": {"en": "x", "fr": 3}}, "question in fr must be text"),
        ({"check": {"column": "turbine_torque_Nm", "trend": "wobbles"}}, "a trend, one of"),
        ({"check": {"column": "no_such_column", "trend": "rises"}}, "a schema column"),
        ({"end": "soon"}, "needs numbers start and end"),
    ],
)
def test_a_bad_lesson_is_refused_naming_the_file_step_and_fault(change, message):
    with pytest.raises(LessonError, match="lesson broken, step 1") as error:
        parse_lesson("broken", _lesson(**change))
    assert message in str(error.value)


def test_every_shipped_lesson_speaks_every_language_of_the_catalogues():
    """A lesson without a language's texts shows its English there (tests/test_catalogue.py); the shipped
    ones have them all."""
    for lesson in lessons():
        texts = [lesson.title, lesson.intro]
        for step in lesson.steps:
            texts += [step.phase, step.question, step.text, *step.choices]
        for language in LANGUAGES:
            assert all(language in text for text in texts), (lesson.name, language)


def test_overlapping_steps_and_an_unknown_mode_are_refused():
    data = _lesson()
    data["steps"].append({**data["steps"][0], "start": 1.5, "end": 3.0})
    with pytest.raises(LessonError, match="before the previous ends"):
        parse_lesson("broken", data)
    with pytest.raises(LessonError, match="mode must be one of"):
        parse_lesson("broken", {**_lesson(), "mode": "mode9"})


def test_the_lessons_math_reaches_katex_whole_and_the_prose_as_markdown():
    page = to_html("A *torque* $M_{T1} = \\rho A_2 c_2$ and\n\n$$\\begin{cases} a \\\\ b < c \\end{cases}$$")
    assert "<em>torque</em>" in page
    assert "$M_{T1} = \\rho A_2 c_2$" in page
    assert "$$\\begin{cases} a \\\\ b &lt; c \\end{cases}$$" in page


def _report_stop(bench):
    """What the browser does with a cue: play (from the start if asked) and pause at the stop."""
    cue = bench.cue
    if cue["restart"]:
        bench.reset()
    bench.play(0.0 if cue["restart"] else bench.time)
    if cue["until"] is None:
        bench.finish()
    else:
        bench.pause(cue["until"])


def test_a_lesson_plays_step_by_step_to_its_end_and_counts_the_right_predictions():
    bench = BenchSession(fill_percent=60.0)
    session = LessonSession(bench)
    bench.lesson = "mode1"
    assert (bench.mode, bench.fill_percent, session.stage) == ("mode1", BY_KEY["fill_percent"].initial, "intro")
    session.begin()
    lesson = session.lesson
    for number, step in enumerate(lesson.steps):
        _report_stop(bench)
        assert (session.stage, session.step, bench.time) == ("question", number, step.start)
        session.answer(step.answer if number else (step.answer + 1) % len(step.choices))
        session.go_on()
        _report_stop(bench)
        assert session.stage == "explained"
        assert session.phases[-1] == {"start_s": step.start, "end_s": step.end, "label": step.phase}
        session.go_on()
    _report_stop(bench)
    assert session.stage == "done"
    assert session.right == len(lesson.steps) - 1


def test_a_lesson_sets_its_bench_and_another_mode_leaves_it():
    bench = BenchSession()
    session = LessonSession(bench)
    bench.lesson = "fill"
    assert (bench.mode, bench.fill_percent) == ("braking", 50.0)
    bench.mode = "mode2"
    assert (bench.lesson, session.stage) == ("none", "off")


def test_a_link_to_a_lesson_opens_it():
    bench = BenchSession.from_link({"lesson": "mode4"})
    assert LessonSession(bench).stage == "intro" and bench.mode == "mode4" and not bench.error


def test_the_shaded_phases_follow_the_language():
    dashboard = Dashboard(state=BenchSession(lesson="mode1"))
    bench, session = dashboard.state, dashboard.lesson
    session.begin()
    _report_stop(bench)
    session.answer(0)
    session.go_on()
    _report_stop(bench)
    assert dashboard.bench.canvas.phases["label"] == ["Linear increase"]
    bench.language = "fr"
    assert dashboard.bench.canvas.phases["label"] == ["Croissance linéaire"]


def test_a_lesson_never_lets_the_page_reveal_past_its_open_question():
    bench = BenchSession()
    session = LessonSession(bench, seed=1)
    bench.lesson = "mode2"
    lesson = session.lesson
    # The intro shows the bench at t = 0: the finished run would answer the questions.
    assert (bench.status, bench.time, session.limit, session.focus) == ("ready", 0.0, 0.0, "")
    limits = [session.limit]
    session.begin()
    for number, step in enumerate(lesson.steps):
        limits.append(session.limit)
        _report_stop(bench)
        assert session.stage == "question" and session.limit == step.start == bench.time
        assert session.focus == step.check["column"], "the line the question is about comes forward"
        session.skip() if number == 1 else session.answer(step.answer)
        assert session.limit == step.start, "answered, the phase waits for Continue"
        session.go_on()
        limits.append(session.limit)
        _report_stop(bench)
        assert session.stage == "explained" and session.limit == step.end
        session.go_on()
    limits.append(session.limit)
    _report_stop(bench)
    assert session.stage == "done" and session.limit is None and session.focus == ""
    first, second = lesson.steps[:2]
    assert limits[:4] == [0.0, first.start, first.end, second.start], "playing, to the next stop and no further"
    assert (session.right, session.skipped) == (len(lesson.steps) - 1, 1)


def test_a_skipped_question_is_counted_and_its_phase_still_shown():
    bench = BenchSession()
    session = LessonSession(bench)
    bench.lesson = "mode2"
    session.begin()
    _report_stop(bench)
    session.skip()
    assert (session.stage, session.choice, session.passed, session.skipped, session.right) == (
        "answered",
        None,
        True,
        1,
        0,
    )
    session.go_on()
    _report_stop(bench)
    assert session.stage == "explained" and session.phases[-1]["end_s"] == session.current.end
    session.go_on()
    assert not session.passed, "the next question is not skipped"
    session.skip()
    session.skip()
    assert session.skipped == 2


def test_each_steps_choices_are_shuffled_by_the_seed_and_each_choice_comes_first_as_often():
    bench = BenchSession()
    orders = {}
    for seed in range(40):
        session = LessonSession(bench, seed=seed)
        bench.lesson = "mode2"
        orders[seed] = [tuple(session.choice_order(step)) for step in range(len(session.lesson.steps))]
        assert orders[seed] == [tuple(LessonSession(bench, seed=seed).choice_order(s)) for s in range(3)]
        for step, order in enumerate(orders[seed]):
            assert sorted(order) == list(range(len(session.lesson.steps[step].choices)))
        bench.lesson = "none"
    firsts = [order[0] for seeded in orders.values() for order in seeded]
    # Each choice comes first in about a third of the 120 steps offered (three choices each).
    assert all(25 <= firsts.count(index) <= 55 for index in range(3)), firsts
    assert len({tuple(seeded) for seeded in orders.values()}) > 30


def test_the_lesson_files_do_not_put_the_right_answer_first_in_most_steps():
    answers = [step.answer for lesson in lessons() for step in lesson.steps]
    assert answers.count(0) <= len(answers) / 2, answers


def _at(run, column, time):
    return float(np.interp(time, run["time_s"], run[column]))


def test_the_figures_the_braking_and_fill_lessons_quote_are_their_runs():
    service, half = simulate("braking"), simulate("braking", fill=0.5)
    parameters = service.parameters
    before, after = _at(service, "motor_speed_rpm", 0.99), service["motor_speed_rpm"][-1]
    braking, fill = by_name("braking"), by_name("fill")
    comma = lambda text: text.replace(".", ",")  # noqa: E731
    quoted = [
        (fill.intro, f"{_at(service, 'turbine_speed_rpm', 0.9):.0f} rpm", "tr/min"),
        (fill.intro, f"held {_at(service, 'turbine_torque_Nm', 5.9):.0f} N·m", "tenait"),
        (fill.intro, f"{100 * parameters['fill']:.0f} %", None),
        (fill.steps[0].text, f"about {100 * _at(half, 'slip', 0.9):.0f} %", "environ"),
        (fill.steps[0].text, f"near {round(_at(half, 'turbine_speed_rpm', 0.9), -2):.0f} rpm", "vers"),
        (fill.steps[1].text, f"about {_at(half, 'turbine_torque_Nm', 5.9):.0f} N·m", "environ"),
        (braking.steps[0].text, f"{parameters['J2'] - parameters['J_flywheel']:.1f} kg·m²", None),
        (braking.steps[0].text, f"about {time_to_stop(service, service.events):.1f} s", None),
        (braking.steps[1].text, f"from {before:.0f} to {after:.0f} rpm, by {100 * (1 - after / before):.0f} %", "de"),
    ]
    for texts, english, french_lead in quoted:
        assert english in texts["en"], english
        # The French says the same figures, with decimal commas and its own units and words around them.
        figures = [comma(figure) for figure in re.findall(r"\d+(?:\.\d+)?", english)]
        assert all(figure in texts["fr"] for figure in figures), (english, texts["fr"])
        assert french_lead is None or french_lead in texts["fr"]


def test_each_phase_shown_has_a_shade_of_its_own_and_neighbours_labels_on_lines_of_their_own():
    dashboard = Dashboard(state=BenchSession(lesson="mode3"))
    bench, session = dashboard.state, dashboard.lesson
    session.begin()
    for step in session.lesson.steps:
        _report_stop(bench)
        session.answer(step.answer)
        session.go_on()
        _report_stop(bench)
        session.go_on()
    phases = dashboard.bench.canvas.phases
    count = len(session.lesson.steps)
    assert len(phases["color"]) == len(phases["label_y"]) == count == 5
    assert len(set(phases["color"])) == count, "five phases, five shades"
    heights = phases["label_y"]
    assert all(len({*heights[i : i + 3]}) == 3 for i in range(count - 2)), "three phases in a row: three lines"
