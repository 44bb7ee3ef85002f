// The protocol across the two languages: tests/js/fixtures/run.json holds what app/bench/protocol.py sends (a
// run packed by pack_run, its RunDirective, a command) and what the page is to make of it, computed in
// Python (tests/js/make_fixtures.py).  Here the page's own code decodes it.
import assert from "node:assert/strict";
import {readFileSync} from "node:fs";
import {describe, it} from "node:test";

import {unpackRun} from "../../app/bench/js/buffers.js";
import {Player} from "../../app/bench/js/player.js";

const fixture = JSON.parse(readFileSync(new URL("fixtures/run.json", import.meta.url), "utf8"));
const plain = (columns) => Object.fromEntries(Object.entries(columns).map(([name, values]) => [name, Array.from(values)]));

/** A player whose model keeps what the page sends the server. */
function player() {
  const sent = [];
  return {sent, player: new Player({send_msg: (message) => sent.push(message)}, 1)};
}

describe("the protocol's fixture", () => {
  it("unpacks to the run's columns, every float to the bit", () => {
    const {packed, expected} = fixture.whole;
    // As a message's buffer arrives: a Float64Array.
    assert.deepEqual(plain(unpackRun(Float64Array.from(packed), fixture.columns, {}, 0)), expected.columns);
  });

  it("is taken whole by the player, paused at the directive's time with the rows up to it shown", () => {
    const {player: bench} = player();
    bench.take(fixture.whole.directive, Float64Array.from(fixture.whole.packed), fixture.columns);
    assert.deepEqual(plain(bench.run.columns), fixture.whole.expected.columns);
    assert.equal(bench.run.shown, fixture.whole.expected.shown);
    assert.equal(bench.clock.status, "paused");
    assert.equal(bench.clock.t, fixture.whole.directive.time);
  });

  it("takes a directive once: the same revision again (Panel sending the state anew) changes nothing", () => {
    const {player: bench} = player();
    bench.take(fixture.whole.directive, Float64Array.from(fixture.whole.packed), fixture.columns);
    bench.setShown(1);
    bench.take(fixture.whole.directive, Float64Array.from(fixture.whole.packed), fixture.columns);
    assert.equal(bench.run.shown, 1);
  });

  it("keeps the rows the server did not send again and appends its continuation: the new run whole", () => {
    const {player: bench} = player();
    bench.take(fixture.whole.directive, Float64Array.from(fixture.whole.packed), fixture.columns);
    // The page cuts the run it holds where the server cut the new one (view.publish's `first`).
    const cut = bench.run.take(Float64Array.from(fixture.continued.packed), fixture.columns, fixture.continued.directive.keep, false);
    assert.equal(cut, fixture.continued.expected.kept);
    assert.deepEqual(plain(bench.run.columns), fixture.continued.expected.columns);
  });

  it("answers each command with the request the server expects", () => {
    const {player: bench, sent} = player();
    bench.take(fixture.whole.directive, Float64Array.from(fixture.whole.packed), fixture.columns);
    for (const {command, request} of fixture.replies) {
      sent.length = 0;
      bench.onCommand(command);
      assert.deepEqual(sent, [request], command.kind);
    }
  });

  it("sends a bench action and a reset as the server parses them", () => {
    const {player: bench, sent} = player();
    bench.take(fixture.whole.directive, Float64Array.from(fixture.whole.packed), fixture.columns);
    bench.act(fixture.requests.act.action);
    bench.reset();
    assert.deepEqual(sent, [fixture.requests.act, fixture.requests.reset]);
  });
});
