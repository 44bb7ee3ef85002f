// Feeding the plots' data sources (app/bench/js/sources.js): a source gets the rows shown since it was last
// fed, streamed, or all of them set anew once the rows they came from changed.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {SourceFeed} from "../../app/bench/js/sources.js";

/** A Bokeh ColumnDataSource as far as SourceFeed uses it: its `data`, and `stream`, which records each part. */
function fakeSource() {
  return {
    sets: 0,
    streamed: [],
    _data: {},
    get data() {
      return this._data;
    },
    set data(value) {
      this.sets += 1;
      this._data = value;
    },
    stream(part) {
      this.streamed.push(part);
    },
  };
}

const plain = (part) => Object.fromEntries(Object.entries(part).map(([name, values]) => [name, Array.from(values)]));
const rows = {time_s: Float64Array.of(0, 1, 2, 3), speed: Float64Array.of(10, 11, 12, 13), other: Float64Array.of(9, 9, 9, 9)};

describe("SourceFeed", () => {
  it("sets a source's own columns of the rows shown the first time it is fed", () => {
    const source = fakeSource();
    const feed = new SourceFeed(new Map([[source, ["time_s", "speed"]]]));
    feed.feed(source, {rows, count: 2, version: 1});
    assert.equal(source.sets, 1);
    assert.deepEqual(plain(source.data), {time_s: [0, 1], speed: [10, 11]});
    assert.deepEqual(source.streamed, []);
  });

  it("streams only the rows shown since, while the rows are the same", () => {
    const source = fakeSource();
    const feed = new SourceFeed(new Map([[source, ["speed"]]]));
    feed.feed(source, {rows, count: 2, version: 1});
    feed.feed(source, {rows, count: 4, version: 1});
    assert.equal(source.sets, 1);
    assert.deepEqual(source.streamed.map(plain), [{speed: [12, 13]}]);
  });

  it("leaves a source alone when nothing changed since it was fed", () => {
    const source = fakeSource();
    const feed = new SourceFeed(new Map([[source, ["speed"]]]));
    feed.feed(source, {rows, count: 3, version: 1});
    feed.feed(source, {rows, count: 3, version: 1});
    assert.equal(source.sets, 1);
    assert.deepEqual(source.streamed, []);
  });

  it("sets the rows anew when they changed (a new version) or fewer are shown (a reset)", () => {
    const source = fakeSource();
    const feed = new SourceFeed(new Map([[source, ["speed"]]]));
    feed.feed(source, {rows, count: 3, version: 1});
    feed.feed(source, {rows, count: 1, version: 1});
    assert.deepEqual(plain(source.data), {speed: [10]});
    const other = {speed: Float64Array.of(5, 6, 7)};
    feed.feed(source, {rows: other, count: 3, version: 2});
    assert.deepEqual(plain(source.data), {speed: [5, 6, 7]});
    assert.equal(source.sets, 3);
    assert.deepEqual(source.streamed, []);
  });

  it("keeps each source's progress apart: one fed late catches up on all the rows at once", () => {
    const seen = fakeSource();
    const late = fakeSource();
    const feed = new SourceFeed(new Map([[seen, ["speed"]], [late, ["speed"]]]));
    feed.feed(seen, {rows, count: 2, version: 1});
    feed.feed(seen, {rows, count: 3, version: 1});
    feed.feed(late, {rows, count: 3, version: 1});
    assert.deepEqual(plain(late.data), {speed: [10, 11, 12]});
    assert.deepEqual(late.streamed, []);
  });

  it("gives a column the rows lack no rows, rather than failing", () => {
    const source = fakeSource();
    const feed = new SourceFeed(new Map([[source, ["time_s", "missing"]]]));
    feed.feed(source, {rows, count: 2, version: 1});
    assert.deepEqual(plain(source.data), {time_s: [0, 1], missing: []});
  });
});
