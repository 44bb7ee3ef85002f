// @ts-check
// The y ranges of a figure, set once per run (and at each of a lesson's stops) from every line it shows (the whole run's, shown or still to
// come, the ghost's as it was shown, and the recording's), so that the curves grow into a still frame and no
// frame of the playback pays for auto-ranging and new tick labels.

/** The share of an axis's span left free above and below its lines. */
export const PAD = 0.05;
/** Lines that span less than this share of their size are flat: rounding, not a change (a lesson's start). */
export const FLAT = 1e-6;

/**
 * @typedef {object} Line
 * @property {string} axis  the name of its y range ("default", or an extra range's)
 * @property {ArrayLike<number>} values  in the schema's unit
 * @property {number} end  how many of `values` count
 * @property {number} factor  from the schema's unit to the unit shown
 */

/**
 * The range of each axis over its `lines`, padded; an axis of a stacked figure (`fromZero`) reaches zero,
 * since its areas rise from it.  An axis with no finite value gets none.
 * @param {Line[]} lines
 * @param {boolean} fromZero
 * @returns {Map<string, {start: number, end: number}>}
 */
export function axisRanges(lines, fromZero) {
  /** @type {Map<string, [number, number]>} */
  const bounds = new Map();
  for (const {axis, values, end, factor} of lines) {
    let [min, max] = bounds.get(axis) ?? [Infinity, -Infinity];
    for (let row = 0; row < Math.min(end, values.length); row++) {
      const value = values[row];
      if (Number.isFinite(value)) {
        min = Math.min(min, value * factor);
        max = Math.max(max, value * factor);
      }
    }
    bounds.set(axis, [min, max]);
  }
  const ranges = new Map();
  for (const [axis, [lowest, max]] of bounds) {
    const min = fromZero ? Math.min(0, lowest) : lowest;
    if (!(min <= max)) continue;
    const size = Math.max(1, Math.abs(max));
    const pad = max - min > FLAT * size ? PAD * (max - min) : size * PAD;
    ranges.set(axis, {start: min - pad, end: max + pad});
  }
  return ranges;
}
