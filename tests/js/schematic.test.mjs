// The schematic's pure parts (app/bench/js/schematic.js): the bench's state at a time, the power along the
// line of Fig. 4, and how a power is written.
import {Words} from "../../app/bench/js/words.js";
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {EPS} from "../../app/bench/js/buffers.js";
import {benchAt, powerFlow, powerLine, powerText} from "../../app/bench/js/schematic.js";

const RAD_PER_RPM = Math.PI / 30;

describe("benchAt", () => {
  const initial = {motor_on: 0, clutch_engaged: 0};
  // Events at 1 s and twice at 2 s (the motor on, then the clutch engaged at the same time), then at 5 s.
  const events = {
    time_s: Float64Array.of(1, 2, 2, 5),
    motor_on: Float64Array.of(1, 1, 1, 0),
    clutch_engaged: Float64Array.of(0, 0, 1, 1),
    relay_tripped: Float64Array.of(0, 0, 0, 1),
  };

  it("is the initial state before the first event", () => {
    assert.deepEqual(benchAt(events, 0.5, initial), initial);
    assert.deepEqual(benchAt({time_s: new Float64Array(0)}, 10, initial), initial);
  });

  it("is the state after the last event at or before the time, the last of tied events", () => {
    assert.deepEqual(benchAt(events, 1, initial), {motor_on: 1, clutch_engaged: 0});
    assert.deepEqual(benchAt(events, 2, initial), {motor_on: 1, clutch_engaged: 1});
    assert.deepEqual(benchAt(events, 4.9, initial), {motor_on: 1, clutch_engaged: 1});
    assert.deepEqual(benchAt(events, 9, initial), {motor_on: 0, clutch_engaged: 1});
  });

  it("counts an event within EPS after the time as at it", () => {
    assert.deepEqual(benchAt(events, 1 - EPS / 2, initial), {motor_on: 1, clutch_engaged: 0});
  });
});

describe("powerFlow", () => {
  // One row by hand: motor 1500 rpm, pump 1450 rpm (the clutch slipping), turbine 1160 rpm: slip 0.2.
  const run = {
    motor_speed_rpm: [1500],
    pump_speed_rpm: [1450],
    turbine_speed_rpm: [1160],
    motor_torque_Nm: [110],
    pump_torque_Nm: [100],
    fluid_torque_Nm: [100],
    brake_torque_Nm: [80],
    hydraulic_loss_W: [3000],
  };

  it("has the coupling's efficiency equal 1 - slip, the one fluid torque acting on both wheels", () => {
    const flow = powerFlow(run, 0);
    const slip = 1 - 1160 / 1450;
    assert.ok(Math.abs(flow.efficiency - (1 - slip)) < 1e-12, `${flow.efficiency}`);
    assert.ok(Math.abs(flow.turbine / flow.pump - 1160 / 1450) < 1e-12);
  });

  it("gives each power along the line as torque × angular speed, by hand", () => {
    const flow = powerFlow(run, 0);
    const close = (actual, expected) => assert.ok(Math.abs(actual - expected) < 1e-9, `${actual} vs ${expected}`);
    close(flow.motor, 110 * 1500 * RAD_PER_RPM);
    close(flow.clutch, 100 * (1500 - 1450) * RAD_PER_RPM);
    close(flow.pump, 100 * 1450 * RAD_PER_RPM);
    close(flow.turbine, 100 * 1160 * RAD_PER_RPM);
    close(flow.brake, 80 * 1160 * RAD_PER_RPM);
    close(flow.flywheel, 20 * 1160 * RAD_PER_RPM);
    assert.equal(flow.loss, 3000);
  });

  it("has no efficiency with the pump at rest or the turbine turning backwards", () => {
    const at = (pump, turbine) => powerFlow({...run, pump_speed_rpm: [pump], turbine_speed_rpm: [turbine]}, 0);
    assert.equal(at(0, 0).efficiency, null);
    assert.equal(at(1450, -10).efficiency, null);
    assert.equal(at(1450, 0).efficiency, 0);
  });
});

describe("powerText", () => {
  it("writes watts below 1 kW in whole watts, and kilowatts from there with two decimals", () => {
    assert.equal(powerText(0), "0 W");
    assert.equal(powerText(12.4), "12 W");
    assert.equal(powerText(999), "999 W");
    assert.equal(powerText(1000), "1.00 kW");
    assert.equal(powerText(15_234), "15.23 kW");
    assert.equal(powerText(-1500), "-1.50 kW");
    assert.equal(powerText(-250), "-250 W");
  });

  it("writes a power a hair below zero as 0 W, not -0 W", () => {
    // A flywheel at a steady speed takes about nothing, on either side of zero.
    assert.equal(powerText(-0.3), "0 W");
  });

  it("writes a power that rounds to 1000 W as 1.00 kW", () => {
    assert.equal(powerText(999.7), "1.00 kW");
    assert.equal(powerText(-999.7), "-1.00 kW");
  });

  it("writes the kilowatts in the page's decimal mark", () => {
    assert.equal(powerText(15_234, ","), "15,23 kW");
    assert.equal(powerText(250, ","), "250 W");
  });
});

describe("powerLine", () => {
  const words = new Words({words: {"page.power_line": "Power now: motor {motor} → clutch loss {clutch} → " +
    "pump to oil {pump} → hydraulic loss {loss} → turbine {turbine} → brake {brake}, flywheel {flywheel} · " +
    "coupling efficiency {efficiency}"}});
  const say = (key, values) => words.say(key, values);

  it("writes the efficiency as a percentage, and a dash when there is none", () => {
    const flow = {motor: 2000, clutch: 0, pump: 1000, loss: 200, turbine: 800, brake: 800, flywheel: 0, efficiency: 0.8};
    assert.match(powerLine(flow, say), /^Power now: motor 2\.00 kW → clutch loss 0 W → .* coupling efficiency 80\.0 %$/);
    assert.match(powerLine({...flow, efficiency: null}, say), /coupling efficiency –$/);
  });

  it("writes its numbers in the page's decimal mark", () => {
    const flow = {motor: 2000, clutch: 0, pump: 1000, loss: 200, turbine: 805, brake: 800, flywheel: 5, efficiency: 0.805};
    assert.match(powerLine(flow, say, ","), /^Power now: motor 2,00 kW → .* coupling efficiency 80,5 %$/);
  });
});
