// The steady characteristic (app/bench/js/characteristic.js): the server's curve, computed at one pump speed,
// scaled to the pump's speed now.  At a given slip the torque scales with the pump speed squared.
import {Words} from "../../app/bench/js/words.js";
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {curveAt, drawCharacteristic} from "../../app/bench/js/characteristic.js";

const reference = {slip: [0, 0.5, 1], torque_Nm: [0, 40, 100], compared_torque_Nm: [0, 30, 80]};

describe("curveAt", () => {
  it("is the server's curve at the speed it was computed at", () => {
    const curve = curveAt(reference, 1500, 1500);
    assert.deepEqual(curve, reference);
  });

  it("scales both torques with the pump speed squared, at the same slips", () => {
    const double = curveAt(reference, 3000, 1500);
    assert.equal(double.slip, reference.slip);
    assert.deepEqual(double.torque_Nm, [0, 160, 400]);
    assert.deepEqual(double.compared_torque_Nm, [0, 120, 320]);
    const half = curveAt(reference, 750, 1500);
    assert.deepEqual(half.torque_Nm, [0, 10, 25]);
  });

  it("gives no torque with the pump at rest, and leaves the server's curve as it was", () => {
    const typed = {slip: Float64Array.of(0, 1), torque_Nm: Float64Array.of(3, 7), compared_torque_Nm: Float64Array.of(1, 2)};
    assert.deepEqual(curveAt(typed, 0, 1500).torque_Nm, [0, 0]);
    assert.deepEqual(Array.from(typed.torque_Nm), [3, 7]);
  });
});

describe("drawCharacteristic", () => {
  const words = new Words({words: {"page.characteristic_title": "Steady characteristic at {speed} rpm pump speed",
    "page.characteristic_names": ": {chosen} (dashed: {compared})"}});
  const say = (key, values) => words.say(key, values);
  const directive = {characteristic_speed: 1500, characteristic_names: ["A", "B"]};

  it("draws a row with the turbine and pump at rest (slip 0/0) at stall, and names the curves in the title", () => {
    const plot = {figure: {title: {text: ""}}, curve: {data: {}}, point: {data: {}}};
    drawCharacteristic(plot, reference, directive, {pump: 0, slip: NaN, torque: 0}, say);
    assert.deepEqual(plot.point.data, {slip: [1], torque_Nm: [0]});
    assert.equal(plot.figure.title.text, "Steady characteristic at 0 rpm pump speed: A (dashed: B)");
    drawCharacteristic(plot, reference, directive, {pump: 750, slip: 0.25, torque: 5}, say);
    assert.deepEqual(plot.point.data, {slip: [0.25], torque_Nm: [5]});
    assert.deepEqual(plot.curve.data.torque_Nm, [0, 10, 25]);
  });
});
