// @ts-check
// Feeding the plots' data sources from the run's rows: only the plots in view, each by the rows it missed.
//
// Each run plot has its own live and ghost sources (app/bench/plots.py): Bokeh copies and indexes every column
// a source holds for each renderer drawing from it whenever its data change, so a change of the run costs the
// plots on screen, not all of them.  A plot scrolled out of view, hidden or not built yet is left alone, and
// catches up when it comes back.

import {NO_ROWS} from "./buffers.js";

/** @typedef {import("./buffers.js").Shown} Shown */
/**
 * @typedef {object} Source  a Bokeh ColumnDataSource, as far as this module uses it
 * @property {Record<string, ArrayLike<number>>} data
 * @property {(part: Record<string, ArrayLike<number>>) => void} stream
 */

export class SourceFeed {
  /**
   * @param {Map<Source, string[]>} columns  the columns each source holds
   */
  constructor(columns) {
    this.columns = columns;
    /** @type {Map<Source, {version: number | null, count: number}>} */
    this.synced = new Map();
  }

  /**
   * Bring `source` up to `shown`: stream the rows shown since it was last fed, or set them anew once the rows
   * they came from have changed.
   * @param {Source} source
   * @param {Shown} shown
   */
  feed(source, {rows, count, version}) {
    const synced = this.synced.get(source) ?? {version: null, count: 0};
    if (synced.version === version && synced.count === count) return;
    const from = synced.version === version && synced.count < count ? synced.count : 0;
    /** @type {Record<string, Float64Array>} */
    const part = {};
    for (const name of this.columns.get(source) ?? []) part[name] = (rows[name] ?? NO_ROWS).subarray(from, count);
    if (from > 0) source.stream(part);
    else source.data = part;
    this.synced.set(source, {version, count});
  }
}
