"""A capacity-factor table as the steady characteristic, with the fluid's lag of Eq. (16) kept."""

import math

import numpy as np
import pytest

from model import coupling, make_parameters, simulate
from model.characteristic import SLIP_FLOOR, TABLES, read_table, table_loss_coefficient
from model.errors import ModelInputError
from model.fit import fit
from model.parameters import FRICTIONLESS
from model.steady import characteristic, steady_torque

TABLE = TABLES["example"]
SERVICE = make_parameters(characteristic="example")


def table_torque(slip, speed, fill, params=SERVICE):
    """The table's steady torque [N m], M = lambda (fill / service_fill)^n rho w^2 D^5, read off the file."""
    capacity = np.interp(slip, TABLE.slip, TABLE.capacity_factor) * (fill / TABLE.service_fill) ** TABLE.fill_exponent
    return capacity * params.rho * speed**2 * (2.0 * params.r2) ** 5


@pytest.mark.parametrize("fill", [0.8, 0.6, 0.45])
@pytest.mark.parametrize("pump_rpm", [600.0, 1436.0])
def test_steady_torque_is_the_tables(fill, pump_rpm):
    w1 = pump_rpm * math.pi / 30
    for slip in TABLE.slip[TABLE.slip >= SLIP_FLOOR]:
        expected = table_torque(slip, w1, fill)
        assert steady_torque(w1, w1 * (1 - slip), SERVICE, fill) == pytest.approx(expected, rel=1e-12)
        # Reverse flow mirrors it, the turbine driving.
        assert steady_torque(w1 * (1 - slip), w1, SERVICE, fill) == pytest.approx(-expected, rel=1e-12)


def test_the_example_table_meets_the_paper_at_rated_slip_and_limits_the_start():
    paper = characteristic(make_parameters(), slips=np.array([0.035, 1.0]))["torque_Nm"]
    table = characteristic(SERVICE, slips=np.array([0.035, 1.0]))["torque_Nm"]
    assert table[0] == pytest.approx(paper[0], rel=2e-3)
    assert paper[1] / paper[0] == pytest.approx(5.8, abs=0.1)
    assert table[1] / table[0] == pytest.approx(2.5, abs=0.01)


def test_a_run_settles_at_the_tables_slip():
    """Run-up to the brake's 26.6 N m: the final slip is where the table gives 26.6 N m."""
    result = simulate("runup", characteristic="example", duration=20.0, **FRICTIONLESS)
    end = result.row(-1)
    w1 = end["pump_speed_rpm"] * math.pi / 30
    slips = np.linspace(0.02, 0.05, 30001)
    expected = slips[np.argmin(np.abs(table_torque(slips, w1, SERVICE.fill) - SERVICE.brake_torque))]
    assert end["slip"] == pytest.approx(expected, abs=2e-6)
    assert end["turbine_torque_Nm"] == pytest.approx(SERVICE.brake_torque, rel=1e-6)


@pytest.mark.parametrize("name", ["paper", "example"])
def test_the_fluid_lags_as_eq_16_says(name):
    """Pump spinning on a huge inertia, turbine held, oil at rest: Eq. (16) with the loss coefficient L
    that gives the steady torque, dc2/dt = (h - L c2^2) / (2 Phi), has c2 = sqrt(h/L) tanh(t sqrt(hL) / (2 Phi))."""
    speed = 1436.0
    scenario = {
        "duration": 0.4,
        "parameters": {"characteristic": name, "J_motor": 100.0, "J1": 100.0, "relay_class": "off"},
        "initial": {
            "motor": "off",
            "clutch": "engaged",
            "brake": "locked",
            "motor_speed_rpm": speed,
            "pump_speed_rpm": speed,
        },
    }
    result = simulate(scenario, sample_interval=0.01)
    p = result.parameters
    w1 = speed * math.pi / 30
    r1e_sq = p["r2"] ** 2 - p["fill"] * (p["r2"] ** 2 - p["r1"] ** 2)
    head = (p["r2"] ** 2 - r1e_sq) * w1**2
    torque = table_torque(1.0, w1, p["fill"]) if name == "example" else steady_torque(w1, 0.0, make_parameters())
    # The steady torque fixes the steady velocity, M = rho A c2 r2^2 w1 (turbine at rest), and L = h / c2^2.
    steady = torque / (p["rho"] * p["fill"] * p["A2"] * p["r2"] ** 2 * w1)
    loss = head / steady**2
    expected = steady * np.tanh(result["time_s"] * math.sqrt(head * loss) / (2 * p["Phi"]))
    # The pump slows by under 0.1 % in 0.4 s; that bounds the difference.
    np.testing.assert_allclose(result["fluid_velocity_m_s"], expected, atol=2e-3 * steady)
    assert result["fluid_velocity_m_s"][-1] > 0.97 * steady


def test_energy_closes_with_the_table_through_a_drain():
    result = simulate("braking", characteristic="example", relay_class="off", duration=400.0, sample_interval=0.5)
    assert "coupling drained" in [event["label"] for event in result.events]
    scale = np.max(np.abs(result["energy_motor_J"]))
    assert np.max(np.abs(result.energy_residual())) / scale < 1e-6
    assert np.all(np.diff(result["energy_hydraulic_loss_J"]) >= -1e-9)


def test_the_table_keeps_the_motor_off_its_stall_current():
    """Locked turbine: the table's lower stall torque leaves the motor faster and its current lower."""
    paper = simulate("braking", duration=5.0)
    table = simulate("braking", characteristic="example", duration=5.0)
    assert table.row(-1)["motor_speed_rpm"] > paper.row(-1)["motor_speed_rpm"] + 200
    assert table.row(-1)["motor_current_A"] < 0.6 * paper.row(-1)["motor_current_A"]


@pytest.mark.parametrize(
    "text, problem",
    [
        (
            "slip = [0.0, 0.5, 0.4, 1.0]\ncapacity_factor = [0.0, 1e-3, 2e-3, 3e-3]",
            "slip must rise strictly from 0 through 1, and end at 2 at most",
        ),
        (
            "slip = [0.0, 0.5, 1.5, 2.5]\ncapacity_factor = [0.0, 1e-3, 2e-3, 3e-3]",
            "slip must rise strictly from 0 through 1, and end at 2 at most",
        ),
        (
            "slip = [0.0, 0.5, 1.5]\ncapacity_factor = [0.0, 1e-3, 2e-3]",
            "slip must rise strictly from 0 through 1, and end at 2 at most",
        ),
        ("slip = [0.0, 0.5, 1.0]\ncapacity_factor = [1e-4, 1e-3, 2e-3]", "capacity_factor must be 0 at no slip"),
        ("slip = [0.0, 1.0]\ncapacity_factor = [0.0, 1e-3]", "two lists of 3 to 32 numbers"),
        ("slip = [0.0, 0.5, 1.0]", "capacity_factor"),
    ],
)
def test_a_bad_table_is_refused_by_name(tmp_path, text, problem):
    path = tmp_path / "bad.toml"
    path.write_text(f'source = "test"\nservice_fill = 0.8\nfill_exponent = 2.0\n{text}\n')
    with pytest.raises(ModelInputError, match="bad.toml") as refused:
        read_table(path)
    assert problem in str(refused.value)


@pytest.mark.parametrize("slip", [1.0, 1.2, 1.5, 1.9, 1.99])
def test_a_counter_rotating_turbine_is_braked_with_the_tables_stall_torque(slip):
    """Driven backwards (slip past 1) the coupling brakes: the table's last factor, its stall, holds beyond it;
    it used to read slip 1 - |w2|/|w1| and gave nothing at w2 = -w1."""
    w1 = 1436.0 * math.pi / 30
    stall = table_torque(1.0, w1, SERVICE.fill)
    assert steady_torque(w1, w1 * (1.0 - slip), SERVICE) == pytest.approx(stall, rel=1e-12)
    # The turbine the faster, backwards: the stall torque at its speed, still against the relative motion.
    if slip != 1.0:
        w2 = w1 / (1.0 - slip)
        assert steady_torque(w1, w2, SERVICE) == pytest.approx(table_torque(1.0, abs(w2), SERVICE.fill), rel=1e-12)


def test_a_table_that_goes_on_to_slip_2_is_read_and_followed_there(tmp_path):
    path = tmp_path / "brake.toml"
    path.write_text(
        'source = "test"\nservice_fill = 0.8\nfill_exponent = 2.0\n'
        "slip = [0.0, 0.5, 1.0, 1.5, 2.0]\ncapacity_factor = [0.0, 2e-3, 2.5e-3, 4e-3, 6e-3]\n"
    )
    table = read_table(path)
    p = SERVICE
    r1e_sq = coupling.inner_radius_sq(p.r1, p.r2, p.fill)
    area = coupling.circulating_area(p.A2, p.fill)
    w1 = 150.0
    for slip, factor in ((1.25, 3.25e-3), (1.5, 4e-3), (1.8, 5.2e-3)):
        w2 = w1 * (1.0 - slip)
        loss = table_loss_coefficient(
            w1, w2, r1e_sq, p.r2, area, p.fill, table.slip, table.capacity_factor, 0.8, 2.0, p.L
        )
        c2 = coupling.steady_fluid_velocity(w1, w2, r1e_sq, p.r2, loss)
        torque = coupling.fluid_torque(c2, w1, w2, p.rho, area, r1e_sq, p.r2)
        assert torque == pytest.approx(factor * p.rho * w1**2 * (2.0 * p.r2) ** 5, rel=1e-12)


def test_fitting_l_with_a_table_is_refused():
    """The table sets the loss coefficient, so a fitted L would change nothing; refused before any run."""
    with pytest.raises(ModelInputError, match="L has no effect with the characteristic table 'example'"):
        fit(None, "runup", ["L"], characteristic="example")
