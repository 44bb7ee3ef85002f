// @ts-check
// The page's own Bokeh document of figures, built from the server's JSON (app/bench/plots.py) and never
// synced: revealing the run frame by frame sends the server nothing.  This module finds the models the page
// drives by their names (plots.py's docstring lists them) and sets what a run, a unit or the projector
// changes on them; the views are built by rows.js.

import {rowsUpTo} from "./buffers.js";
import {axisRanges} from "./ranges.js";

/** @typedef {any} Model  a BokehJS model (the page reads and sets its documented properties) */
/** @typedef {import("./buffers.js").Shown} Shown */

/** The figures' text on a projector and on a desk: read from the back of a room, or beside the inputs. */
export const PRESENTED_FONTS = {title: ["26px", "13px"], label: ["22px", "13px"], ticks: ["20px", "11px"],
  marks: ["20px", "11px"]};
/** A figure's height on a projector [px]: room for its plot inside the large type. */
const PRESENTED_HEIGHT_PX = 230;
/** The ticks a projector's y axes aim at (Bokeh's default is 6): fewer, larger labels that do not touch. */
const PRESENTED_Y_TICKS = 4;
/** Two event marks closer than this share of the time axis's span print their labels over each other. */
const CLOSE_EVENTS_SHARE = 0.04;
/**
 * How far up [px] a crowded event's label is printed above the one before it, and on how many levels, at the
 * desk's size and at the projector's (whose longer labels leave room for two in a plot).
 */
const EVENT_LABEL_LEVELS = {desk: {step: 70, levels: 3}, projector: {step: 110, levels: 2}};
const EVENT_LABEL_BASE_PX = 4;
/** How much higher a phase's label line stands on a projector than the server placed it for the desk. */
const PHASE_LABEL_SCALE = {desk: 1, projector: 2};

/**
 * Where each event's label stands [px above the plot's bottom]: at the foot, but a label that would print
 * over the one before it (its event within `close` [s]) one level higher, round the levels.
 * @param {number[]} times  the events' times, in order [s]
 * @param {number} close  [s]
 * @param {{step: number, levels: number}} spacing
 * @returns {number[]}
 */
export function eventLabelHeights(times, close, spacing = EVENT_LABEL_LEVELS.desk) {
  /** @type {number[]} */
  const levels = [];
  for (let index = 0; index < times.length; index++) {
    const crowded = index > 0 && times[index] - times[index - 1] < close;
    levels.push(crowded ? (levels[index - 1] + 1) % spacing.levels : 0);
  }
  return levels.map((level) => EVENT_LABEL_BASE_PX + level * spacing.step);
}

/** A live line's width [px], on a desk and on a projector; a lesson's line in question is this much thicker. */
const LINE_WIDTHS = {desk: 2, projector: 4, focused: 2};
/** The axes whose labels carry a unit: [catalogue key of the quantity, unit kind]. */
export const AXIS_UNITS = {"speeds-axis": ["page.speed", "speed"], "torques-axis": ["page.torque", "torque"],
  "characteristic-axis": ["page.torque", "torque"]};

export class Figures {
  /** @param {string} spec  the figures as the JSON of a Bokeh document */
  constructor(spec) {
    const {Document} = window.Bokeh.require("document");
    /** @type {Model} */
    this.doc = Document.from_json(JSON.parse(spec));
    const models = [...this.doc.all_models];
    /** @param {string} name */
    const named = (name) => this.doc.get_model_by_name(name);
    this.named = named;
    this.runFigures = models.filter((m) => m.type === "Figure" && m.name !== "characteristic");
    this.characteristic = named("characteristic");
    this.energy = named("energy");
    // What each played figure draws from: a run plot its live and ghost sources, the energy plot its own.
    /** @type {Map<Model, Model[]>} */
    this.played = new Map(this.runFigures.map((figure) => [figure, figure === this.energy ? [named("energy_live")] :
      [named(`live-${figure.name}`), named(`ghost-${figure.name}`)]]));
    this.liveSources = new Set([...this.played.values()].map(([live]) => live));
    this.ghostSources = new Set([...this.played.values()].flatMap(([, ghost]) => (ghost ? [ghost] : [])));
    /** @type {Map<Model, string[]>} */
    this.columns = new Map([...this.played.values()].flat().map((source) => [source, Object.keys(source.data)]));
    this.measured = named("measured");
    this.events = named("events");
    this.plug = named("plug_limit");
    this.trip = named("trip_level");
    this.tripLegend = models.find((m) => m.type === "LegendItem" && m.renderers[0]?.data_source === this.trip);
    this.currentNote = named("current_note");
    this.curve = named("characteristic_curve");
    this.point = named("operating_point");
    this.phases = named("phases");
    this.markLabels = [named("event_labels"), named("phase_labels")];
    this.timeRange = named("time_range");
    this.energyRange = named("energy_time_range");
    this.scaled = models.filter((m) => m.type === "GlyphRenderer" && m.tags.length > 0);
    this.legends = models.filter((m) => m.type === "Legend");
    this.measuredLegend = models.filter((m) => m.type === "LegendItem" && (m.name ?? "").endsWith("-measured"));
    this.measuredRenderers = models.filter((m) => m.type === "GlyphRenderer" && m.data_source === this.measured);
    this.presenting = false;
    this.deskHeights = new Map(this.runFigures.concat(this.characteristic).map((figure) => [figure, figure.height]));
    /** @type {Map<Model, number>} */
    this.deskTicks = new Map();
    this.axes = models.filter((m) => m.type?.endsWith("Axis"));
    /** Each axis's own formatter, while it has the decimal mark's (setDecimalMark). @type {Map<Model, Model>} */
    this.ownTicks = new Map();
    /** Whether the events were last marked for a projector (null: never marked). @type {boolean | null} */
    this.eventsMarkedPresenting = null;
    /** The column a lesson's question is about, drawn on top and thicker (null: none). @type {string | null} */
    this.focus = null;
  }

  /**
   * Write the numbers of the ticks and the tooltips with `mark` for the decimal point: a mark other than the
   * point gives every axis the spec's `decimal_ticks` formatter (app/decimals.py), the point gives each its own
   * back.  A page in English changes nothing.
   * @param {string} mark
   */
  setDecimalMark(mark) {
    const ticks = this.named("decimal_ticks");
    const hover = this.named("hover_numbers");
    if (hover.args.mark !== mark) hover.args = {...hover.args, mark};
    if (mark === "." && this.ownTicks.size === 0) return;
    if (ticks.args.mark !== mark) ticks.args = {...ticks.args, mark};
    for (const axis of this.axes) {
      if (!this.ownTicks.has(axis)) this.ownTicks.set(axis, axis.formatter);
      axis.formatter = mark === "." ? this.ownTicks.get(axis) : ticks;
    }
  }

  /**
   * Scale each line of a unit kind to its unit, and name the unit on its axis.
   * @param {Record<string, string>} units  unit kind -> unit identifier
   * @param {(kind: string, unit: string) => string} axisLabel
   */
  setUnits(units, axisLabel) {
    for (const renderer of this.scaled) {
      const kind = renderer.tags[0];
      const glyph = renderer.glyph;
      glyph.y = {field: glyph.y.field, transform: this.named(`${kind}:${units[kind]}`)};
    }
    for (const [name, [quantity, kind]] of Object.entries(AXIS_UNITS)) {
      this.named(name).axis_label = axisLabel(quantity, units[kind]);
    }
  }

  /**
   * For a projector: only the plots `shown` (none: every plot, as on a desk), large type, thick lines.
   * Returns the figures shown again.
   * @param {string[]} shown
   */
  setPresentation(shown) {
    const on = shown.length > 0;
    const [title, label, ticks, marks] = Object.values(PRESENTED_FONTS).map(([big, small]) => (on ? big : small));
    for (const labels of [...this.markLabels, this.currentNote]) labels.text_font_size = marks;
    const shownAgain = [];
    for (const figure of [...this.runFigures, this.characteristic]) {
      if (figure === this.energy) continue;  // its own button
      const visible = !on || shown.includes(figure.name);
      if (visible && !figure.visible) shownAgain.push(figure);
      this.show(figure, visible);
      figure.title.text_font_size = title;
      figure.height = on ? PRESENTED_HEIGHT_PX : this.deskHeights.get(figure);
      for (const axis of [...figure.left, ...figure.below, ...figure.right]) {
        axis.axis_label_text_font_size = label;
        axis.major_label_text_font_size = ticks;
        axis.axis_line_width = on ? 2 : 1;
      }
      for (const axis of [...figure.left, ...figure.right]) {
        if (!this.deskTicks.has(axis)) this.deskTicks.set(axis, axis.ticker.desired_num_ticks);
        axis.ticker.desired_num_ticks = on ? PRESENTED_Y_TICKS : this.deskTicks.get(axis);
      }
    }
    this.presenting = on;
    this.setLineWidths();
    return shownAgain;
  }

  /**
   * Draw the live line of `column` (a lesson's question is about it) above every other line and thicker, so
   * that none hides it; null: no line stands out.
   * @param {string | null} column
   */
  setFocus(column) {
    this.focus = column;
    for (const figure of this.runFigures) {
      const focused = figure.renderers.filter((/** @type {Model} */ r) => this.isFocused(r));
      if (focused.length === 0) continue;
      figure.renderers = [...figure.renderers.filter((/** @type {Model} */ r) => !focused.includes(r)), ...focused];
    }
    this.setLineWidths();
  }

  /** @param {Model} renderer */
  isFocused(renderer) {
    return this.focus !== null && renderer.name === this.focus && this.liveSources.has(renderer.data_source);
  }

  setLineWidths() {
    const base = this.presenting ? LINE_WIDTHS.projector : LINE_WIDTHS.desk;
    for (const figure of [...this.runFigures, this.characteristic]) {
      for (const renderer of figure.renderers) {
        if (renderer.glyph.type !== "Line" || !this.liveSources.has(renderer.data_source)) continue;
        const width = base + (this.isFocused(renderer) ? LINE_WIDTHS.focused : 0);
        const now = renderer.glyph.line_width;  // a value spec, {value: width}
        if ((now?.value ?? now) !== width) renderer.glyph.line_width = width;
      }
    }
  }

  /**
   * Show or hide a figure with its legend.
   * @param {Model} figure
   * @param {boolean} visible
   */
  show(figure, visible) {
    figure.visible = visible;
    this.named(`${figure.name}-legend-html`).visible = visible;
  }

  /**
   * Set each shown figure's y axes to span its lines (ranges.js), in the units shown: the whole run, so that
   * the axes hold still while it plays, but not past a lesson's `limit`, whose axes would tell what comes.
   * @param {(source: Model) => Shown | null} shownOf  what a played source shows (null: it is not played)
   * @param {number | null} limit  a lesson's [s] (null: none)
   */
  fitRanges(shownOf, limit = null) {
    for (const figure of this.runFigures) {
      if (!figure.visible) continue;  // set when it is shown
      const lines = [];
      for (const renderer of figure.renderers) {
        const field = renderer.glyph?.y?.field;
        if (field === undefined || !renderer.visible || this.outOfRange(renderer)) continue;
        const source = renderer.data_source;
        const played = shownOf(source);
        const values = (played === null ? source.data : played.rows)[field] ?? [];
        // The whole run, but the ghost only as it was shown, and a lesson's run up to its limit.
        let end = played !== null && this.ghostSources.has(source) ? played.count : values.length;
        if (limit !== null && played !== null && this.liveSources.has(source)) {
          end = Math.min(end, rowsUpTo(played.rows.time_s ?? [], limit));
        }
        const factor = renderer.glyph.y.transform ? renderer.glyph.y.transform.compute(1) : 1;
        lines.push({axis: renderer.y_range_name, values, end, factor});
      }
      for (const [axis, range] of axisRanges(lines, figure.tags.includes("from-zero"))) {
        const extra = figure.extra_y_ranges;
        (axis === "default" ? figure.y_range : extra.get?.(axis) ?? extra[axis]).setv(range);
      }
    }
  }

  /**
   * Whether `renderer`'s line is left out of its axis's range: the plug's limit, while a lesson asks about the
   * oil's temperature, whose rise of a few degrees would look flat on an axis that reaches the limit.
   * @param {Model} renderer
   */
  outOfRange(renderer) {
    return renderer.data_source === this.plug && this.focus === "oil_temperature_C";
  }

  /** The figure whose line a lesson's question is about (null: none). */
  focusedFigure() {
    return this.runFigures.find((figure) => figure.visible &&
      figure.renderers.some((/** @type {Model} */ r) => this.isFocused(r))) ?? null;
  }

  /**
   * Mark the run's events shown so far on every run plot; not when they are the ones marked already (five
   * renderers to fill again).
   * @param {number[]} times
   * @param {string[]} labels
   */
  markEvents(times, labels) {
    const shown = this.events.data;
    if (this.eventsMarkedPresenting === this.presenting && times.length === shown.time_s.length &&
        times.every((time, index) => time === shown.time_s[index] && labels[index] === shown.label[index])) return;
    const span = this.timeRange.end - this.timeRange.start;
    const spacing = EVENT_LABEL_LEVELS[this.presenting ? "projector" : "desk"];
    this.eventsMarkedPresenting = this.presenting;
    this.events.data = {time_s: times, label: labels,
      label_y: eventLabelHeights(times, CLOSE_EVENTS_SHARE * span, spacing)};
  }

  /**
   * Shade a lesson's phases (BenchCanvas.phases), their labels' lines spaced for the text's size.
   * @param {Record<string, any[]>} phases
   */
  showPhases(phases) {
    const scale = PHASE_LABEL_SCALE[this.presenting ? "projector" : "desk"];
    this.phases.data = {...phases, label_y: phases.label_y.map((y) => y * scale)};
  }

  /**
   * Overlay a measured recording (the schema's columns, aligned), or clear it with empty columns.  Its dots
   * join the figures with the first recording (plots.py keeps them off): under the live lines.
   * @param {Record<string, ArrayLike<number>>} data
   */
  showMeasured(data) {
    this.measured.data = {...data};
    const any = (data.time_s?.length ?? 0) > 0;
    for (const item of this.measuredLegend) {
      item.visible = any;
      const figure = this.named(item.name.replace(/-measured$/, ""));
      if (!any || figure.renderers.includes(item.renderers[0])) continue;
      const at = figure.renderers.findIndex((/** @type {Model} */ r) => this.liveSources.has(r.data_source));
      figure.renderers = [...figure.renderers.slice(0, at), ...item.renderers, ...figure.renderers.slice(at)];
    }
    for (const renderer of this.measuredRenderers) renderer.visible = any;
  }

  /** @param {number} temperature  the fusible plug's melting point [°C] */
  setPlugLimit(temperature) {
    if (this.plug.data.oil_temperature_C[0] !== temperature) {
      this.plug.data = {time_s: [0, 1e6], oil_temperature_C: [temperature, temperature]};
    }
  }

  /**
   * Draw the overload relay's trip level on the current's plot, with its legend item; null: no relay watches
   * the current, no line.  Returns whether the legend changed.
   * @param {number | null} current  [A]
   */
  setTripLevel(current) {
    const shown = current !== null;
    const now = this.trip.data.motor_current_A;
    if (shown ? now[0] !== current : now.length > 0) {
      this.trip.data = shown ? {time_s: [0, 1e6], motor_current_A: [current, current]} :
        {time_s: [], motor_current_A: []};
    }
    if (this.tripLegend.visible === shown) return false;
    this.tripLegend.visible = shown;
    return true;
  }

  /**
   * Say on the current's plot that the run has no current to draw (the constant-torque motor's), or not.
   * @param {boolean} defined
   */
  setCurrentDefined(defined) {
    if (this.currentNote.visible === defined) this.currentNote.visible = !defined;
  }

  /**
   * The energy plot has a time axis of its own, which follows the others only while it is shown, so that a
   * hidden plot has nothing to redraw.
   */
  followTime() {
    if (this.energy.visible) this.energyRange.setv({start: this.timeRange.start, end: this.timeRange.end});
  }
}
