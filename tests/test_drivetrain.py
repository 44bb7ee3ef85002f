"""Compliant shafts and bearing friction (issue 21, section 1 and D4) against closed forms and the rigid bench."""

import math

import numpy as np
import pytest

from model import BUILTIN_NAMES, ParameterError, simulate
from model.parameters import FRICTIONLESS
from tests.test_energy import assert_energy_closes

TIGHT = {"rtol": 1e-10, "atol": 1e-12}
"""Tolerances that keep the integrator's error well below the stiffest bench's difference from the rigid one."""


def stiffness(k):
    return {"shafts": "compliant", "drive_stiffness": k, "driven_stiffness": k}


def test_the_compliant_bench_converges_to_the_rigid_one_as_1_over_k():
    """A smooth drive ripple (the vibration scenario, started steady with each shaft wound to its torque)
    winds each shaft by ``M / k``: the speeds and the meter's torque differ from the rigid bench's by the
    twist's rate and its spring's lag, both ``O(1/k)``; ten times the stiffness, a tenth of the error."""
    rigid = simulate("vibration", duration=1.0, sample_interval=0.002, **TIGHT)
    errors = []
    for k in (1e4, 1e5, 1e6):
        run = simulate("vibration", duration=1.0, sample_interval=0.002, **TIGHT, **stiffness(k))
        errors.append(
            [
                np.max(np.abs(run[column] - rigid[column]))
                for column in ("turbine_speed_rpm", "pump_speed_rpm", "turbine_torque_Nm")
            ]
        )
    errors = np.array(errors)
    assert np.all(errors[0] > 0.0)
    ratios = errors[:-1] / errors[1:]
    assert np.all((ratios > 8.0) & (ratios < 12.5)), ratios


def test_a_rigid_line_on_a_compliant_shaft_rings_at_the_two_mass_frequency():
    """The coupling made rigid and the clutch open: pump and turbine wheel on one side of the driven shaft, the
    flywheel on the other.  The brake's step excites the undamped shaft, whose meter then rings at
    ``sqrt(k (Ja + Jb) / (Ja Jb))``, ``Ja = J1 + J2 - J_flywheel`` and ``Jb = J_flywheel``.  The clutch's
    armature, on the drive shaft, is made the lightest allowed so that its own mode lies far above."""
    k = 2.0e4
    scenario = {
        "duration": 0.3,
        "parameters": {
            "coupling": "rigid",
            "shafts": "compliant",
            "driven_stiffness": k,
            "driven_damping": 0.0,
            "J_armature": 1e-5,
            "brake_torque": 5.0,
            **FRICTIONLESS,
        },
        "initial": {
            "motor": "off",
            "clutch": "released",
            "brake": "released",
            "pump_speed_rpm": 500.0,
            "turbine_speed_rpm": 500.0,
        },
    }
    run = simulate(scenario, sample_interval=1e-5, **TIGHT)
    p = run.parameters
    ja, jb = p["J1"] + p["J2"] - p["J_flywheel"], p["J_flywheel"]
    expected = math.sqrt(k * (ja + jb) / (ja * jb)) / (2.0 * math.pi)
    swing = run["turbine_torque_Nm"] - 5.0 * ja / (ja + jb)  # about the torque that decelerates both alike
    time = run["time_s"]
    rising = np.flatnonzero((swing[:-1] < 0.0) & (swing[1:] >= 0.0))
    crossings = time[rising] - swing[rising] * (time[rising + 1] - time[rising]) / (swing[rising + 1] - swing[rising])
    measured = (len(crossings) - 1) / (crossings[-1] - crossings[0])
    assert len(crossings) > 10
    assert measured == pytest.approx(expected, rel=1e-4)
    assert np.max(np.abs(run["motor_speed_rpm"])) == 0.0


@pytest.mark.parametrize("mode", BUILTIN_NAMES)
def test_energy_closes_on_compliant_shafts(mode):
    """The springs' energy and the dampers' and bearings' losses join the balance (``Result.energy_residual``)."""
    run = simulate(mode, shafts="compliant")
    assert_energy_closes(run)
    for column in ("energy_damping_loss_J", "energy_friction_loss_J"):
        # The dense output between steps may dip by the integrator's error (rtol 1e-6 of a step's gain).
        assert np.all(np.diff(run[column]) >= -1e-7), column
    assert np.all(run["energy_spring_J"] >= 0.0)


def test_a_compliant_meter_reads_its_shaft_twist_and_the_rigid_one_its_reaction():
    """At a steady point the meter on a compliant shaft and the rigid bench's agree: meter 7 carries the brake's
    torque, meter 4 the coupling's with the pump's bearings."""
    rigid = simulate("mode4", duration=0.5)
    compliant = simulate("mode4", duration=0.5, shafts="compliant")
    for column in ("pump_torque_Nm", "turbine_torque_Nm"):
        assert compliant[column][0] == pytest.approx(rigid[column][0], rel=1e-9)
    assert rigid["turbine_torque_Nm"][0] == pytest.approx(rigid.parameters["brake_torque"], rel=1e-9)


def test_the_unloaded_coupling_keeps_the_slip_its_turbine_bearings_need():
    """Without a load the turbine still turns its bearings: the coupling settles where its torque equals
    ``b w2 + M_c tanh(w2 / 0.1)``, a little slip.  Frictionless, it reaches the pump's speed exactly."""
    run = simulate("runup", duration=30.0, brake_torque=0.0)
    p, w2 = run.parameters, run["turbine_speed_rpm"][-1] * math.pi / 30.0
    bearings = p["turbine_viscous"] * w2 + p["turbine_friction"] * math.tanh(w2 / 0.1)
    assert run["fluid_torque_Nm"][-1] == pytest.approx(bearings, rel=1e-6)
    assert run["slip"][-1] > 0.0
    assert simulate("runup", duration=30.0, brake_torque=0.0, **FRICTIONLESS)["slip"][-1] == pytest.approx(
        0.0, abs=1e-12
    )


def test_compliant_shafts_need_a_flywheel():
    with pytest.raises(ParameterError, match="J_flywheel"):
        simulate("runup", shafts="compliant", J_flywheel=0.0)
