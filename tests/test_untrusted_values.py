"""No value from a user, an upload or a link is evaluated or opened as a path.

An audit hook (PEP 578) sees every ``open``, ``compile`` and ``exec`` in the process, whoever makes it.
"""

import sys

import pytest

from app.bench.state import BenchSession
from app.measured.state import parse_mapping
from model import ModelInputError
from model.importer import import_csv

HOSTILE = ("__import__('os').system('true')", "/etc/passwd", "../../assets/bench.svg", "{{7*7}}", "${HOME}")
SEEN = []


def _audit(event, args):
    if SEEN and event in ("open", "compile", "exec", "os.system", "subprocess.Popen"):
        SEEN[0].append((event, repr(args)))


sys.addaudithook(_audit)  # a hook cannot be removed; it records only inside ``watching``


def watching(action):
    """What ``action()`` opened, compiled and executed: ``[(event, repr(args))]``."""
    SEEN.append([])
    try:
        action()
    finally:
        events = SEEN.pop()
    return events


def hostile_upload(text):
    rows = "\n".join(f"{t},{text},1386" for t in range(5))
    return f"Time [s],{text},Turbine speed [rpm]\n{rows}\n".encode()


def read(data, mapping=""):
    try:
        import_csv(data, parse_mapping(mapping), name=HOSTILE[1])
    except ModelInputError:
        pass


@pytest.mark.parametrize("text", HOSTILE)
def test_an_upload_and_its_mapping_open_and_evaluate_nothing(text):
    read(hostile_upload("1"), "Time [s]=time_s")  # the importer's own first-use imports are not the upload's
    events = watching(
        lambda: (
            read(hostile_upload(text)),
            read(hostile_upload(text), f"{text}=turbine_speed_rpm"),
            read(hostile_upload(text), f"Time [s]={text}"),
        )
    )
    assert events == []


@pytest.mark.parametrize("text", HOSTILE)
def test_a_link_opens_and_evaluates_nothing(text):
    BenchSession.from_link({"mode": "Braking"})
    link = {"mode": text, "fill_percent": text, "J1": text, "motor_model": text, "playback": text, "torque_unit": text}
    sessions = []
    events = watching(lambda: sessions.append(BenchSession.from_link(link)))
    assert [event for event in events if text in event[1] or event[0] != "open"] == []
    assert sessions[0].mode == "braking" and "could not be used" in sessions[0].error
