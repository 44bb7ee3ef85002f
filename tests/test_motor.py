"""The induction motor against its equivalent circuit solved in complex phasors."""

import numpy as np
import pytest

from model.motor import induction_torque, synchronous_speed
from model.parameters import make_parameters

P = make_parameters()
MOTOR = (P.motor_voltage, P.motor_frequency, P.motor_pole_pairs, P.Rs, P.Rr, P.Ls, P.Lr, P.Lm)


def phasor_torque(w):
    w_e = 2 * np.pi * P.motor_frequency
    w_sync = w_e / P.motor_pole_pairs
    s = (w_sync - w) / w_sync
    z_rotor = P.Rr / s + 1j * w_e * (P.Lr - P.Lm)
    z_mag = 1j * w_e * P.Lm
    z = P.Rs + 1j * w_e * (P.Ls - P.Lm) + z_mag * z_rotor / (z_mag + z_rotor)
    i_rotor = P.motor_voltage / np.sqrt(3) / z * z_mag / (z_mag + z_rotor)
    return 3 * abs(i_rotor) ** 2 * P.Rr / s / w_sync


@pytest.mark.parametrize("rpm", [0.0, 300.0, 960.0, 1200.0, 1436.0, 1490.0, 1550.0])
def test_closed_form_matches_phasor_circuit(rpm):
    w = rpm * np.pi / 30
    assert induction_torque(w, *MOTOR) == pytest.approx(phasor_torque(w), rel=1e-10)


def test_rated_point_is_table_1():
    """26.6 N m at 1436 rpm is 4.0 kW, the motor of Table 1."""
    w = 1436 * np.pi / 30
    torque = induction_torque(w, *MOTOR)
    assert torque == pytest.approx(26.6, abs=0.05)
    assert torque * w == pytest.approx(4000.0, rel=0.01)


def test_no_torque_at_synchronous_speed():
    assert induction_torque(synchronous_speed(50.0, 2.0), *MOTOR) == 0.0
