"""Write tests/js/fixtures/run.json: what the server sends the bench page, made by ``app.bench.protocol``.

The browser code's tests (``protocol.test.mjs``) decode it with the page's own code and compare with the values
stored beside it; ``tests/test_browser_fixtures.py`` makes it again in memory and asserts that it equals the
file, so a change of the protocol shows in both.  Run from the repository root:
``python3 tests/js/make_fixtures.py``.
"""

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = Path(__file__).parent / "fixtures" / "run.json"
NAMES = ["time_s", "pump_speed_rpm", "fluid_torque_Nm"]

# A run by hand: a tie at 1 s (an event's row beside a step's) and values that are not short decimals, so that
# the page must read back every bit of each float.
WHOLE = {
    "time_s": [0.0, 0.5, 1.0, 1.0, 1.5, 2.0],
    "pump_speed_rpm": [0.0, 1 / 3, 900.0, 900.0, np.pi * 400, 1400.0],
    "fluid_torque_Nm": [0.0, 12.5, -1e-300, 41.0, 2.0**0.5, 60.0],
}
# The run that replaces it after a bench action at 1 s: the same rows up to 1 s, others after.
KEEP = 1.0
# Where the whole run is paused: between rows, and not a whole second, so that a time rounded shows.
TIME = 1.2
CONTINUED = {
    "time_s": [*WHOLE["time_s"][:4], 1.25, 1.75, 2.5],
    "pump_speed_rpm": [*WHOLE["pump_speed_rpm"][:4], 1000.0, 1100.0, 1200.0],
    "fluid_torque_Nm": [*WHOLE["fluid_torque_Nm"][:4], 50.0, 55.0, 1 / 7],
}


def rows_up_to(times, time):
    """How many rows are at or before ``time`` [s]: as ``view.publish`` finds the first row it sends."""
    return int(np.searchsorted(times, time + 1e-9, side="right"))


def fixture():
    """The fixture as a dict: the messages the server sends, and what the page is to make of them."""
    from app.bench import protocol

    def directive(revision, keep, time):
        return protocol.as_message(
            protocol.RunDirective(
                revision=revision,
                keep=keep,
                status="paused",
                time=time,
                ghost=False,
                end=2.5,
                manual=False,
                title="fixture",
                user_actions=1,
                plug_temperature=140.0,
                trip_current=8.775,
                current_defined=True,
                brake_setting=10.0,
                characteristic_speed=1500.0,
                characteristic_names=["chosen", "compared"],
                initial={"motor_on": 0.0, "clutch_engaged": 0.0},
            )
        )

    first = rows_up_to(CONTINUED["time_s"], KEEP)
    return {
        "about": "Written by tests/js/make_fixtures.py from app.bench.protocol; a test keeps it equal. Do not edit.",
        "columns": NAMES,
        "whole": {
            "directive": directive(1, None, TIME),
            "packed": protocol.pack_run(WHOLE, NAMES).tolist(),
            "expected": {"columns": WHOLE, "shown": rows_up_to(WHOLE["time_s"], TIME)},
        },
        "continued": {
            "directive": directive(2, KEEP, KEEP),
            "packed": protocol.pack_run(CONTINUED, NAMES, first).tolist(),
            "expected": {"columns": CONTINUED, "kept": first},
        },
        # The page's answer to each command, paused in the whole run, as the server parses it.
        "replies": [
            {
                "command": protocol.as_message(protocol.Hold()),
                "request": protocol.as_message(protocol.Held(kind="held", status="paused", time=TIME)),
            },
        ],
        # What the page sends for a bench button and the reset, paused there.
        "requests": {
            "act": protocol.as_message(protocol.Act(kind="act", action="motor_on", time=TIME)),
            "reset": protocol.as_message(protocol.Reset(kind="reset")),
        },
    }


def fixture_text():
    """The fixture as the file holds it."""
    return json.dumps(fixture(), indent=1) + "\n"


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    FIXTURE.parent.mkdir(exist_ok=True)
    FIXTURE.write_text(fixture_text())
    print(f"wrote {FIXTURE.relative_to(ROOT)}")
