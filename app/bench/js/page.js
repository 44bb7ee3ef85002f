// @ts-check
// The bench on the page: its controls, schematic and figures, showing what the player plays.

import {rowsUpTo} from "./buffers.js";
import {drawCharacteristic} from "./characteristic.js";
import {Controls, isPlayKey, isSkipLink, labelControls} from "./controls.js";
import {AXIS_UNITS, Figures} from "./figures.js";
import {drawLegends, toggleLegendItem} from "./legends.js";
import {Rows} from "./rows.js";
import {benchAt, powerFlow, powerLine, Schematic} from "./schematic.js";
import {SourceFeed} from "./sources.js";
import {marked, uploadLabels, Words} from "./words.js";

/** @typedef {any} Model  a BokehJS model, or the bench's Panel component */
/** @typedef {import("./player.js").Player} Player */
/** @typedef {import("./messages").Tables} Tables */
/** @typedef {import("./player.js").Stage} Stage */

/** The characteristic and the power line are drawn at most this often while playing [ms]. */
const CHARACTERISTIC_EVERY_MS = 100;

/** A plot a lesson asks about whose foot is above this share of the view's height is brought down to its foot. */
const FOCUS_AT_FOOT = 0.9;

/** @implements {Stage} */
export class BenchPage {
  /**
   * @param {Model} model  the bench's component (BenchCanvas)
   * @param {HTMLElement} el
   * @param {Player} player
   */
  constructor(model, el, player) {
    this.model = model;
    this.el = el;
    this.player = player;
    /** @type {Tables} */
    this.tables = model.tables;
    this.words = new Words(model);
    const say = this.say;
    this.controls = new Controls(el, {play: () => player.play(), pause: () => player.pause(),
      reset: () => player.reset(), energy: () => this.toggleEnergy(),
      act: (action) => player.act(/** @type {import("./messages").Action} */ (action))},
    this.tables.actions, model.schematic, say);
    this.schematic = new Schematic(this.controls.schematic, this.controls.statusLine);
    // The figures get their words, units, layout and data before their views exist: each of those set on a shown
    // figure lays out and paints the page again (a legend's text alone cost 180 ms of a page's load).
    this.figures = new Figures(model.spec);
    const figures = this.figures;
    this.feed = new SourceFeed(figures.columns);
    this.rows = new Rows(figures.doc, new Set([...figures.runFigures, figures.characteristic]),
      (figure) => this.catchUp(figure), (row, view) => this.built(row, view));
    this.lastCharacteristic = -Infinity;
    figures.timeRange.change.connect(() => figures.followTime());
    this.words.remember(figures.doc.all_models, Object.keys(AXIS_UNITS), this.controls.schematic);
    this.onKey = (/** @type {KeyboardEvent} */ event) => {
      if (!isPlayKey(event)) return;
      event.preventDefault();
      player.toggle();
    };
    this.onSkip = (/** @type {MouseEvent} */ event) => {
      if (!isSkipLink(event)) return;
      event.preventDefault();
      this.controls.play.focus();
    };
  }

  /** @type {import("./schematic.js").Say} */
  say = (text, values) => this.words.say(text, values);

  async start() {
    // The figures arrive in English, the bar's buttons in the page's language already.
    if (Object.keys(this.model.words).length > 0) this.applyWords();
    else this.labelControls();
    this.showMeasured();
    this.player.stage = this;
    this.takeRun();
    this.setLimit(this.model.limit);
    this.setFocus();
    this.setUnits();
    this.setPresentation();
    document.addEventListener("click", this.onSkip);
    await this.rows.build(this.controls.plots);
    document.addEventListener("keydown", this.onKey);
  }

  takeRun() {
    const {model} = this;
    this.player.take(model.directive, model.run.data.packed, this.tables.columns);
  }

  // --- what the player calls ---------------------------------------------------------------------------

  shownChanged() {
    for (const [figure, sources] of this.figures.played) {
      if (this.rows.inView(figure)) for (const source of sources) this.feedSource(source);
    }
  }

  runArrived() {
    const {player, figures} = this;
    const directive = /** @type {import("./messages").RunDirective} */ (player.directive);
    figures.setPlugLimit(directive.plug_temperature);
    if (figures.setTripLevel(directive.trip_current)) this.drawLegends();
    figures.setCurrentDefined(directive.current_defined);
    figures.timeRange.end = player.manual ? Math.max(30, player.clock.t + 30) : player.end;
    this.fitRanges();
    this.draw(performance.now(), true);
  }

  /** @param {number} time */
  follow(time) {
    const range = this.figures.timeRange;
    if (time > range.end - 2) range.end = time + 30;
  }

  /**
   * @param {number} now  wall-clock [ms]
   * @param {boolean} [force]  every part, now, not only what a frame shows
   */
  draw(now, force = false) {
    const {player} = this;
    const {clock} = player;
    const title = player.directive?.title ?? "";
    const {mark} = this.words;
    const total = player.manual ? "" : ` ${this.say("page.of")} ${marked(String(+player.end.toFixed(6)), mark)} s`;
    this.controls.showClock(this.say(`page.statuses.${clock.status}`),
      `t = ${marked(clock.t.toFixed(2), mark)} s${total} · ${title ? this.say(title) : ""}`);
    this.revealEvents(force);
    if (player.run.length === 0) return;
    const run = player.run;
    const fill = run.shown > 0 ? run.now("fill") : 0;
    this.schematic.draw(this.benchNow(), fill, player.directive?.brake_setting ?? 0, this.say, mark);
    if (force || now - this.lastCharacteristic > CHARACTERISTIC_EVERY_MS) {
      this.drawCharacteristic();
      if (run.shown > 0) {
        this.controls.powerLine.textContent = powerLine(powerFlow(run.columns, run.shown - 1), this.say, mark);
      }
      this.lastCharacteristic = now;
    }
  }

  // --- the figures -------------------------------------------------------------------------------------

  /** @param {Model} source */
  shownOf(source) {
    const {run} = this.player;
    if (this.figures.liveSources.has(source)) return run.live;
    if (this.figures.ghostSources.has(source)) return run.ghost;
    return null;
  }

  /** @param {Model} source  a played source */
  feedSource(source) {
    const shown = this.shownOf(source);
    if (shown !== null) this.feed.feed(source, shown);
  }

  /**
   * A figure back in view gets what it missed meanwhile.
   * @param {Model} figure
   */
  catchUp(figure) {
    if (!this.rows.inView(figure)) return;
    for (const source of this.figures.played.get(figure) ?? []) this.feedSource(source);
    if (figure === this.figures.characteristic) this.drawCharacteristic();
  }

  /**
   * @param {Model} row
   * @param {any} view
   */
  built(row, view) {
    const legend = this.figures.legends.find((legend) => `${legend.name}-html` === row.name);
    if (legend) view.el.addEventListener("click", (/** @type {Event} */ event) => toggleLegendItem(legend, event));
  }

  fitRanges() {
    this.figures.fitRanges((source) => this.shownOf(source), this.player.limit);
  }

  benchNow() {
    const {player} = this;
    return benchAt(this.model.run_events.data, player.clock.t, player.directive?.initial ?? {});
  }

  /** @param {boolean} force  mark them anew, not only when more are shown */
  revealEvents(force) {
    const {run, clock} = this.player;
    const events = this.model.run_events.data;
    const count = rowsUpTo(events.time_s, Math.max(run.shownTime(), clock.t));
    if (!force && count === this.figures.events.data.time_s.length) return;
    // A setting's changes keep their identifiers, their numbers take the page's decimal mark.
    const {mark} = this.words;
    const labels = Array.from(events.word).slice(0, count).map((/** @type {string} */ key, index) =>
      this.say(key, {changes: String(events.changes[index]).replace(/(\d)\.(\d)/g, `$1${mark}$2`)}));
    this.figures.markEvents(Array.from(events.time_s).slice(0, count), labels);
  }

  drawCharacteristic() {
    const {run, directive} = this.player;
    const figure = this.figures.characteristic;
    if (run.shown === 0 || directive === null || !this.rows.inView(figure)) return;  // drawn once in view
    drawCharacteristic({figure, curve: this.figures.curve, point: this.figures.point}, this.model.characteristic.data,
      directive, {pump: run.now("pump_speed_rpm"), slip: run.now("slip"), torque: run.now("fluid_torque_Nm")},
      this.say);
  }

  drawLegends() {
    drawLegends(this.figures.legends, this.figures.named, this.model.present.length > 0 ? 24 : 12);
  }

  /**
   * A lesson's limit (app/lessons/state.py's ``limit``): the run is not revealed past its open question.
   * @param {number | null} limit  [s]
   */
  setLimit(limit) {
    this.player.setLimit(limit);
    this.controls.lessonWaits(limit !== null);
    this.controls.showNotice("");
    this.fitRanges();
  }

  /** A lesson's question is about this column's line (BenchCanvas.focus; "": none). */
  setFocus() {
    this.figures.setFocus(this.model.focus || null);
    this.fitRanges();
  }

  /**
   * Bring the plot a lesson asks about into view, at the view's foot: the lesson's panel, docked at the top
   * (app/lessons/view.py), holds the question above it.  After the next layout: the panel's new text, which
   * came just before, may have moved the plot.
   */
  showFocus() {
    requestAnimationFrame(() => this.bringFocusIntoView());
  }

  bringFocusIntoView() {
    const figure = this.figures.focusedFigure();
    const holder = figure === null ? undefined : this.rows.holder(figure);
    if (holder === undefined) return;
    const {bottom} = holder.getBoundingClientRect();
    if (bottom > innerHeight || bottom < FOCUS_AT_FOOT * innerHeight) holder.scrollIntoView({block: "end"});
  }

  refused() {
    this.controls.showNotice(this.say("page.lesson_first"));
  }

  setUnits() {
    this.figures.setUnits(this.model.units, (quantity, unit) => `${this.say(quantity)} [${this.say(`page.units.${unit}`)}]`);
    this.fitRanges();
  }

  setPresentation() {
    const shown = this.model.present;
    this.el.classList.toggle("presenting", shown.length > 0);
    // Should the viewport not have seen them hidden, it will not report them shown again.
    for (const figure of this.figures.setPresentation(shown)) this.catchUp(figure);
    // The marks' labels are spaced for their size.
    this.showPhases();
    this.revealEvents(true);
    this.drawLegends();
    this.fitRanges();
  }

  toggleEnergy() {
    // Hidden until asked for: a figure not shown costs no repaint when a run changes.
    const shown = this.controls.toggleEnergy();
    this.figures.show(this.figures.energy, shown);
    if (shown) {
      this.shownChanged();
      this.figures.followTime();
      this.fitRanges();
      // It sits below the other plots: brought to where the eye is, or the button would seem to do nothing.
      this.rows.holder(this.figures.named("energy-legend-html"))?.scrollIntoView({block: "start"});
    }
  }

  showMeasured() {
    this.figures.showMeasured(this.model.measured.data);
    this.fitRanges();
    this.drawLegends();
  }

  showPhases() {
    this.figures.showPhases(this.model.phases);
  }

  applyWords() {
    this.words.apply(this.el);
    this.figures.setDecimalMark(this.words.mark);
    this.labelUpload();
    this.controls.relabel(this.say);
    this.schematic.forget();
    this.labelControls();
    this.drawLegends();
    this.setUnits();
    this.draw(performance.now(), true);
  }

  /**
   * The upload's words in the page's language: FilePond's page-wide options (FilePond.setOptions, which also
   * words a pond made already), which Panel's FileDropper, setting none of them, takes.  Once FilePond is in
   * the page (loader.js), and again with each new language.
   */
  labelUpload() {
    const pond = window.FilePond;
    if (!pond?.setOptions) return;
    // The validation plugins' labels are options only once registered: before Panel registers them (again,
    // which FilePond ignores) as its pond is made.
    for (const plugin of [window.FilePondPluginFileValidateType, window.FilePondPluginFileValidateSize]) {
      if (plugin) pond.registerPlugin(plugin);
    }
    pond.setOptions(uploadLabels(this.model.words, this.words.mark));
  }

  labelControls() {
    // The sidebar may render after this view: once more then.
    labelControls(document);
    if (this.controlsLabelled) return;
    this.controlsLabelled = true;
    setTimeout(() => this.labelControls(), 1000);
  }

  stop() {
    document.removeEventListener("keydown", this.onKey);
    document.removeEventListener("click", this.onSkip);
    this.rows.stop();
  }
}
