"""Lessons: every file loads, its right answers are what its run shows, the figures it quotes are its runs',
what it sets or asks the student to set is in range and warns of nothing unasked, and a lesson plays to its end."""

import re

import numpy as np
import pytest

from app.bench.setups import model_values, scenario_for
from app.bench.state import BenchSession
from app.dashboard import Dashboard
from app.i18n import LANGUAGES
from app.inputs import BY_KEY
from app.lessons.figures import LessonError, figure_text, figure_values, shows
from app.lessons.files import lessons, parse_lesson
from app.lessons.state import LessonSession, filled, to_html
from model import simulate
from model.summary import time_to_stop

EXPECTED = {"mode1", "mode2", "mode3", "mode4", "braking", "runup", "fill", "vibration"}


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
        # Four periods: it passes higher tops than where it starts and ends, yet does not peak.
        (5.0 + 4.0 * np.sin(2.0 * np.pi * 4.0 * np.linspace(0.0, 1.0, 101)), "ripples"),
        # A rise with a ripple on it too small to count.
        (np.linspace(0.0, 10.0, 101) + 0.05 * np.sin(2.0 * np.pi * 20.0 * np.linspace(0.0, 1.0, 101)), "rises"),
    ],
)
def test_a_trend_is_shown_by_its_shape_and_by_no_other(values, trend):
    run = _run(np.concatenate([[0.0, 10.0], values]))  # the run's range is [0, 10] whatever the shape
    checks = {
        name: shows(run, 0.02, 1.02, {"column": "turbine_torque_Nm", "trend": name})
        for name in ("rises", "falls", "holds", "peaks", "ripples")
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


def _quoting(en, fr, **figures):
    """A lesson whose first explanation says ``en`` and ``fr``, with ``figures``."""
    data = _lesson(text={"en": en, "fr": fr})
    return {**data, "figures": figures} if figures else data


SLIP = {"column": "slip", "at": 5.0, "scale": 100.0}


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (_quoting("{slip} %", "{slip} %"), "step 1: text in en quotes {slip}, which [figures] does not define"),
        (_quoting("x", "x", slip=SLIP), "lesson broken: no text quotes figure slip of [figures]"),
        (_quoting("{slip} %", "3,5 %", slip=SLIP), "step 1: text in fr and in English quote other figures ({slip})"),
        ({**_quoting("x", "x"), "intro": {"en": "at {speed} rpm"}}, "lesson broken: intro in en quotes {speed}"),
        (_quoting("{slip}", "{slip}", slip={"column": "slip"}), "figure slip: needs one of at, mean, max"),
        (_quoting("{slip}", "{slip}", slip={**SLIP, "mean": [1, 2]}), "figure slip: needs one of at, mean, max"),
        (_quoting("{slip}", "{slip}", slip={**SLIP, "rund": 1}), "and no other key (rund)"),
        (_quoting("{slip}", "{slip}", slip={**SLIP, "column": "slipp"}), "figure slip: at needs a schema column"),
        (_quoting("{slip}", "{slip}", slip={"column": "slip", "mean": [2, 1]}), "mean starts at 2 s, not before"),
        (_quoting("{slip}", "{slip}", slip={"column": "slip", "max": 1}), "max needs two times [start, end]"),
        (_quoting("{slip}", "{slip}", slip={**SLIP, "run": "half"}), "figure slip: run 'half' is none of [runs]"),
        (_quoting("{slip}", "{slip}", slip={**SLIP, "round": 0.5}), "round must be a whole number"),
        (_quoting("{slip}", "{slip}", slip={"summary": "slip"}), "summary must be one of peak_turbine_torque"),
        (_quoting("{slip}", "{slip}", slip={"parameter": "slip"}), "parameter 'slip' is no model parameter"),
        ({**_lesson(), "runs": {"hot": {"expects_warning": "melt"}}}, "run hot: expects_warning 'melt' is not"),
    ],
)
def test_a_figure_quoted_but_not_defined_defined_but_not_quoted_or_ill_defined_is_refused(data, message):
    with pytest.raises(LessonError, match="lesson broken") as error:
        parse_lesson("broken", data)
    assert message in str(error.value)


def test_figures_quote_the_prose_not_the_math_and_a_figure_the_run_lacks_is_refused_by_name():
    lesson = parse_lesson("quoting", _quoting("$M_{T1}$ = {slip} %", "$M_{T1}$ = {slip} %", slip=SLIP))
    assert figure_values(lesson)["slip"] == pytest.approx(100 * simulate("mode1")["slip"][500])
    outside = parse_lesson("outside", _quoting("{slip}", "{slip}", slip={**SLIP, "at": 9.0}))
    with pytest.raises(LessonError, match="lesson outside, figure slip: at 9 s is outside its run, 0 to 8 s"):
        figure_values(outside)
    never = parse_lesson("never", _quoting("{stop}", "{stop}", stop={"summary": "time_to_stop"}))
    with pytest.raises(LessonError, match="lesson never, figure stop: its run gives nan, not a number"):
        figure_values(never)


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


def _mean(run, column, start, end):
    time = np.asarray(run["time_s"])
    return float(np.mean(np.asarray(run[column])[(time > start - 1e-6) & (time < end + 1e-6)]))


def _prose(text):
    """``text`` without its math, where braces are LaTeX's."""
    return re.sub(r"\$\$.+?\$\$|\$[^$\n]+?\$", " ", text, flags=re.S)


def _all_texts(lesson):
    """Every text of ``lesson`` a page shows, with where it is."""
    texts = {"title": lesson.title, "intro": lesson.intro}
    for number, step in enumerate(lesson.steps, start=1):
        texts |= {f"step {number} {field}": getattr(step, field) for field in ("phase", "question", "text")}
        texts |= {f"step {number} choice {index}": choice for index, choice in enumerate(step.choices, start=1)}
    return texts


def test_the_figures_the_lessons_quote_are_their_runs():
    """Each figure recomputed here from ``simulate``, as the prose says it, in English and in French; not
    from the lessons' [figures]."""
    service, half = simulate("braking"), simulate("braking", fill=0.5)
    modes = {mode: simulate(mode) for mode in ("mode1", "mode2", "mode3", "mode4", "runup")}
    parameters = service.parameters
    fr = lambda figure: figure.replace(".", ",")  # noqa: E731
    brake = f"{parameters['brake_torque']:.1f}"
    fill, service_fill = f"{100 * half.parameters['fill']:.0f}", f"{100 * parameters['fill']:.0f}"
    speed, stall = f"{_at(service, 'turbine_speed_rpm', 0.9):.0f}", f"{service['turbine_torque_Nm'][-1]:.0f}"
    half_speed = f"{round(_at(half, 'turbine_speed_rpm', 0.9), -2):.0f}"
    half_stall = f"{half['turbine_torque_Nm'][-1]:.0f}"
    before, after = _at(service, "motor_speed_rpm", 0.99), service["motor_speed_rpm"][-1]
    inertia = f"{parameters['J2'] - parameters['J_flywheel']:.1f}"
    stop = f"{time_to_stop(service, service.events):.1f}"
    loss = f"{_mean(service, 'hydraulic_loss_W', 3.0, 6.0) / 1000:.0f}"
    load = {
        mode: f"{_mean(modes[mode], 'turbine_torque_Nm', *window):.1f}"
        for mode, window in {"mode1": (6.0, 8.0), "mode3": (6.0, 8.0), "mode4": (4.0, 7.0)}.items()
    }
    slip = {
        mode: f"{100 * _mean(modes[mode], 'slip', *window):.1f}"
        for mode, window in {"mode2": (3.25, 6.0), "runup": (3.0, 10.0)}.items()
    }
    runup_speed = f"{_mean(modes['runup'], 'turbine_speed_rpm', 3.0, 10.0):.0f}"
    synchronous = 60 * parameters["motor_frequency"] / parameters["motor_pole_pairs"]
    taught = {name: filled(name) for name in EXPECTED}
    fill_lesson, braking = taught["fill"], taught["braking"]
    quoted = [
        (fill_lesson.intro, f"sets the fill to {fill} %", f"règle le remplissage à {fill} %"),
        (fill_lesson.intro, f"service fill of {service_fill} %", f"remplissage de service de {service_fill} %"),
        (
            fill_lesson.intro,
            f"ran at {speed} rpm under the brake's {brake} N·m",
            f"à {speed} tr/min sous les {fr(brake)} N·m",
        ),
        (fill_lesson.intro, f"held {stall} N·m when blocked", f"bloquée, M_T se stabilisait à {stall} N·m"),
        (fill_lesson.intro, f"back to {service_fill} % and compare", f"remettez {service_fill} % et comparez"),
        (fill_lesson.steps[0].choices[0], f"near {half_speed} rpm", f"vers {half_speed} tr/min"),
        (
            fill_lesson.steps[0].choices[1],
            f"As at {service_fill} %, {speed} rpm",
            f"Comme à {service_fill} %, {speed} tr/min",
        ),
        (
            fill_lesson.steps[0].text,
            f"about {100 * _at(half, 'slip', 0.9):.0f} %",
            f"environ {100 * _at(half, 'slip', 0.9):.0f} %",
        ),
        (fill_lesson.steps[0].text, f"the same {brake} N·m", f"les mêmes {fr(brake)} N·m"),
        (fill_lesson.steps[0].text, f"near {half_speed} rpm", f"vers {half_speed} tr/min"),
        (
            fill_lesson.steps[1].question,
            f"At {service_fill} % it held {stall} N·m",
            f"À {service_fill} %, M_T se stabilisait à {stall} N·m",
        ),
        (fill_lesson.steps[1].choices[0], f"The same {stall} N·m", f"Les mêmes {stall} N·m"),
        (fill_lesson.steps[1].choices[1], f"about {half_stall} N·m", f"environ {half_stall} N·m"),
        (fill_lesson.steps[1].text, f"about {half_stall} N·m", f"environ {half_stall} N·m"),
        (braking.steps[0].text, f"= {inertia} kg·m²", f"= {fr(inertia)} kg·m²"),
        (braking.steps[0].text, f"in about {stop} s", f"en {fr(stop)} s environ"),
        (
            braking.steps[1].text,
            f"from {before:.0f} to {after:.0f} rpm, by {100 * (1 - after / before):.0f} %",
            f"de {before:.0f} à {after:.0f} tr/min, soit {100 * (1 - after / before):.0f} % de moins",
        ),
        (braking.steps[2].text, f"about {loss} kW", f"environ {loss} kW"),
        (taught["mode1"].steps[3].text, f"the brake's {load['mode1']} N·m", f"les {fr(load['mode1'])} N·m du frein"),
        (taught["mode2"].steps[2].text, f"about {slip['mode2']} % here", f"environ {fr(slip['mode2'])} % ici"),
        (taught["mode2"].steps[2].text, f"the brake's {brake} N·m", f"les {fr(brake)} N·m du frein"),
        (taught["mode3"].steps[4].text, f"the brake's {load['mode3']} N·m", f"les {fr(load['mode3'])} N·m du frein"),
        (taught["mode4"].steps[3].text, f"load, {load['mode4']} N·m", f"charge du frein, {fr(load['mode4'])} N·m"),
        (
            taught["runup"].steps[2].choices[0],
            f"synchronous {synchronous:.0f} rpm",
            f"moteur, {synchronous:.0f} tr/min",
        ),
        (taught["runup"].steps[2].choices[1], f"about {runup_speed} rpm", f"environ {runup_speed} tr/min"),
        (taught["runup"].steps[2].text, f"about {slip['runup']} %", f"environ {fr(slip['runup'])} %"),
    ]
    for texts, english, french in quoted:
        # As a page reads them: a line break in the file is a space.
        shown = {language: " ".join(texts[language].split()) for language in ("en", "fr")}
        assert english in shown["en"], (english, shown["en"])
        assert french in shown["fr"], (french, shown["fr"])


def test_no_placeholder_is_left_and_each_language_writes_its_decimal_mark():
    """In every text of every lesson, in every language of the catalogues; French with decimal commas."""
    for lesson in lessons():
        for where, texts in _all_texts(filled(lesson.name)).items():
            for language in LANGUAGES:
                prose = _prose(texts[language])
                assert not re.search(r"\{\w+\}", prose), (lesson.name, where, language, prose)
                other_mark = r"\d\.\d" if language == "fr" else r"\d,\d"
                assert not re.search(other_mark, prose), (lesson.name, where, language, prose)


def test_a_figure_is_rounded_as_its_file_says_in_the_languages_mark():
    assert [figure_text(1102.03, -2), figure_text(26.64, 1, ","), figure_text(0.2897, 1), figure_text(-0.01, 1)] == [
        "1100",
        "26,6",
        "0.3",
        "0.0",
    ]


def _setup_problems(mode, settings, setup):
    """What is wrong with ``setup`` of a lesson of ``mode`` set up with ``settings``, as the student sets it on
    the bench: an input out of its range or refused, or a warning other than the one it expects."""
    problems = [
        f"{key} = {value!r} is outside its input's range"
        for key, value in setup.settings.items()
        if key not in BY_KEY or not BY_KEY[key].accepts(value)
    ]
    if problems:
        return problems
    bench = BenchSession()
    bench.set_up(mode, **settings)
    bench.param.update(**setup.settings)
    warned = [warning.id for warning in bench.warnings]
    expected = [] if setup.expects_warning is None else [setup.expects_warning]
    return [bench.error] * bool(bench.error) + ([f"warns of {warned}, not {expected}"] if warned != expected else [])


@pytest.mark.parametrize("lesson", lessons(), ids=lambda lesson: lesson.name)
def test_no_setup_a_lesson_plays_or_asks_for_leaves_the_inputs_range_or_warns_unless_it_is_about_it(lesson):
    for run, setup in lesson.setups.items():
        assert _setup_problems(lesson.mode, lesson.settings, setup) == [], run


@pytest.mark.parametrize(
    ("run", "problem"),
    [
        ({"fill_percent": 82.0}, "warns of ['parameter.over_fill'], not []"),
        ({"fill_percent": 90.0}, "warns of ['parameter.over_fill', 'run.relay_tripped'], not []"),
        ({"fill_percent": 120.0}, "fill_percent = 120.0 is outside its input's range"),
        ({"fill_percent": 80.0, "expects_warning": "run.plug_melted"}, "warns of [], not ['run.plug_melted']"),
        ({"fill_percent": 82.0, "expects_warning": "parameter.over_fill"}, None),
    ],
)
def test_a_setup_that_leaves_the_range_or_warns_unasked_is_found(run, problem):
    lesson = parse_lesson("tried", {**_lesson(), "mode": "braking", "runs": {"tried": run}})
    expected = [] if problem is None else [problem]
    assert _setup_problems(lesson.mode, lesson.settings, lesson.setups["tried"]) == expected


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


def _ripple(run, column, start, end):
    """Half the swing of ``column`` over ``[start, end]`` [s] of ``run``."""
    time = np.asarray(run["time_s"])
    values = np.asarray(run[column])[(time > start - 1e-6) & (time < end + 1e-6)]
    return float(np.ptp(values)) / 2.0


def _rigid_line(frequency):
    """The vibration's 20 % ripple at ``frequency`` [Hz] on a rigid line, run from near its steady speed: the
    model refuses a rigid shaft under a steady start, so the line starts at one speed and settles."""
    line = {
        "duration": 6.0,
        "initial": {"motor": "on", "clutch": "engaged", "brake": "released"}
        | {f"{part}_speed_rpm": 1440.0 for part in ("motor", "pump", "turbine")},
        "parameters": {"coupling": "rigid", "motor_ripple": 0.2, "motor_ripple_frequency": frequency},
    }
    return _ripple(simulate(line, sample_interval=0.001), "turbine_speed_rpm", 4.0, 6.0)


def _quoted(text, before, after):
    """The number ``text`` writes between ``before`` and ``after`` (with either decimal mark)."""
    found = re.search(re.escape(before) + r"([\d.,]+)" + re.escape(after), " ".join(text.split()))
    assert found, (before, after, text)
    return float(found.group(1).replace(",", "."))


def test_the_vibration_lessons_ripples_are_its_runs_and_a_rigid_lines_and_its_answers_follow():
    """The coupling's ripples recomputed from runs of the vibration mode, the rigid shaft's from finely sampled
    runs of a rigid line (the lesson takes them from the linearised response, the plot's dashed curve: a few per
    cent off a run of a 20 % ripple), in English and in French; and each right answer is what those numbers say."""
    lesson = filled("vibration")
    # Sampled as the bench samples them, 8 samples a period or finer (app/bench/setups.py): the figures are what
    # the time plots show, within a per cent of the ripple between the samples.
    shown_every = {4.0: 0.01, 0.5: 0.01, 20.0: 0.005}
    runs = {
        frequency: simulate("vibration", motor_ripple_frequency=frequency, sample_interval=interval)
        for frequency, interval in shown_every.items()
    }
    motor = _ripple(runs[4.0], "motor_speed_rpm", 2.0, 4.0)
    flywheel = {frequency: _ripple(run, "turbine_speed_rpm", 2.0, 4.0) for frequency, run in runs.items()}
    rigid = {frequency: _rigid_line(frequency) for frequency in runs}
    step = lesson.steps
    quoted = [
        # text, (English around the number), (French around it), the run's value, decimals
        (step[0].text, ("by ±", " rpm. Joined"), ("de ±", " tr/min. Relié"), motor, 1),
        (step[1].text, ("", " rpm, against"), ("", " tr/min, contre"), flywheel[4.0], 1),
        (step[2].text, ("", " rpm through the coupling"), ("", " tr/min à travers le coupleur"), flywheel[0.5], 1),
        (step[3].text, ("", " rpm against"), ("", " tr/min contre"), flywheel[20.0], 2),
    ]
    for texts, english, french, value, digits in quoted:
        assert _quoted(texts["en"], *english) == round(value, digits), english
        assert _quoted(texts["fr"], *french) == round(value, digits), french
        assert f"{round(value, digits):.{digits}f}".replace(".", ",") in texts["fr"]
    quoted_rigid = [
        (step[0].text, ("one, by ±", " rpm."), ("bloc, de ±", " tr/min."), 4.0),
        (step[1].text, ("against ±", " rpm through"), ("contre ±", " tr/min à"), 4.0),
        (step[2].text, ("coupling, ±", " rpm through"), ("coupleur, ±", " tr/min à travers un"), 0.5),
        (step[3].text, ("against ±", " rpm:"), ("contre ±", " tr/min :"), 20.0),
    ]
    for texts, english, french, frequency in quoted_rigid:
        shown = _quoted(texts["en"], *english)
        assert shown == pytest.approx(rigid[frequency], rel=0.04, abs=0.01), english
        assert _quoted(texts["fr"], *french) == shown, french
    # Step 1: the motor ripples by several rpm; 2: the flywheel less than through a rigid shaft, and than the motor;
    # 3: slow, about as much as a rigid shaft; 4: fast, a small fraction of it.
    assert motor > 3.0 and step[0].choices[step[0].answer]["en"].startswith("Ripple")
    assert flywheel[4.0] < 0.6 * rigid[4.0] and flywheel[4.0] < motor / 2.0
    assert step[1].choices[step[1].answer]["en"] == "Less than through a rigid shaft"
    assert (
        flywheel[0.5] == pytest.approx(rigid[0.5], rel=0.1)
        and step[2].choices[step[2].answer]["en"] == "About the same"
    )
    assert flywheel[20.0] < 0.1 * rigid[20.0] and step[3].choices[step[3].answer]["en"].startswith("A small fraction")
