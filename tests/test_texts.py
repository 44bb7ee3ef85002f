"""What the page's script, figures and schematic say is in the catalogues by key, in every language; and the
messages are told in French piece by piece, from their ids.  The catalogues' own completeness is
tests/test_catalogue.py's; that the page shows no word outside them, tests/ui/test_language.py's."""

import json
import string
import xml.etree.ElementTree as ElementTree

import pytest

from app import asset
from app.bench.plots import WORD_TAG, figures_spec
from app.bench.state import BenchSession
from app.bench.view import PAGE_SECTIONS, TABLES, page_words
from app.dashboard import URL_FIELDS
from app.i18n import LANGUAGES, render, word
from app.modes import MODES
from model import ModelInputError, Simulator, simulate
from model.scenario import BUILTIN_NAMES


def _tags(node):
    if isinstance(node, dict):
        yield from (tag for tag in node.get("attributes", {}).get("tags", []) if isinstance(tag, str))
        for value in node.values():
            yield from _tags(value)
    elif isinstance(node, list):
        for value in node:
            yield from _tags(value)


def test_every_figure_word_and_schematic_label_is_a_key_of_every_language():
    figure_keys = {tag.removeprefix(WORD_TAG) for tag in _tags(json.loads(figures_spec())) if tag.startswith(WORD_TAG)}
    assert {"figures.speeds", "figures.time_axis", "figures.turbine_meter", "figures.energy_in"} <= figure_keys
    svg = ElementTree.fromstring(asset("bench.svg").read_text(encoding="utf-8"))
    schematic_keys = {node.get("data-word") for node in svg.iter() if node.get("data-word")}
    assert {"schematic.motor", "schematic.brake", "schematic.turbine"} <= schematic_keys
    for language in LANGUAGES:
        assert (figure_keys | schematic_keys) - page_words(language).keys() == set(), language


def test_the_pages_words_are_what_its_script_can_fill_in_every_language():
    """The script fills plain ``{name}`` fields only: no format spec, no conversion."""
    for language in LANGUAGES:
        words = page_words(language)
        assert {key.split(".", 1)[0] for key in words} == {*PAGE_SECTIONS, "dashboard", "format"}
        for key, template in words.items():
            for _, name, spec, conversion in string.Formatter().parse(template):
                assert name is None or (name.isidentifier() and not spec and not conversion), (language, key)
        assert {f"page.actions.{action}" for action in TABLES.actions} <= words.keys()
        assert {f"scenario_titles.{mode}" for mode in MODES} <= words.keys()


def test_every_event_the_model_logs_has_its_words_in_every_language():
    logged = {event["label"].id for name in BUILTIN_NAMES for event in simulate(name).events}
    assert {"event.motor_on", "event.clutch_locked", "event.turbine_held"} <= logged
    for language in LANGUAGES:
        assert logged - page_words(language).keys() == set()
    simulator = Simulator("braking")
    simulator.advance(0.5)
    simulator.apply("set", brake_torque=10.0)
    [label] = [event["label"] for event in simulator.events if event["action"] == "set"]
    assert (label, render(label, "fr")) == ("set brake_torque = 10", "réglage brake_torque = 10")


@pytest.fixture
def session():
    return BenchSession(mode="braking")


def test_a_rejected_input_is_told_in_french_with_the_inputs_french_label(session):
    session.fill_percent = 150.0
    # In the French decimal mark, and an interval's ends apart by a semicolon.
    assert render(session.error, "fr") == "Remplissage d'huile = 150,0 est hors de sa plage valide [0 ; 100] %"
    session.playback = 20.0
    assert (
        render(session.error, "fr") == "Vitesse de lecture = 20,0 est hors de sa plage valide [0,1 ; 10] × temps réel"
    )
    session.act("motor_off", 6.0)
    assert render(session.error, "fr") == (
        "l'essai est terminé : appuyez sur Lecture pour le rejouer, ou sur Remise à zéro"
    )


def test_a_link_is_told_in_french_piece_by_piece():
    session = BenchSession.from_link({"fill_percent": "abc", "mode": "x", "J2": "0.1"}, names=URL_FIELDS)
    assert render(session.error, "fr") == (
        "Le lien contient des valeurs inutilisables : fill = 'abc' n'est pas un nombre ; mode = 'x' n'est pas l'un "
        f"de {', '.join(MODES)} ; J_flywheel = 0,25 kg m^2 doit être inférieur à J2 = 0,1 kg m^2 (J2 comprend le "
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
    [("10", "le relais thermique du moteur (classe 10"), ("off", "le bouchon fusible a fondu à t = ")],
)
def test_a_long_braking_warns_in_french_of_the_relay_or_the_plug(relay_class, french):
    braking = simulate("braking", duration=180.0, relay_class=relay_class)
    warnings = [render(text, "fr") for text in braking.warnings]
    assert any(text.startswith(french) for text in warnings), braking.warnings
    assert [render(text, "en") for text in braking.warnings] == braking.warnings


def test_a_french_message_writes_its_numbers_with_a_decimal_comma_and_its_texts_as_they_are():
    melted = word("run.plug_melted", "fr", time_s=12.345, oil_C=140.0)
    assert melted.startswith("le bouchon fusible a fondu à t = 12,35 s (huile à 140 °C)")
    # A number's repr too; a text, quoted as typed, keeps its point.
    assert word("input.out_of_range", "fr", input="J2", value=0.25, range="[0,3 ; 2] kg·m²").startswith("J2 = 0,25 ")
    assert word("link.not_a_number", "fr", key="J2", text="0.2x") == "J2 = '0.2x' n'est pas un nombre"
    assert word("run.plug_melted", "en", time_s=12.345, oil_C=140.0).startswith(
        "the fusible plug melted at t = 12.35 s"
    )
