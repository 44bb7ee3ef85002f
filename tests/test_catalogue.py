"""The catalogues of words: complete and no larger than what is used, checked when a file is added, and a
language added by one file that the whole dashboard then speaks, its messages included."""

import ast
import html
import json
import pickle
import re
import string
import time
from pathlib import Path

import panel as pn
import pytest
from bokeh.models import Axis, ColumnDataSource, Title

from app import i18n
from app.bench.state import BenchSession
from app.bench.view import BenchCanvas
from app.dashboard import URL_FIELDS, Dashboard
from app.i18n import CatalogueError, Word, add_catalogue, catalogue, fields, is_english_only, remove_catalogue, render
from app.inputs import BY_KEY, INPUTS
from app.lessons.files import lessons
from app.lessons.state import filled, to_html
from app.modes import MODES
from model import ModelInputError, simulate
from model.characteristic import CHOICES as CHARACTERISTICS
from model.compare import COMPARED
from model.messages import ENGLISH_ONLY, TEMPLATES, Message, message
from model.parameters import parameter_names
from model.scenario import ACTIONS
from model.schema import COLUMN_NAMES
from model.summary import SUMMARIES
from tests.conftest import page_loaded

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "assets" / "synthetic-braking.csv"
PSEUDO = "xx"
OPEN, CLOSE = "⟦", "⟧"
SECTIONS = {key.split(".", 1)[0] for key in catalogue("en")} - {"name"}


def _constants(folder, skip=None):
    """Every string constant in the Python files of ``folder``, f-strings' fixed parts included, but those of
    the dictionary ``skip`` (a node the caller names by the variable it is assigned to)."""
    found = set()
    for path in sorted(folder.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        skipped = {
            id(node.value)
            for node in ast.walk(tree)
            if isinstance(node, ast.Assign)
            and any(isinstance(target, ast.Name) and target.id == skip for target in node.targets)
        }
        stack = [tree]
        while stack:
            node = stack.pop()
            if id(node) in skipped:
                continue
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                found.add(node.value)
            stack.extend(ast.iter_child_nodes(node))
    return found


def _keys_named_in(constants):
    """The constants that name a catalogue key: ``section.rest``, the section one of the catalogues'."""
    return {
        text
        for text in constants
        if re.fullmatch(r"[a-z]+(\.\w+)+", text)
        and text.split(".")[0] in SECTIONS
        and not re.search(r"\.(csv|js|png|svg|toml)$", text)  # a file's name
    }


def _derived_keys():
    """The keys the app builds from its inputs rather than writes out: labels, translated units, choices, the
    parameters' short names."""
    keys = {"name"} | {spec.label.key for spec in INPUTS}
    keys |= {spec.unit.key for spec in INPUTS if isinstance(spec.unit, Word)}
    keys |= {label.key for spec in INPUTS for label in (spec.choices or {}).values() if isinstance(label, Word)}
    keys |= {spec.inactive_reason.key for spec in INPUTS if spec.inactive_reason is not None}
    keys |= {f"columns.{channel}" for channel in COMPARED}
    keys |= {f"event.{action}" for action in ACTIONS} | {f"scenario_titles.{mode}" for mode in MODES}
    keys |= {spec.short.key for spec in INPUTS if spec.parameter is not None}
    return keys


def _page_keys():
    """The keys of the sections the page's script says (``view.PAGE_SECTIONS``), which no Python names: that
    the page shows none of them missing is tests/ui/test_language.py's to check, in a browser."""
    return {key for key in catalogue("en") if key.split(".", 1)[0] in {"page", "figures", "schematic"}}


APP_KEYS = _keys_named_in(_constants(ROOT / "app")) | _derived_keys()
MODEL_KEYS = _keys_named_in(_constants(ROOT / "model", skip="TEMPLATES"))


# --- what the catalogues hold -------------------------------------------------------------------------------


def test_the_languages_are_the_catalogue_files_english_first():
    files = sorted(path.stem for path in i18n.FOLDER.glob("*.toml"))
    assert list(i18n.LANGUAGES) == ["en", *(language for language in files if language != "en")]
    assert {"en", "fr"} <= set(i18n.LANGUAGES)
    assert dict(BY_KEY["language"].options("fr")) == {"English": "en", "Français": "fr"}


def test_every_message_of_the_model_has_its_template_in_every_catalogue_with_the_same_fields():
    english_only = {key for key in TEMPLATES if is_english_only(key)}
    # The line between what a dashboard user meets and what only a file, the command line or the API meets.
    assert ENGLISH_ONLY == ("scenario", "table", "cli", "api")
    assert {key.split(".")[0] for key in english_only} == set(ENGLISH_ONLY)
    assert {"run.relay_tripped", "run.plug_melted", "parameter.out_of_range", "recording.nul_bytes"}.isdisjoint(
        english_only
    )
    for language in i18n.LANGUAGES:
        words = catalogue(language)
        for key, english in TEMPLATES.items():
            if key in english_only and language != "en":
                assert key not in words, f"{language}: {key} is shown in English only"
                continue
            assert fields(words[key]) == fields(english), f"{language}: {key}"


def test_every_key_the_app_or_the_model_uses_is_in_every_catalogue():
    assert {"lesson.begin", "measured.in_file", "inputs.fill_percent.label", "inputs.mode.choices.braking"} <= APP_KEYS
    assert {"run.relay_tripped", "run.part_motor", "fit.at_lower_bound", "recording.kind_speed"} <= MODEL_KEYS
    for language in i18n.LANGUAGES:
        words = catalogue(language)
        missing = {key for key in APP_KEYS | MODEL_KEYS if key not in words and not is_english_only(key)}
        assert missing == set(), language


def test_no_catalogue_has_a_key_nobody_uses():
    unused = set(catalogue("en")) - APP_KEYS - MODEL_KEYS - _page_keys()
    assert unused == set()
    for language in i18n.LANGUAGES:
        assert set(catalogue(language)) <= set(catalogue("en")), language


def test_english_is_written_once_the_models_in_the_model():
    english = i18n.read_catalogue(i18n.FOLDER / "en.toml")
    assert english.keys().isdisjoint(TEMPLATES)
    assert catalogue("en").items() >= TEMPLATES.items()


@pytest.mark.parametrize(
    ("change", "named"),
    [
        (lambda words: words.pop("lesson.begin"), "missing: lesson.begin"),
        (lambda words: words.update({"lesson.step": "Étape {step}"}), "lesson.step has the fields ['step']"),
        (lambda words: words.update({"lesson.extra": "x"}), "lesson.extra"),
        (lambda words: words.update({"api.not_live": "{name}"}), "api.not_live"),
    ],
)
def test_a_catalogue_that_lacks_a_key_has_another_or_other_fields_is_refused_by_name(tmp_path, change, named):
    words = dict(catalogue("fr"))
    change(words)
    path = tmp_path / "yy.toml"
    path.write_text(_toml(words), encoding="utf-8")
    with pytest.raises(CatalogueError, match=re.escape(named)):
        add_catalogue(path)
    assert "yy" not in i18n.LANGUAGES


# --- messages ------------------------------------------------------------------------------------------------


def test_a_message_is_its_english_and_keeps_its_id_and_values_across_a_pickle():
    inner = message("recording.nul_bytes")
    outer = message("recording.at_row", row=3, problem=inner)
    copy = pickle.loads(pickle.dumps(outer))
    assert copy == str(outer) == "row 3: the file is binary or undecodable (it holds NUL bytes), not a CSV text"
    assert (copy.id, copy.values["row"], copy.values["problem"].id) == ("recording.at_row", 3, "recording.nul_bytes")
    assert render(copy, "fr").startswith("ligne 3 : le fichier est binaire")


def test_an_error_of_the_model_carries_its_message_and_only_a_message():
    with pytest.raises(ModelInputError) as caught:
        simulate("braking", fill=1.5)
    assert isinstance(str(caught.value), Message) and caught.value.message.id == "parameter.out_of_range"
    with pytest.raises(TypeError, match="takes a model.messages.Message"):
        ModelInputError("an English text with no id")
    with pytest.raises(TypeError, match="only a Message"):
        render("an English text with no id", "fr")


def test_a_message_shown_in_english_only_stays_english_in_every_language():
    text = message("api.set_needs_values")
    assert render(text, "fr") == str(text)


# --- a language added by one file -------------------------------------------------------------------------


def _wrapped(template):
    """``template`` with each of its runs of text between ``⟦`` and ``⟧``, its fields left outside."""
    pieces = []
    for literal, name, spec, conversion in string.Formatter().parse(template):
        if literal:
            pieces.append(OPEN + literal.replace("{", "{{").replace("}", "}}") + CLOSE)
        if name is not None:
            pieces.append("{" + name + (f"!{conversion}" if conversion else "") + (f":{spec}" if spec else "") + "}")
    return "".join(pieces)


def _toml(words):
    """``{dotted key: text}`` as a TOML file of dotted keys."""
    return "".join(
        ".".join(json.dumps(part) for part in key.split(".")) + " = " + json.dumps(text, ensure_ascii=False) + "\n"
        for key, text in words.items()
    )


@pytest.fixture
def pseudo(tmp_path):
    """A language made of the English catalogue, every text wrapped in ⟦...⟧, added as one file."""
    words = {key: _wrapped(text) for key, text in catalogue("en").items() if not is_english_only(key)}
    path = tmp_path / f"{PSEUDO}.toml"
    path.write_text(_toml(words), encoding="utf-8")
    assert add_catalogue(path) == PSEUDO
    yield PSEUDO
    remove_catalogue(PSEUDO)


def _plain(text):
    """``text`` as a person reads it: its HTML tags gone, its entities resolved."""
    return html.unescape(re.sub(r"<[^>]*>", " ", text))


def _unwrapped_words(text, allowed=()):
    """The words of ``text`` that no ⟦...⟧ holds and that are neither identifiers nor units nor ``allowed``
    whole texts (a lesson's, a file's, another language's own name)."""
    text = _plain(text)
    for whole in sorted({_plain(whole) for whole in allowed}, key=len, reverse=True):
        text = text.replace(whole, " ")
    while re.search(f"{OPEN}[^{OPEN}{CLOSE}]*{CLOSE}", text):
        text = re.sub(f"{OPEN}[^{OPEN}{CLOSE}]*{CLOSE}", " ", text)
    return [token for token in re.findall(r"[^\W\d]\w*", text) if token not in NOT_WORDS]


NOT_WORDS = (
    set(parameter_names())
    | set(COLUMN_NAMES)
    | {spec.key for spec in INPUTS}
    | {spec.link_key for spec in INPUTS}
    | set(BY_KEY["mode"].choices)
    | set(CHARACTERISTICS)
    | {summary.key for summary in SUMMARIES}
    | {"kg", "m", "m²", "N", "s", "Hz", "kN", "rad"}  # the inputs' units: kg·m², N·m, m, s, Hz, kN·m/rad
)
"""What is no word of a language: identifiers of parameters, inputs, columns, modes and tables, and units."""


def _texts_of(viewable, found):
    """Every text a person reads in ``viewable``'s Panel tree, as (where, text); the bench's own component
    (the page script's words, checked by the browser tests) left out."""
    if isinstance(viewable, BenchCanvas):
        return found
    if isinstance(viewable, pn.viewable.Viewer):
        return _texts_of(viewable.__panel__(), found)
    name = type(viewable).__name__
    if isinstance(viewable, pn.layout.Card):
        found.append((name, viewable.title))
    if isinstance(viewable, pn.widgets.Widget):
        found += [(name, text) for text in (viewable.label, viewable.param.values().get("description")) if text]
        options = viewable.param.values().get("options")
        found += [(name, str(option)) for option in (options.keys() if isinstance(options, dict) else options or ())]
    if isinstance(viewable, pn.pane.DataFrame) and viewable.object is not None:
        found += [(name, str(text)) for text in (*viewable.object.columns, *viewable.object.index)]
    elif isinstance(viewable, pn.pane.Bokeh):
        for model in viewable.object.references():
            if isinstance(model, Title | Axis):
                found.append((name, getattr(model, "text", None) or getattr(model, "axis_label", None) or ""))
            if isinstance(model, ColumnDataSource):
                found += [(name, str(label)) for label in model.data.get("label", [])]
    elif isinstance(viewable, pn.pane.PaneBase) and isinstance(viewable.object, str):
        found.append((name, viewable.object))
    for child in getattr(viewable, "objects", []):
        _texts_of(child, found)
    return found


def _finish(session, timeout=30.0):
    deadline = time.monotonic() + timeout
    while session.poll():
        assert time.monotonic() < deadline, "the worker did not finish"
        time.sleep(0.02)


def _lesson_texts():
    """Every text of every lesson in English, its figures filled in, as Markdown and as HTML (``to_html``)."""
    texts = set()
    for lesson in map(filled, (lesson.name for lesson in lessons())):
        texts |= {lesson.title["en"], lesson.intro["en"]}
        for step in lesson.steps:
            texts |= {step.phase["en"], step.question["en"], step.text["en"], *(c["en"] for c in step.choices)}
    return texts | {to_html(text) for text in texts} | {i18n.word("name", language) for language in ("en", "fr")}


def _report_stop(bench):
    """What the browser does with a cue: play, and pause at its stop."""
    cue = bench.cue
    if cue["restart"]:
        bench.reset()
    bench.play(0.0 if cue["restart"] else bench.time)
    bench.pause(cue["until"])


def test_a_language_added_by_one_file_is_offered_and_the_whole_dashboard_speaks_it(pseudo):
    assert pseudo in i18n.LANGUAGES
    assert BY_KEY["language"].options("en")[f"{OPEN}English{CLOSE}"] == pseudo
    dashboard = Dashboard(state=BenchSession.from_link({"language": pseudo, "fill_percent": "abc"}, names=URL_FIELDS))
    bench, lesson = dashboard.state, dashboard.lesson
    assert bench.language == pseudo
    assert "fill" in dashboard.error.object and not _unwrapped_words(dashboard.error.object, {"'abc'"}), "the link"
    dashboard.open_measured.value = True
    dashboard.open_families.value = True
    page_loaded(dashboard)
    families = dashboard.families
    families.pin()
    families.start_sweep("fill_percent", 50.0, 90.0, 2)
    _finish(families)
    dashboard.measured.load(SAMPLE.name, SAMPLE.read_bytes())
    _finish(dashboard.measured)
    bench.lesson = "mode1"
    page_loaded(dashboard)
    lesson.begin()
    _report_stop(bench)
    lesson.answer(0)
    lesson.go_on()
    _report_stop(bench)
    assert lesson.stage == "explained"
    header = SAMPLE.read_text(encoding="utf-8").splitlines()[0].split(";")
    # The file's own words: its name, its columns' headers, its units as pint names them.
    units = {str(note.values["unit"]) for note in dashboard.measured.recording.conversions if "unit" in note.values}
    allowed = _lesson_texts() | {SAMPLE.name, "family-of-runs.csv", *(f"'{cell}'" for cell in header), *units}
    texts = _texts_of(dashboard, [])
    assert len(texts) > 80
    assert [(where, text) for where, text in texts if _unwrapped_words(text, allowed)] == []


def test_a_language_added_by_one_file_words_every_message(pseudo):
    bench = BenchSession(language=pseudo)
    dashboard = Dashboard(state=bench)
    bench.fill_percent = 150.0
    assert dashboard.error.visible and not _unwrapped_words(dashboard.error.object)
    assert OPEN + "Oil fill" + CLOSE in dashboard.error.object
    bench.fill_percent = 90.0
    assert dashboard.warning.visible and not _unwrapped_words(dashboard.warning.object)
    warnings = [
        *simulate("braking", duration=180.0, relay_class="10").warnings,
        *simulate("braking", duration=180.0, relay_class="off").warnings,
    ]
    assert {warning.id for warning in warnings} >= {"run.relay_tripped", "run.plug_melted"}
    dashboard.open_measured.value = True
    page_loaded(dashboard)
    dashboard.measured.load("photo.png", b"\x89PNG\r\n\x1a\n\x00\x00")
    _finish(dashboard.measured)
    shown = [render(warning, pseudo) for warning in warnings] + [dashboard.measured_panel.error.object]
    assert [text for text in shown if _unwrapped_words(text, {"photo.png"})] == []
    assert OPEN + "the file is binary or undecodable" in dashboard.measured_panel.error.object


def test_a_recording_of_the_run_is_told_in_the_language_naming_its_recorder(pseudo):
    dashboard = Dashboard(state=BenchSession(language=pseudo))
    dashboard.open_measured.value = True
    page_loaded(dashboard)
    measured, panel = dashboard.measured, dashboard.measured_panel
    measured.record("bench", 3)
    _finish(measured)
    texts = _texts_of(panel, [])
    assert ("Card", f"{OPEN}Measured data: simulated with the recorder {CLOSE}'bench'{OPEN}, seed {CLOSE}3") in texts
    assert any("'bench'" in text and "not a measurement" in text for where, text in texts if where == "Str")
    measured.record("bench", -1)
    texts.append(("Alert", panel.error.object))
    assert [(where, text) for where, text in texts if _unwrapped_words(text, {"'bench'"})] == []


def test_a_lesson_speaks_english_where_its_file_has_not_the_language(pseudo):
    lesson = lessons()[0]
    assert lesson.title[pseudo] == lesson.title["en"] and lesson.title["fr"] != lesson.title["en"]
    assert lesson.steps[0].choices[0][pseudo] == lesson.steps[0].choices[0]["en"]
    assert BY_KEY["lesson"].options(pseudo)[lesson.title["en"]] == lesson.name


def test_the_pseudo_language_is_gone_once_removed(pseudo):
    remove_catalogue(pseudo)
    assert pseudo not in i18n.LANGUAGES
    with pytest.raises(ValueError, match="not a language of the catalogues"):
        BenchSession(language=pseudo)


def test_a_parameters_short_name_is_its_link_key_in_english():
    """So that a run's label and the fit's results read in English as before: ``fill 60 %``, ``Phi = 0.3``."""
    parameters = [spec for spec in INPUTS if spec.parameter is not None]
    assert [spec.short["en"] for spec in parameters] == [spec.link_key for spec in parameters]
    assert BY_KEY["Phi"].short["fr"] == "Φ" and BY_KEY["fill_percent"].short["fr"] == "remplissage"
