// The playback clock (app/bench/js/clock.js): the run's time is the anchored time plus the speed times the wall
// time elapsed since the anchor.  Wall times are passed in, so no real time passes in these tests.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {Clock} from "../../app/bench/js/clock.js";

/** A clock playing at `speed` from run time `time` [s] at wall time `wall` [ms], as Player.play sets it. */
function playing(speed, time = 0, wall = 0) {
  const clock = new Clock(speed);
  clock.status = "playing";
  clock.t = time;
  clock.anchor(time, wall);
  return clock;
}

describe("Clock", () => {
  it("stands at its time, whatever the wall clock says, while not playing", () => {
    const clock = new Clock(2);
    assert.equal(clock.playing, false);
    clock.t = 3;
    assert.equal(clock.at(0, 100), 3);
    assert.equal(clock.at(1e6, 100), 3);
    clock.status = "paused";
    assert.equal(clock.at(5e5, 100), 3);
  });

  it("plays at speed × the wall time elapsed since its anchor", () => {
    const clock = playing(2.5, 1, 10_000);
    assert.equal(clock.playing, true);
    assert.equal(clock.at(10_000, 100), 1);
    assert.equal(clock.at(14_000, 100), 1 + 2.5 * 4);
  });

  it("goes no later than the limit", () => {
    const clock = playing(1);
    assert.equal(clock.at(60_000, 20), 20);
  });

  it("seeks: a pause holds the time, and play from another time counts on from there", () => {
    const clock = playing(2);
    clock.t = clock.at(3000, 100); // 6 s, where the page pauses
    clock.status = "paused";
    assert.equal(clock.at(9000, 100), 6);
    // A seek to 1 s and play again at wall 20 s.
    clock.t = 1;
    clock.status = "playing";
    clock.anchor(clock.t, 20_000);
    assert.equal(clock.at(21_000, 100), 3);
  });

  it("ticks on until the last row there is, then waits there and counts on from the wait", () => {
    const clock = playing(1);
    assert.equal(clock.tick(4000, 5, 10), 4);
    // Past the last row (5 s): the run waits at it (a manual run's next stretch is still to come)...
    assert.equal(clock.tick(7000, 5, 10), 5);
    // ...and once more rows arrive, plays on from 5 s as of the wall time it waited at, with no jump.
    assert.equal(clock.tick(8000, 9, 10), 6);
  });

  it("waits at the end rather than at a last row past it", () => {
    const clock = playing(1);
    assert.equal(clock.tick(12_000, 11, 10), 10);
  });

  it("changes speed while playing with no jump in the run's time", () => {
    const clock = playing(1);
    const before = clock.at(4000, 100);
    clock.setSpeed(3, 4000, 100);
    assert.equal(clock.at(4000, 100), before);
    assert.equal(clock.at(6000, 100), before + 3 * 2);
  });

  it("changes speed while paused without moving its time", () => {
    const clock = new Clock(1);
    clock.t = 2;
    clock.status = "paused";
    clock.setSpeed(4, 9000, 100);
    assert.equal(clock.speed, 4);
    assert.equal(clock.t, 2);
    assert.equal(clock.at(20_000, 100), 2);
  });
});
