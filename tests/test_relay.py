"""The motor's current and its overload relay, against a phasor computation and the relay's closed form."""

import math

import numpy as np
import pytest

from model import ModelInputError, Simulator, make_parameters, relay, simulate
from model.motor import stator_current
from model.parameters import FRICTIONLESS

DEFAULTS = make_parameters()
RATED_RPM = 1436.0
STANDARD_BANDS = {10: (4.0, 10.0), 20: (6.0, 20.0), 30: (9.0, 30.0)}
"""Trip time [s] from cold at 7.2 times the setting, IEC 60947-4-1 Table 2."""
HOT_AT_1_5 = {10: 120.0, 20: 240.0, 30: 480.0}
"""Longest trip time [s] from the hot state at 1.5 times the setting, IEC 60947-4-1 Table 3."""


def phasor_current(rpm, p=DEFAULTS):
    """|I| of the per-phase equivalent circuit, from complex impedances (Fitzgerald, section 6.5)."""
    w_e = 2 * math.pi * p.motor_frequency
    slip = 1.0 - rpm * math.pi / 30 / (w_e / p.motor_pole_pairs)
    stator = complex(p.Rs, w_e * (p.Ls - p.Lm))
    magnetising = complex(0.0, w_e * p.Lm)
    rotor = complex(p.Rr / slip, w_e * (p.Lr - p.Lm))
    return abs(p.motor_voltage / math.sqrt(3) / (stator + 1 / (1 / magnetising + 1 / rotor)))


@pytest.mark.parametrize("rpm", [0.0, 300.0, 960.0, 1089.0, RATED_RPM, 1499.0])
def test_the_current_is_the_equivalent_circuits(rpm):
    p = DEFAULTS
    current = stator_current(
        rpm * math.pi / 30, p.motor_voltage, p.motor_frequency, p.motor_pole_pairs, p.Rs, p.Rr, p.Ls, p.Lr, p.Lm
    )
    assert current == pytest.approx(phasor_current(rpm), rel=1e-12)


def test_the_default_motor_draws_its_rated_current_at_rated_speed():
    assert phasor_current(RATED_RPM) == pytest.approx(7.8, abs=0.05)
    result = simulate("braking", duration=0.5, **FRICTIONLESS)
    assert result["motor_current_A"][0] == pytest.approx(7.8, abs=0.05)
    assert result["relay_thermal_state"][0] == pytest.approx(
        (result["motor_current_A"][0] / 7.8) ** 2 / relay.TRIP_LEVEL, rel=1e-9
    )


@pytest.mark.parametrize("trip_class", [10, 20, 30])
def test_trip_times_fall_in_the_standards_bands(trip_class):
    low, high = STANDARD_BANDS[trip_class]
    assert low < relay.trip_time(7.2, trip_class) <= high
    assert relay.trip_time(1.5, trip_class, theta=1.0) <= HOT_AT_1_5[trip_class]
    assert relay.trip_time(1.05, trip_class) == math.inf, "no trip at 1.05 times the setting"
    assert relay.trip_time(1.2, trip_class, theta=1.0) < 2 * 3600, "a trip within 2 h at 1.2 times"


def test_the_trip_current_divides_the_currents_that_trip_from_those_that_never_do():
    level = relay.trip_current(7.8)
    assert 1.05 * 7.8 < level < 1.2 * 7.8, "between the standard's no-trip and trip multiples (Table 3)"
    assert math.isinf(relay.trip_time(0.999 * level / 7.8, 10, theta=1.0))
    assert math.isfinite(relay.trip_time(1.001 * level / 7.8, 10, theta=1.0))


def test_the_coupling_saves_the_motor_from_stalling_but_not_from_its_relay():
    """Started against a blocked turbine: through the coupling the motor runs at about 4 times its current;
    on a rigid shaft it stands at its locked-rotor current.  Each relay trips at the closed-form time."""
    trips = {}
    for coupling in ("fluid", "rigid"):
        result = simulate("locked_start", coupling=coupling, **FRICTIONLESS)
        trip = next(e["time_s"] for e in result.events if e["label"] == "relay tripped")
        before = result["time_s"] < trip
        current = result["motor_current_A"][before][-1]
        trips[coupling] = trip
        if coupling == "rigid":
            assert result["motor_speed_rpm"][before].max() == 0.0, "a stalled motor"
            assert current == pytest.approx(phasor_current(0.0), rel=1e-9)
            # A constant current from cold: the relay's first-order closed form.
            assert trip == pytest.approx(relay.trip_time(current / 7.8, 10), rel=1e-3)
        else:
            assert result["motor_speed_rpm"][before][-1] == pytest.approx(1089.0, abs=1.0)
            assert current == pytest.approx(31.5, abs=0.1)
        assert result["motor_current_A"][~before].max() == 0.0 and result["motor_torque_Nm"][-1] == 0.0
        assert any("relay" in warning and "tripped" in warning for warning in result.warnings)
        assert float(np.max(np.abs(result.energy_residual()))) < 1e-6 * result["energy_motor_J"][-1] + 1e-6
    assert trips["rigid"] < 11.0 < 20.0 < trips["fluid"] < 30.0


def test_a_long_stall_trips_the_relay_well_before_the_plug():
    result = simulate("braking", duration=240.0, sample_interval=0.5)
    labels = [event["label"] for event in result.events]
    assert "relay tripped" in labels and "fusible plug melted" not in labels
    trip = next(e["time_s"] for e in result.events if e["label"] == "relay tripped")
    assert trip < 10.0, "the plug melts at about 128 s with the relay off"
    assert result["oil_temperature_C"].max() < 60.0


def test_a_tripped_relay_is_reset_only_once_cooled():
    bench = Simulator("locked_start", coupling="rigid")
    bench.advance(12.0)
    assert bench.modes["relay_tripped"] == 1 and bench.modes["motor_on"] == 0
    with pytest.raises(ModelInputError, match=r"still hot: it can be reset, and the motor started, in about \d+ s"):
        bench.apply("motor_on")
    wait = float(str(pytest.raises(ModelInputError, bench.apply, "motor_on").value).split("about ")[1].split()[0])
    bench.advance(12.0 + wait + 2.0)
    bench.apply("motor_on")
    assert bench.modes["motor_on"] == 1 and bench.modes["relay_tripped"] == 0


def test_the_relay_off_lets_the_motor_run_on():
    result = simulate("locked_start", relay_class="off", duration=60.0)
    assert "relay tripped" not in [event["label"] for event in result.events]
    assert result["relay_thermal_state"].max() == 0.0


def test_a_rigid_shaft_needs_one_speed_for_pump_and_turbine():
    with pytest.raises(ModelInputError, match="coupling = 'rigid' joins pump and turbine"):
        simulate("braking", coupling="rigid")
