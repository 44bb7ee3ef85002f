// A lesson's limit in the player (app/bench/js/player.js): while a question is open at the limit, nothing the
// page does reveals the run past it; the server's cue to the next stop does.
import assert from "node:assert/strict";
import {readFileSync} from "node:fs";
import {describe, it} from "node:test";

import {Player} from "../../app/bench/js/player.js";

const fixture = JSON.parse(readFileSync(new URL("fixtures/run.json", import.meta.url), "utf8"));
/** The frames the player asks for; the test runs them at the wall-clock times it chooses. */
let frames = [];
globalThis.requestAnimationFrame = (callback) => frames.push(callback);
globalThis.cancelAnimationFrame = () => {};

/** A player holding the fixture's run (paused at 1.2 s of 2.5 s), what it sends and what it refused. */
function player(limit) {
  frames = [];
  const sent = [];
  const bench = new Player({send_msg: (message) => sent.push(message)}, 1);
  const refused = [];
  bench.stage = {shownChanged() {}, runArrived() {}, draw() {}, follow() {}, refused: () => refused.push(true)};
  bench.take(fixture.whole.directive, Float64Array.from(fixture.whole.packed), fixture.columns);
  bench.setLimit(limit);
  return {bench, sent, refused};
}

/** Run the frames asked for at `seconds` of wall-clock time after now. */
function runFramesAfter(seconds) {
  const now = performance.now() + 1000 * seconds;
  const pending = frames;
  frames = [];
  for (const frame of pending) frame(now);
}

describe("a lesson's limit", () => {
  it("refuses to play on from the limit, and says so", () => {
    const {bench, sent, refused} = player(fixture.whole.directive.time);
    bench.play();
    bench.toggle();  // Space
    assert.equal(bench.clock.status, "paused");
    assert.deepEqual(sent, []);
    assert.equal(refused.length, 2);
  });

  it("pauses a play from before the limit at the limit, and tells the server that time", () => {
    const {bench, sent} = player(1.5);
    bench.reset();
    bench.play();
    runFramesAfter(10);
    assert.equal(bench.clock.status, "paused");
    assert.equal(bench.clock.t, 1.5);
    assert.deepEqual(sent.at(-1), {kind: "pause", time: 1.5});
    assert.ok(bench.run.columns.time_s[bench.run.shown - 1] <= 1.5 + 1e-9, "no row past the limit is shown");
  });

  it("refuses a bench action while a lesson sets a limit", () => {
    const {bench, sent, refused} = player(2.0);
    bench.act("brake_lock");
    assert.deepEqual(sent, []);
    assert.equal(refused.length, 1);
  });

  it("lets the server's cue play to the lesson's next stop, and no further", () => {
    const {bench, sent} = player(fixture.whole.directive.time);
    bench.onCommand({kind: "cue", until: 2.0, restart: false});
    assert.equal(bench.clock.status, "playing");
    runFramesAfter(10);
    assert.equal(bench.clock.t, 2.0);
    assert.deepEqual(sent.at(-1), {kind: "pause", time: 2.0});
  });

  it("plays on past where the limit was once the lesson lifts it", () => {
    const {bench} = player(fixture.whole.directive.time);
    bench.setLimit(null);
    bench.play();
    runFramesAfter(10);
    assert.equal(bench.clock.status, "playing");
    assert.equal(bench.clock.t, bench.run.lastTime());
    assert.ok(bench.clock.t > fixture.whole.directive.time);
  });
});
