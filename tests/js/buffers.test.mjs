// The run as the page holds it (app/bench/js/buffers.js): which rows a time reaches, the packed run read back,
// and RunRows' bookkeeping of what is received, shown and kept as the ghost.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {EPS, RunRows, rowsUpTo, unpackRun} from "../../app/bench/js/buffers.js";

/** A small seeded generator (mulberry32), so that a failure can be run again. */
function random(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The truth rowsUpTo must match: on sorted times, how many are at or before `time` (within EPS). */
const countUpTo = (times, time) => times.filter((t) => t <= time + EPS).length;

describe("rowsUpTo", () => {
  it("counts the rows at or before a time, as a count over the whole array does, ties and EPS edges included", () => {
    const next = random(20240601);
    for (let trial = 0; trial < 300; trial++) {
      // Times on a coarse grid, so that many are tied; sorted, as a run's are.
      const times = Array.from({length: Math.floor(next() * 12)}, () => Math.floor(next() * 6) * 0.5).sort((a, b) => a - b);
      const sample = times.length > 0 ? times[Math.floor(next() * times.length)] : 0;
      for (const time of [sample, sample - EPS / 2, sample + EPS / 2, sample - 3 * EPS, sample + 3 * EPS, -1, 99]) {
        assert.equal(rowsUpTo(times, time), countUpTo(times, time), `times ${times}, time ${time}`);
        // Counting on from a row already shown never goes back before it.
        const from = Math.floor(next() * (times.length + 1));
        assert.equal(rowsUpTo(times, time, from), Math.max(from, countUpTo(times, time)), `from ${from}`);
      }
    }
  });

  it("takes a time within EPS below a sample as at it, and one further below as before it", () => {
    const times = Float64Array.of(0, 1, 2, 3);
    assert.equal(rowsUpTo(times, 2), 3);
    assert.equal(rowsUpTo(times, 2 - EPS / 2), 3);
    assert.equal(rowsUpTo(times, 2 - 2 * EPS), 2);
    assert.equal(rowsUpTo(times, -2 * EPS), 0);
    // A sample exactly EPS after the time (1 + EPS is a double of its own) is still at it.
    assert.equal(rowsUpTo(Float64Array.of(1, 1 + EPS), 1), 2);
    assert.equal(rowsUpTo(new Float64Array(0), 5), 0);
  });
});

describe("unpackRun", () => {
  // protocol.pack_run concatenates the columns, one after another: time_s, then speed.
  const table = {time_s: [0, 0.5, 1], speed: [10, 20, 30]};
  const packedByHand = [...table.time_s, ...table.speed];

  it("reads each column back from a run packed column after column", () => {
    const columns = unpackRun(Float64Array.from(packedByHand), ["time_s", "speed"], {}, 0);
    assert.deepEqual(Object.keys(columns), ["time_s", "speed"]);
    assert.deepEqual(Array.from(columns.time_s), table.time_s);
    assert.deepEqual(Array.from(columns.speed), table.speed);
  });

  it("views the message's buffer rather than copying it, at the packed array's own offset", () => {
    // The packed rows sit after two other values in their buffer, as in a message holding more than the run.
    const buffer = Float64Array.of(-7, -7, ...packedByHand);
    const packed = buffer.subarray(2);
    const columns = unpackRun(packed, ["time_s", "speed"], {}, 0);
    assert.equal(columns.speed.buffer, buffer.buffer);
    assert.ok(columns.time_s instanceof Float64Array);
    assert.deepEqual(Array.from(columns.time_s), table.time_s);
    buffer[2] = 42; // the first time, seen through the view
    assert.equal(columns.time_s[0], 42);
  });

  it("takes a plain array too, as typed columns", () => {
    const columns = unpackRun(packedByHand, ["time_s", "speed"], {}, 0);
    assert.ok(columns.speed instanceof Float64Array);
    assert.deepEqual(Array.from(columns.speed), table.speed);
  });

  it("puts the first `cut` rows kept before the rows received", () => {
    const kept = {time_s: Float64Array.of(0, 0.5, 9), speed: Float64Array.of(10, 20, 99)};
    const columns = unpackRun([1, 1.5, 30, 40], ["time_s", "speed"], kept, 2);
    assert.deepEqual(Array.from(columns.time_s), [0, 0.5, 1, 1.5]);
    assert.deepEqual(Array.from(columns.speed), [10, 20, 30, 40]);
  });
});

describe("RunRows", () => {
  const names = ["time_s", "speed"];
  /** A run of times `times` whose speed is ten times the time, packed as protocol.pack_run does. */
  const packed = (times) => [...times, ...times.map((t) => 10 * t)];

  it("starts with nothing received or shown", () => {
    const rows = new RunRows();
    assert.equal(rows.lastTime(), 0);
    assert.equal(rows.shownTime(), 0);
    assert.equal(rows.reveal(5), false);
  });

  it("takes a whole run, reveals its rows up to a time, and says when that showed more", () => {
    const rows = new RunRows();
    assert.equal(rows.take(packed([0, 1, 2, 3]), names, null, false), 0);
    assert.equal(rows.length, 4);
    assert.equal(rows.lastTime(), 3);
    assert.equal(rows.reveal(1.5), true);
    assert.equal(rows.shown, 2);
    assert.equal(rows.shownTime(), 1);
    assert.equal(rows.now("speed"), 10);
    assert.equal(rows.reveal(1.9), false, "no row between 1 and 1.9 s");
    assert.equal(rows.reveal(0), false, "a reveal never hides rows");
    assert.equal(rows.shown, 2);
  });

  it("marks each setShown with a new version, so that the sources set their rows anew", () => {
    const rows = new RunRows();
    rows.take(packed([0, 1]), names, null, false);
    const before = rows.live.version;
    rows.setShown(1);
    assert.deepEqual({count: rows.live.count, version: rows.live.version}, {count: 1, version: before + 1});
    assert.equal(rows.live.rows, rows.columns);
  });

  it("keeps the rows up to `keep` and appends the continuation's, returning how many it kept", () => {
    const rows = new RunRows();
    rows.take(packed([0, 1, 2, 3]), names, null, false);
    // The server sends the rows after 1 s (protocol: keep = 1): the row at 1 s is kept, the later ones replaced.
    const cut = rows.take(packed([1.5, 2.5]), names, 1, false);
    assert.equal(cut, 2);
    assert.deepEqual(Array.from(rows.columns.time_s), [0, 1, 1.5, 2.5]);
    assert.deepEqual(Array.from(rows.columns.speed), [0, 10, 15, 25]);
    assert.equal(rows.length, 4);
  });

  it("keeps the run replaced, as far as it was shown, as the ghost when asked to", () => {
    const rows = new RunRows();
    rows.take(packed([0, 1, 2]), names, null, false);
    rows.setShown(2);
    const first = rows.columns;
    rows.take(packed([0, 1]), names, null, true);
    assert.equal(rows.ghost.rows, first);
    assert.equal(rows.ghost.count, 2);
    assert.equal(rows.ghost.version, 1);
    // A run that replaces without a ghost leaves the ghost there was.
    rows.take(packed([0, 5]), names, null, false);
    assert.equal(rows.ghost.rows, first);
    assert.equal(rows.ghost.version, 1);
  });
});
