"""Every word the page's script, figures and schematic show, the run's events and the scenarios' titles have
their French (``texts.BROWSER_WORDS``); and the messages are told in French piece by piece, from their ids.
The catalogues' own completeness is tests/test_catalogue.py's."""

import json
import re
from pathlib import Path

import pytest

from app import asset
from app.bench.plots import figures_spec
from app.bench.state import BenchSession
from app.bench.view import TABLES
from app.dashboard import URL_FIELDS
from app.i18n import render
from app.modes import MODES
from app.texts import BROWSER_WORDS
from model import ModelInputError, Simulator, simulate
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


@pytest.fixture
def session():
    return BenchSession(mode="braking")


def test_a_rejected_input_is_told_in_french_with_the_inputs_french_label(session):
    session.fill_percent = 150.0
    assert render(session.error, "fr") == "Remplissage d'huile = 150.0 est hors de sa plage valide [0, 100] %"
    session.playback = 20.0
    assert render(session.error, "fr") == "Vitesse de lecture = 20.0 est hors de sa plage valide [0.1, 10] × temps réel"
    session.act("motor_off", 6.0)
    assert render(session.error, "fr") == (
        "l'essai est terminé : appuyez sur Lecture pour le rejouer, ou sur Remise à zéro"
    )


def test_a_link_is_told_in_french_piece_by_piece():
    session = BenchSession.from_link({"fill_percent": "abc", "mode": "x", "J2": "0.1"}, names=URL_FIELDS)
    assert render(session.error, "fr") == (
        "Le lien contient des valeurs inutilisables : fill = 'abc' n'est pas un nombre ; mode = 'x' n'est pas l'un "
        f"de {', '.join(MODES)} ; J_flywheel = 0.25 kg m^2 doit être inférieur à J2 = 0.1 kg m^2 (J2 comprend le "
        "volant et la roue de turbine)"
    )
    assert render(session.error, "en") == session.error


def test_a_fill_after_the_plug_melted_is_refused_in_french():
    with pytest.raises(ModelInputError) as refused:
        simulator = Simulator("braking", relay_class="off")
        simulator.advance(180.0)
        simulator.apply("set", fill=0.5)
    assert render(refused.value.message, "fr") == (
        "le remplissage ne peut plus changer une fois le bouchon fusible fondu ; lancez un nouvel essai"
    )


@pytest.mark.parametrize(
    ("relay_class", "french"),
    [("10", "le relais de surcharge du moteur (classe 10"), ("off", "le bouchon fusible a fondu à t = ")],
)
def test_a_long_braking_warns_in_french_of_the_relay_or_the_plug(relay_class, french):
    braking = simulate("braking", duration=180.0, relay_class=relay_class)
    warnings = [render(text, "fr") for text in braking.warnings]
    assert any(text.startswith(french) for text in warnings), braking.warnings
    assert [render(text, "en") for text in braking.warnings] == braking.warnings
