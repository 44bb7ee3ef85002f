"""Every word a user reads has its French: the inputs, the dashboard's words, the page's script, the figures,
the schematic, the run's events and the scenarios' titles; and the messages are translated, not mangled."""

import json
import re
from pathlib import Path

import pytest

from app import asset
from app.bench.plots import figures_spec
from app.bench.view import TABLES
from app.inputs import INPUTS, LABELS
from app.texts import BROWSER_WORDS, LANGUAGES, WORDS, translate_message
from model import simulate
from model.scenario import ACTIONS, BUILTIN_NAMES, load_scenario
from model.simulator import _EVENT_LABELS

SCRIPT = "\n".join(
    path.read_text(encoding="utf-8")
    for path in sorted((Path(__file__).resolve().parents[1] / "app" / "bench" / "js").glob("*.js"))
)
FRENCH = BROWSER_WORDS["fr"]
STRING = r'"((?:[^"\\]|\\.)*)"'


def _said_in_script():
    """The English the page's script shows: what it passes to say() and its tables of labels."""
    said = set()
    for match in re.finditer(rf"say\(\s*({STRING}(?:\s*\+\s*{STRING})*)", SCRIPT):
        said.add("".join(re.findall(STRING, match.group(1))))
    # The tables the server sends, and the words of the axes that carry a unit.
    said.update(TABLES.actions.values(), TABLES.statuses.values(), TABLES.units.values())
    said.update({"speed", "torque"})
    said.update(re.findall(rf"\[{STRING}, \"\w*\", on\.\w+\]", SCRIPT))  # the buttons of the bar
    return said - {"rad/s", "N·m", "daN·m"}


def _figure_words():
    """Every title, axis label and legend label of the figures, in English."""
    words = set()

    def walk(node):
        if isinstance(node, dict):
            attributes = node.get("attributes", {})
            if node.get("name") == "Title" and attributes.get("text"):
                words.add(attributes["text"])
            if attributes.get("axis_label"):
                words.add(attributes["axis_label"])
            if node.get("name") == "LegendItem":
                words.add(attributes["label"]["value"])
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)

    walk(json.loads(figures_spec()))
    return words - {"c2 [m/s]", "speed [rpm]", "torque [N·m]", "speed", "torque"}


def test_the_page_script_says_nothing_without_its_french():
    said = _said_in_script()
    assert {
        "Play",
        "Energy plot",
        "Power now: motor {motor} → clutch loss {clutch} → pump to oil {pump} → "
        "hydraulic loss {loss} → turbine {turbine} → brake {brake}, flywheel {flywheel} · coupling efficiency "
        "{efficiency}",
        "Ready",
        "Brake lock",
        "rpm",
    } <= said
    assert said - FRENCH.keys() == set()


def test_every_figure_label_and_schematic_word_has_its_french():
    figure = _figure_words()
    assert {"Speeds", "time [s]", "M_T (meter 7)", "fusible plug", "brake work"} <= figure
    assert figure - FRENCH.keys() == set()
    schematic = asset("bench.svg").read_text(encoding="utf-8")
    words = {text for text in re.findall(r"<text(?![^>]*class=\"number\")(?![^>]*id=)[^>]*>([^<]+)</text>", schematic)}
    assert words - FRENCH.keys() <= {"n", "M_P", "M_T"}


def test_every_event_the_model_logs_and_every_scenario_title_has_its_french():
    labels = {action.replace("_", " ") for action in ACTIONS if action != "set"} | {"set"}
    labels |= {label for pair in _EVENT_LABELS.values() for label in pair}
    labels |= {"fusible plug melted", "coupling drained", "relay tripped", "motor on refused: relay tripped"}
    labels |= {load_scenario(name).title for name in BUILTIN_NAMES} | {"Manual bench"}
    assert labels - FRENCH.keys() == set()
    logged = {event["label"] for name in BUILTIN_NAMES for event in simulate(name).events}
    assert logged <= labels


def test_every_input_and_dashboard_word_is_in_every_language():
    for spec in INPUTS:
        assert set(spec.label) == set(LANGUAGES), spec.key
        for labels in (spec.choices or {}).values():
            assert set(labels) == set(LANGUAGES), spec.key
    for key, texts in WORDS.items():
        assert set(texts) == set(LANGUAGES), key
        fields = {language: set(re.findall(r"\{(\w+)\}", text)) for language, text in texts.items()}
        assert fields["fr"] == fields["en"], key


@pytest.mark.parametrize(
    ("english", "french"),
    [
        (
            "Oil fill = 150.0 is outside its valid range [0, 100] %; the run has finished: press Play to run it again, "
            "or Reset",
            "Remplissage d'huile = 150.0 est hors de sa plage valide [0, 100] %; l'essai est terminé : appuyez sur "
            "Lecture pour le rejouer, ou sur Remise à zéro",
        ),
        (
            "The link holds values that could not be used: fill = 'abc' is not a number; mode = 'x' is not one of mode1",
            "Le lien contient des valeurs inutilisables : fill = 'abc' n'est pas un nombre; mode = 'x' n'est pas l'un de "
            "mode1",
        ),
        (
            "fill cannot be set after the fusible plug has melted; start a new run",
            "le remplissage ne peut plus changer une fois le bouchon fusible fondu ; lancez un nouvel essai",
        ),
        ("a message nobody translated", "a message nobody translated"),
    ],
)
def test_a_message_is_translated_piece_by_piece_and_an_unknown_one_stays_whole(english, french):
    assert translate_message(english, "fr", LABELS["fr"]) == french
    assert translate_message(english, "en", LABELS["en"]) == english


@pytest.mark.parametrize(
    ("relay_class", "french"),
    [("10", "le relais de surcharge du moteur (classe 10"), ("off", "le bouchon fusible a fondu à t = ")],
)
def test_a_long_braking_warns_in_french_of_the_relay_or_the_plug(relay_class, french):
    braking = simulate("braking", duration=180.0, relay_class=relay_class)
    warnings = [translate_message(text, "fr") for text in braking.warnings]
    assert any(text.startswith(french) for text in warnings), braking.warnings
