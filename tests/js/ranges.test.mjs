// The y ranges of a figure (app/bench/js/ranges.js): each axis spans its lines' values in the unit shown,
// padded by PAD of the span on either side.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {PAD, axisRanges} from "../../app/bench/js/ranges.js";

/** A line on `axis` of all its `values`, in the unit shown (factor 1) unless said. */
const line = (axis, values, factor = 1, end = values.length) => ({axis, values, end, factor});

describe("axisRanges", () => {
  it("pads the span of the values by PAD of it, above and below", () => {
    const range = axisRanges([line("default", [2, 6, 4])], false).get("default");
    assert.deepEqual(range, {start: 2 - PAD * 4, end: 6 + PAD * 4});
  });

  it("spans every line on an axis, each in the unit shown, and each axis on its own", () => {
    const ranges = axisRanges([line("default", [1, 2], 10), line("default", [15, 30]), line("right", [-1, 1])], false);
    assert.deepEqual(ranges.get("default"), {start: 10 - PAD * 20, end: 30 + PAD * 20});
    assert.deepEqual(ranges.get("right"), {start: -1 - PAD * 2, end: 1 + PAD * 2});
  });

  it("counts only the first `end` values of a line", () => {
    const range = axisRanges([line("default", [1, 2, 1000], 1, 2)], false).get("default");
    assert.deepEqual(range, {start: 1 - PAD, end: 2 + PAD});
  });

  it("leaves out values that are not finite, and gives an axis with none no range", () => {
    const ranges = axisRanges([line("default", [NaN, 3, Infinity, 5]), line("right", [NaN, -Infinity])], false);
    assert.deepEqual(ranges.get("default"), {start: 3 - PAD * 2, end: 5 + PAD * 2});
    assert.equal(ranges.has("right"), false);
  });

  it("reaches zero on a stacked figure's axis", () => {
    const range = axisRanges([line("default", [2, 4])], true).get("default");
    assert.deepEqual(range, {start: 0 - PAD * 4, end: 4 + PAD * 4});
  });

  it("gives a flat line a span of PAD of its value (at least PAD of 1) either side", () => {
    assert.deepEqual(axisRanges([line("default", [50, 50])], false).get("default"), {start: 50 - 50 * PAD, end: 50 + 50 * PAD});
    assert.deepEqual(axisRanges([line("default", [0, 0])], false).get("default"), {start: -PAD, end: PAD});
  });

  it("takes lines apart only by rounding for flat: a span of a millionth of their size is none", () => {
    // The braking lesson's first stop: M_P, M_T, motor and brake all at 26.6 N·m but for the last digits.
    const {start, end} = axisRanges([line("default", [26.6, 26.599999999999984])], false).get("default");
    assert.ok(end - start > 2 && end > 26.6 + 1 && start < 26.6 - 1, `${start} to ${end}`);
  });
});
