// @ts-check
// The run as the page holds it: the rows the server sent, unpacked, how many of them are shown, and the ghost
// (the run it replaced, as far as it was shown).

/** A time [s] within this of a sample's counts as at it. */
export const EPS = 1e-9;
export const NO_ROWS = new Float64Array(0);

/** @typedef {Record<string, Float64Array>} Columns */
/** @typedef {{rows: Columns, count: number, version: number}} Shown  the first `count` of `rows`, which stay
 * theirs while `version` does */

/**
 * How many rows of `times` are at or before `time` [s], counting on from row `from`.
 * @param {ArrayLike<number>} times
 * @param {number} time
 * @param {number} [from]
 */
export function rowsUpTo(times, time, from = 0) {
  let index = from;
  while (index < times.length && times[index] <= time + EPS) index++;
  return index;
}

/**
 * @param {Float64Array} head
 * @param {Float64Array} tail
 */
function joined(head, tail) {
  const column = new Float64Array(head.length + tail.length);
  column.set(head);
  column.set(tail, head.length);
  return column;
}

/**
 * The columns `names` of a packed run (``protocol.pack_run``: one column after another), after the first
 * `cut` rows of `kept`.  Typed views of the message's buffer, not copies: Bokeh looks through every element of
 * a plain array for models whenever a source's data change, and skips typed ones (1.4 ms of a change).
 * @param {ArrayLike<number>} packed
 * @param {string[]} names
 * @param {Columns} kept
 * @param {number} cut
 * @returns {Columns}
 */
export function unpackRun(packed, names, kept, cut) {
  // A plain view: Bokeh's own typed arrays (its NDArray) build their slices as NDArrays of the whole buffer.
  const rows = packed instanceof Float64Array ? new Float64Array(packed.buffer, packed.byteOffset, packed.length) :
    Float64Array.from(packed);
  const count = rows.length / names.length;
  /** @type {Columns} */
  const columns = {};
  names.forEach((name, index) => {
    const values = rows.subarray(index * count, (index + 1) * count);
    columns[name] = cut === 0 ? values : joined(kept[name].subarray(0, cut), values);
  });
  return columns;
}

export class RunRows {
  constructor() {
    /** @type {Columns} */
    this.columns = {};
    this.length = 0;
    this.shown = 0;
    this.version = 0;
    /** @type {Shown} */
    this.ghost = {rows: {}, count: 0, version: 0};
  }

  /**
   * Take a run: the rows after `keep` [s] (null: all of them) follow those kept.  Returns how many were kept.
   * @param {ArrayLike<number>} packed
   * @param {string[]} names
   * @param {number | null} keep
   * @param {boolean} ghost  whether the run replaced stays as the ghost
   */
  take(packed, names, keep, ghost) {
    if (keep === null && ghost) this.keepAsGhost();
    const cut = keep === null ? 0 : rowsUpTo(this.columns.time_s ?? NO_ROWS, keep);
    this.columns = unpackRun(packed, names, this.columns, cut);
    this.length = this.columns.time_s.length;
    return cut;
  }

  keepAsGhost() {
    // The run as it was shown: its rows are here already (a new run comes in a buffer of its own).
    this.ghost = {rows: this.columns, count: this.shown, version: this.ghost.version + 1};
  }

  /** @param {number} count */
  setShown(count) {
    this.shown = count;
    this.version += 1;
  }

  /**
   * Show the rows up to `time` [s]; whether that showed more.
   * @param {number} time
   */
  reveal(time) {
    const count = rowsUpTo(this.columns.time_s ?? NO_ROWS, time, this.shown);
    if (count <= this.shown) return false;
    this.shown = count;
    return true;
  }

  /** @returns {Shown} */
  get live() {
    return {rows: this.columns, count: this.shown, version: this.version};
  }

  /** The time of the last row received [s] (0 without any). */
  lastTime() {
    return this.length > 0 ? this.columns.time_s[this.length - 1] : 0;
  }

  /** The time of the last row shown [s] (0 without any). */
  shownTime() {
    return this.shown > 0 ? this.columns.time_s[this.shown - 1] : 0;
  }

  /**
   * The value of `column` in the last row shown.
   * @param {string} column
   */
  now(column) {
    return this.columns[column][this.shown - 1];
  }
}
