// Where an event's label stands on the speeds plot (app/bench/js/figures.js): at the foot, a crowded one higher.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {eventLabelHeights} from "../../app/bench/js/figures.js";

describe("eventLabelHeights", () => {
  it("stands events far apart at the foot of the plot", () => {
    assert.deepEqual(eventLabelHeights([1, 2, 4], 0.25), [4, 4, 4]);
  });

  it("raises each label that would print over the one before it, three levels then round again", () => {
    // The braking test's brake lock at 1 s and turbine held at 1.29 s, on a 6-s axis (close: 0.24 s) are apart;
    // four events 0.1 s apart climb.
    assert.deepEqual(eventLabelHeights([1.0, 1.29], 0.24), [4, 4]);
    assert.deepEqual(eventLabelHeights([1.0, 1.1, 1.2, 1.3, 3.0], 0.24), [4, 74, 144, 4, 4]);
  });

  it("on a projector, spaces the longer labels further apart on two levels", () => {
    assert.deepEqual(eventLabelHeights([1.0, 1.1, 1.2], 0.24, {step: 110, levels: 2}), [4, 114, 4]);
  });

  it("has nothing to place for no events", () => {
    assert.deepEqual(eventLabelHeights([], 0.24), []);
  });
});
