"""Both steady characteristics on one plot, and a run with the table, in a real browser."""

import numpy as np
import pytest

from model import make_parameters, simulate
from model.steady import characteristic
from tests.ui.conftest import LIVE, column, named

CURVE = named("characteristic_curve")
TITLE = named("characteristic") + ".title.text"


def check_curves(page, chosen, compared):
    """The drawn curves are the two characteristics' steady torques at the pump speed on show."""
    pump = column(page, "pump_speed_rpm")[-1]
    for name, key in ((chosen, "torque_Nm"), (compared, "compared_torque_Nm")):
        drawn = page.evaluate(f"() => [Array.from({CURVE}.data.slip), Array.from({CURVE}.data.{key})]")
        expected = characteristic(make_parameters(characteristic=name), pump_speed_rpm=pump, slips=drawn[0])
        np.testing.assert_allclose(drawn[1], expected["torque_Nm"], rtol=1e-9)


def test_the_table_is_drawn_beside_the_papers_loop_and_runs(dashboard):
    dashboard.wait_for_function(f'() => {TITLE}.includes("Paper\'s loop (L) (dashed: Table: example)")')
    check_curves(dashboard, "paper", "example")

    dashboard.get_by_label("Characteristic").select_option("Table: example")
    expected = simulate("braking", characteristic="example")
    dashboard.wait_for_function(
        f"() => Math.abs({LIVE}.data.motor_speed_rpm.at(-1) - {expected['motor_speed_rpm'][-1]}) < 1e-6"
    )
    pump = expected["pump_speed_rpm"][-1]
    dashboard.wait_for_function(
        f'() => {TITLE}.startsWith("Steady characteristic at {pump:.0f} rpm pump speed: '
        f"Table: example (dashed: Paper's loop (L))\")"
    )
    assert column(dashboard, "turbine_torque_Nm")[-1] == pytest.approx(expected["turbine_torque_Nm"][-1], rel=1e-9)
    check_curves(dashboard, "example", "paper")
    dashboard.wait_for_function("() => new URLSearchParams(location.search).get('characteristic') === 'example'")
