// app/bench/js/loader.js
var Loader = class {
  /**
   * @param {Document} doc  where the scripts and styles go (its head)
   * @param {(request: Loaded) => void} send  tells the server
   */
  constructor(doc, send) {
    this.doc = doc;
    this.send = send;
    this.started = /* @__PURE__ */ new Set();
  }
  /**
   * Load each extension of `extensions` not loaded or loading yet.  One that fails may be asked for again.
   * @param {Record<string, ExtensionFiles>} extensions
   */
  want(extensions) {
    for (const [name, files] of Object.entries(extensions)) {
      if (this.started.has(name)) continue;
      this.started.add(name);
      this.load(files).then(
        () => this.send({ kind: "loaded", name: (
          /** @type {Loaded["name"]} */
          name
        ), failed: null }),
        (url) => {
          this.started.delete(name);
          this.send({ kind: "loaded", name: (
            /** @type {Loaded["name"]} */
            name
          ), failed: url });
        }
      );
    }
  }
  /**
   * Resolves once every file is in; rejects with the URL of the first that is not.
   * @param {ExtensionFiles} files
   */
  async load({ scripts, styles }) {
    await Promise.all(styles.map((url) => this.add("link", { rel: "stylesheet", href: url }, url)));
    for (const url of scripts) await this.add("script", { src: url }, url);
  }
  /**
   * @param {"link" | "script"} tag
   * @param {Record<string, string>} attributes
   * @param {string} url
   * @returns {Promise<void>}
   */
  add(tag, attributes, url) {
    return new Promise((resolve, reject) => {
      const element2 = this.doc.createElement(tag);
      for (const [name, value] of Object.entries(attributes)) element2.setAttribute(name, value);
      element2.addEventListener("load", () => resolve());
      element2.addEventListener("error", () => reject(url));
      this.doc.head.append(element2);
    });
  }
};

// app/bench/js/buffers.js
var EPS = 1e-9;
var NO_ROWS = new Float64Array(0);
function rowsUpTo(times, time, from = 0) {
  let index = from;
  while (index < times.length && times[index] <= time + EPS) index++;
  return index;
}
function joined(head, tail) {
  const column = new Float64Array(head.length + tail.length);
  column.set(head);
  column.set(tail, head.length);
  return column;
}
function unpackRun(packed, names, kept, cut) {
  const rows = packed instanceof Float64Array ? new Float64Array(packed.buffer, packed.byteOffset, packed.length) : Float64Array.from(packed);
  const count = rows.length / names.length;
  const columns = {};
  names.forEach((name, index) => {
    const values = rows.subarray(index * count, (index + 1) * count);
    columns[name] = cut === 0 ? values : joined(kept[name].subarray(0, cut), values);
  });
  return columns;
}
var RunRows = class {
  constructor() {
    this.columns = {};
    this.length = 0;
    this.shown = 0;
    this.version = 0;
    this.ghost = { rows: {}, count: 0, version: 0 };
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
    this.ghost = { rows: this.columns, count: this.shown, version: this.ghost.version + 1 };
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
    return { rows: this.columns, count: this.shown, version: this.version };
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
};

// app/bench/js/characteristic.js
function curveAt(reference, pumpSpeed, referenceSpeed) {
  const scale = (pumpSpeed / referenceSpeed) ** 2;
  return {
    slip: reference.slip,
    torque_Nm: Array.from(reference.torque_Nm, (torque) => torque * scale),
    compared_torque_Nm: Array.from(reference.compared_torque_Nm, (torque) => torque * scale)
  };
}
function drawCharacteristic(plot, reference, directive, now, say) {
  plot.curve.data = curveAt(reference, now.pump, directive.characteristic_speed);
  plot.point.data = { slip: [Number.isNaN(now.slip) ? 1 : now.slip], torque_Nm: [now.torque] };
  const [chosen, compared] = directive.characteristic_names;
  const names = chosen ? say("page.characteristic_names", { chosen, compared }) : "";
  const title = say("page.characteristic_title", { speed: now.pump.toFixed(0) }) + names;
  if (plot.figure.title.text !== title) plot.figure.title.text = title;
}

// app/bench/js/controls.js
var STYLE = `
  .bench-bar { display: flex; flex-wrap: wrap; gap: 6px; align-items: center; margin: 4px 0; }
  .bench-bar button { font: inherit; padding: 4px 12px; border-radius: 4px; border: 1px solid #888;
                      background: #f4f4f4; cursor: pointer; }
  .bench-bar button.play { background: #2e7d32; color: #fff; border-color: #2e7d32; }
  .bench-bar button.pause { background: #f0ad4e; border-color: #d08a2a; }
  .bench-bar button.bench { background: #1565c0; color: #fff; border-color: #1565c0; }
  .bench-bar button[aria-pressed="true"] { background: #555; color: #fff; }
  .bench-clock { margin-left: 8px; }
  .bench-notice { margin: 2px 0; color: #8a4b00; font-weight: bold; }
  .bench-notice:empty { display: none; }
  .bench-bar button:disabled { opacity: 0.5; cursor: not-allowed; }
  .bench-status { margin: 2px 0 6px 0; color: #333; }
  .bench-schematic svg { width: 100%; height: auto; max-height: 160px; }
  .presenting .bench-status, .presenting .bench-clock, .presenting .bench-notice { font-size: 24px; color: #000; }
  .presenting .bench-bar button { font-size: 24px; padding: 4px 14px; }
  .presenting .bench-schematic svg { max-height: min(21vw, calc(18vh + 60px)); }
  .presenting .bench-schematic text { font-size: var(--schematic-text, 15px); }
`;
var PRESENTED_SCHEMATIC_TEXT_PX = 20.5;
var PRESENTED_SCHEMATIC_TEXT_UNITS = 15;
function schematicTextUnits(box, view, px) {
  const scale = Math.min(box.width / view.width, box.height / view.height);
  return scale > 0 ? Math.max(PRESENTED_SCHEMATIC_TEXT_UNITS, px / scale) : PRESENTED_SCHEMATIC_TEXT_UNITS;
}
function bar(buttons, say) {
  const row = document.createElement("div");
  row.className = "bench-bar";
  for (const [key, kind, action] of buttons) {
    const button = document.createElement("button");
    button.type = "button";
    button.dataset.word = key;
    button.textContent = say(key);
    if (kind) button.className = kind;
    button.addEventListener("click", action);
    row.appendChild(button);
  }
  return row;
}
function element(tag, className) {
  const node = document.createElement(tag);
  node.className = className;
  return node;
}
var Controls = class {
  /**
   * Build the controls into `el`, followed by the element the plots go in (`plots`).
   * @param {HTMLElement} el
   * @param {{play: () => void, pause: () => void, reset: () => void, energy: () => void,
   *          act: (action: string) => void}} on  what the buttons do
   * @param {string[]} actions  the bench buttons' actions, in their order
   * @param {string} schematic  the SVG of the bench
   * @param {Say} say
   */
  constructor(el, on, actions, schematic, say) {
    const style = document.createElement("style");
    style.textContent = STYLE;
    const playback = bar([
      ["page.play", "play", on.play],
      ["page.pause", "pause", on.pause],
      ["page.reset", "", on.reset],
      ["page.energy_plot", "", on.energy]
    ], say);
    this.energyButton = /** @type {HTMLElement} */
    playback.lastChild;
    this.play = /** @type {HTMLElement} */
    playback.firstChild;
    this.energyButton.setAttribute("aria-pressed", "false");
    this.clock = element("span", "bench-clock");
    playback.appendChild(this.clock);
    const bench = bar(actions.map((action) => [`page.actions.${action}`, "bench", () => on.act(action)]), say);
    bench.setAttribute("role", "group");
    this.benchGroup = bench;
    this.schematic = element("div", "bench-schematic");
    this.schematic.innerHTML = schematic;
    const svg = (
      /** @type {SVGSVGElement | null} */
      this.schematic.querySelector("svg")
    );
    if (svg) {
      new ResizeObserver(() => this.schematic.style.setProperty(
        "--schematic-text",
        `${schematicTextUnits(svg.getBoundingClientRect(), svg.viewBox.baseVal, PRESENTED_SCHEMATIC_TEXT_PX).toFixed(1)}px`
      )).observe(svg);
    }
    this.notice = element("p", "bench-notice");
    this.notice.setAttribute("role", "status");
    this.statusLine = element("p", "bench-status");
    this.statusLine.setAttribute("aria-live", "polite");
    this.powerLine = element("p", "bench-status bench-power");
    this.plots = element("div", "bench-plots");
    el.append(style, playback, bench, this.notice, this.schematic, this.statusLine, this.powerLine, this.plots);
    this.shownClock = null;
    this.relabel(say);
  }
  /**
   * What the bar says that is not a button's text, in the page's language.
   * @param {Say} say
   */
  relabel(say) {
    this.benchGroup.setAttribute("aria-label", say("page.bench"));
    this.shownClock = null;
  }
  /**
   * A lesson's question is open: the bench buttons wait for it; or it is answered (false).
   * @param {boolean} waiting
   */
  lessonWaits(waiting) {
    for (const button of this.benchGroup.querySelectorAll("button")) button.disabled = waiting;
  }
  /** @param {string} text  what the page says of what it refused ("": nothing) */
  showNotice(text) {
    this.notice.textContent = text;
  }
  get energyShown() {
    return this.energyButton.getAttribute("aria-pressed") === "true";
  }
  /** Press or release the energy plot's button; whether it is now pressed. */
  toggleEnergy() {
    const shown = !this.energyShown;
    this.energyButton.setAttribute("aria-pressed", String(shown));
    return shown;
  }
  /**
   * The clock: the playback's status in bold, then the time, the run's length and its title.
   * @param {string} status
   * @param {string} rest
   */
  showClock(status, rest) {
    const clock = `${status}|${rest}`;
    if (clock === this.shownClock) return;
    this.shownClock = clock;
    const strong = document.createElement("strong");
    strong.textContent = status;
    this.clock.replaceChildren(strong, ` \xB7 ${rest}`);
  }
};
function labelControls(root) {
  for (const host of root.querySelectorAll("*")) {
    if (!host.shadowRoot) continue;
    const title = host.shadowRoot.querySelector(".bk-slider-title");
    const handle = host.shadowRoot.querySelector(".noUi-handle");
    if (title && handle) handle.setAttribute("aria-label", (title.textContent ?? "").trim());
    for (const button of host.shadowRoot.querySelectorAll("button.bk-spin-btn")) {
      button.setAttribute("tabindex", "-1");
      button.setAttribute("aria-hidden", "true");
    }
    labelControls(host.shadowRoot);
  }
}
function isPlayKey(event) {
  if (event.key !== " " || event.repeat || event.ctrlKey || event.altKey || event.metaKey) return false;
  const target = event.composedPath()[0];
  return !(target instanceof HTMLElement && (target.isContentEditable || target.closest("[role=slider]") || ["INPUT", "TEXTAREA", "SELECT", "BUTTON"].includes(target.tagName)));
}
function isSkipLink(event) {
  const target = event.composedPath()[0];
  return target instanceof Element && target.closest("a.bench-skip") !== null;
}

// app/bench/js/ranges.js
var PAD = 0.05;
var FLAT = 1e-6;
function axisRanges(lines, fromZero) {
  const bounds = /* @__PURE__ */ new Map();
  for (const { axis, values, end, factor } of lines) {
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
  const ranges = /* @__PURE__ */ new Map();
  for (const [axis, [lowest, max]] of bounds) {
    const min = fromZero ? Math.min(0, lowest) : lowest;
    if (!(min <= max)) continue;
    const size = Math.max(1, Math.abs(max));
    const pad = max - min > FLAT * size ? PAD * (max - min) : size * PAD;
    ranges.set(axis, { start: min - pad, end: max + pad });
  }
  return ranges;
}

// app/bench/js/figures.js
var PRESENTED_FONTS = {
  title: ["26px", "13px"],
  label: ["22px", "13px"],
  ticks: ["20px", "11px"],
  marks: ["20px", "11px"]
};
var PRESENTED_HEIGHT_PX = 230;
var PRESENTED_Y_TICKS = 4;
var CLOSE_EVENTS_SHARE = 0.04;
var EVENT_LABEL_LEVELS = { desk: { step: 70, levels: 3 }, projector: { step: 110, levels: 2 } };
var EVENT_LABEL_BASE_PX = 4;
var PHASE_LABEL_SCALE = { desk: 1, projector: 2 };
function eventLabelHeights(times, close, spacing = EVENT_LABEL_LEVELS.desk) {
  const levels = [];
  for (let index = 0; index < times.length; index++) {
    const crowded = index > 0 && times[index] - times[index - 1] < close;
    levels.push(crowded ? (levels[index - 1] + 1) % spacing.levels : 0);
  }
  return levels.map((level) => EVENT_LABEL_BASE_PX + level * spacing.step);
}
var LINE_WIDTHS = { desk: 2, projector: 4, focused: 2 };
var AXIS_UNITS = {
  "speeds-axis": ["page.speed", "speed"],
  "torques-axis": ["page.torque", "torque"],
  "characteristic-axis": ["page.torque", "torque"]
};
var Figures = class {
  /** @param {string} spec  the figures as the JSON of a Bokeh document */
  constructor(spec) {
    const { Document } = window.Bokeh.require("document");
    this.doc = Document.from_json(JSON.parse(spec));
    const models = [...this.doc.all_models];
    const named = (name) => this.doc.get_model_by_name(name);
    this.named = named;
    this.runFigures = models.filter((m) => m.type === "Figure" && m.name !== "characteristic");
    this.characteristic = named("characteristic");
    this.energy = named("energy");
    this.played = new Map(this.runFigures.map((figure) => [figure, figure === this.energy ? [named("energy_live")] : [named(`live-${figure.name}`), named(`ghost-${figure.name}`)]]));
    this.liveSources = new Set([...this.played.values()].map(([live]) => live));
    this.ghostSources = new Set([...this.played.values()].flatMap(([, ghost]) => ghost ? [ghost] : []));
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
    this.deskTicks = /* @__PURE__ */ new Map();
    this.axes = models.filter((m) => m.type?.endsWith("Axis"));
    this.ownTicks = /* @__PURE__ */ new Map();
    this.eventsMarkedPresenting = null;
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
    if (hover.args.mark !== mark) hover.args = { ...hover.args, mark };
    if (mark === "." && this.ownTicks.size === 0) return;
    if (ticks.args.mark !== mark) ticks.args = { ...ticks.args, mark };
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
      glyph.y = { field: glyph.y.field, transform: this.named(`${kind}:${units[kind]}`) };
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
    const [title, label, ticks, marks] = Object.values(PRESENTED_FONTS).map(([big, small]) => on ? big : small);
    for (const labels of [...this.markLabels, this.currentNote]) labels.text_font_size = marks;
    const shownAgain = [];
    for (const figure of [...this.runFigures, this.characteristic]) {
      if (figure === this.energy) continue;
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
      const focused = figure.renderers.filter((r) => this.isFocused(r));
      if (focused.length === 0) continue;
      figure.renderers = [...figure.renderers.filter((r) => !focused.includes(r)), ...focused];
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
        const now = renderer.glyph.line_width;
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
      if (!figure.visible) continue;
      const lines = [];
      for (const renderer of figure.renderers) {
        const field = renderer.glyph?.y?.field;
        if (field === void 0 || !renderer.visible || this.outOfRange(renderer)) continue;
        const source = renderer.data_source;
        const played = shownOf(source);
        const values = (played === null ? source.data : played.rows)[field] ?? [];
        let end = played !== null && this.ghostSources.has(source) ? played.count : values.length;
        if (limit !== null && played !== null && this.liveSources.has(source)) {
          end = Math.min(end, rowsUpTo(played.rows.time_s ?? [], limit));
        }
        const factor = renderer.glyph.y.transform ? renderer.glyph.y.transform.compute(1) : 1;
        lines.push({ axis: renderer.y_range_name, values, end, factor });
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
    return this.runFigures.find((figure) => figure.visible && figure.renderers.some((r) => this.isFocused(r))) ?? null;
  }
  /**
   * Mark the run's events shown so far on every run plot; not when they are the ones marked already (five
   * renderers to fill again).
   * @param {number[]} times
   * @param {string[]} labels
   */
  markEvents(times, labels) {
    const shown = this.events.data;
    if (this.eventsMarkedPresenting === this.presenting && times.length === shown.time_s.length && times.every((time, index) => time === shown.time_s[index] && labels[index] === shown.label[index])) return;
    const span = this.timeRange.end - this.timeRange.start;
    const spacing = EVENT_LABEL_LEVELS[this.presenting ? "projector" : "desk"];
    this.eventsMarkedPresenting = this.presenting;
    this.events.data = {
      time_s: times,
      label: labels,
      label_y: eventLabelHeights(times, CLOSE_EVENTS_SHARE * span, spacing)
    };
  }
  /**
   * Shade a lesson's phases (BenchCanvas.phases), their labels' lines spaced for the text's size.
   * @param {Record<string, any[]>} phases
   */
  showPhases(phases) {
    const scale = PHASE_LABEL_SCALE[this.presenting ? "projector" : "desk"];
    this.phases.data = { ...phases, label_y: phases.label_y.map((y) => y * scale) };
  }
  /**
   * Overlay a measured recording (the schema's columns, aligned), or clear it with empty columns.  Its dots
   * join the figures with the first recording (plots.py keeps them off): under the live lines.
   * @param {Record<string, ArrayLike<number>>} data
   */
  showMeasured(data) {
    this.measured.data = { ...data };
    const any = (data.time_s?.length ?? 0) > 0;
    for (const item of this.measuredLegend) {
      item.visible = any;
      const figure = this.named(item.name.replace(/-measured$/, ""));
      if (!any || figure.renderers.includes(item.renderers[0])) continue;
      const at = figure.renderers.findIndex((r) => this.liveSources.has(r.data_source));
      figure.renderers = [...figure.renderers.slice(0, at), ...item.renderers, ...figure.renderers.slice(at)];
    }
    for (const renderer of this.measuredRenderers) renderer.visible = any;
  }
  /** @param {number} temperature  the fusible plug's melting point [°C] */
  setPlugLimit(temperature) {
    if (this.plug.data.oil_temperature_C[0] !== temperature) {
      this.plug.data = { time_s: [0, 1e6], oil_temperature_C: [temperature, temperature] };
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
      this.trip.data = shown ? { time_s: [0, 1e6], motor_current_A: [current, current] } : { time_s: [], motor_current_A: [] };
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
    if (this.energy.visible) this.energyRange.setv({ start: this.timeRange.start, end: this.timeRange.end });
  }
};

// app/bench/js/legends.js
function escaped(text) {
  return text.replace(/[&<>"]/g, (character) => `&#${character.charCodeAt(0)};`);
}
var plainValue = (property) => property !== null && typeof property === "object" && "value" in property ? property.value : property;
function legendItems(legend) {
  return legend.items.map((item) => {
    if (!item.visible) return null;
    const glyph = item.renderers[0].glyph;
    const area = glyph.type === "VArea";
    const colour = (area ? plainValue(glyph.fill_color) : plainValue(glyph.line_color)) || "#000";
    const dot = glyph.type === "Scatter" || area;
    return {
      label: item.label.value,
      colour: dot ? plainValue(glyph.fill_color) || colour : colour,
      dot,
      dashed: (plainValue(glyph.line_dash)?.length ?? 0) > 0,
      shown: item.renderers.some((renderer) => renderer.visible)
    };
  });
}
function legendHtml(items, size) {
  const buttons = items.map((item, index) => {
    if (item === null) return "";
    const swatch = item.dot ? `<span class="dot" style="background:${item.colour}"></span>` : `<span class="swatch" style="border-top-color:${item.colour};border-top-style:${item.dashed ? "dashed" : "solid"}"></span>`;
    return `<button type="button" data-item="${index}" aria-pressed="${item.shown}">${swatch}${escaped(item.label)}</button>`;
  }).join("");
  return `<style>
  .legend { display: flex; flex-wrap: wrap; gap: 2px 12px; font: ${size}px sans-serif; }
  .legend button { border: none; background: none; padding: 1px 2px; cursor: pointer; font: inherit; color: #222; }
  .legend button[aria-pressed="false"] { opacity: 0.4; text-decoration: line-through; }
  .legend .swatch { display: inline-block; width: 18px; height: 0; margin: 0 4px 3px 0; vertical-align: middle;
                    border-top: 3px solid; }
  .legend .dot { display: inline-block; width: 7px; height: 7px; margin: 0 5px 1px 0; border-radius: 50%; }
</style><div class="legend">${buttons}</div>`;
}
function drawLegends(legends, named, size) {
  for (const legend of legends) {
    const html = legendHtml(legendItems(legend), size);
    const div = named(`${legend.name}-html`);
    if (div.text !== html) div.text = html;
  }
}
function toggleLegendItem(legend, event) {
  const button = event.composedPath().find((node) => node instanceof HTMLElement && node.dataset.item !== void 0);
  if (!(button instanceof HTMLElement)) return;
  const item = legend.items[Number(button.dataset.item)];
  const shown = button.getAttribute("aria-pressed") !== "true";
  for (const renderer of item.renderers) renderer.visible = shown;
  button.setAttribute("aria-pressed", String(shown));
}

// app/bench/js/rows.js
var NEARBY_MARGIN = "25% 0px";
var LEGEND_HEIGHT_PX = 22;
var Rows = class {
  /**
   * @param {Model} doc  the figures' document
   * @param {Set<Model>} plots  the figures whose views are watched in and out of view
   * @param {(figure: Model) => void} catchUp  a figure back in view gets what it missed meanwhile
   * @param {(row: Model, view: View) => void} built  a row's view has been built
   */
  constructor(doc, plots, catchUp, built) {
    this.doc = doc;
    this.plots = plots;
    this.catchUp = catchUp;
    this.built = built;
    this.outOfView = new Set(plots);
    this.unbuilt = /* @__PURE__ */ new Set();
    this.plotViews = /* @__PURE__ */ new Map();
    this.stopped = false;
    const { ViewManager } = window.Bokeh.require("core/view_manager");
    this.views = new ViewManager([], window.Bokeh.index);
    doc.views_manager = this.views;
    this.viewport = new IntersectionObserver((entries) => {
      for (const { target, isIntersecting } of entries) this.inOrOut(this.plotViews.get(target), isIntersecting);
    });
  }
  /** @param {Model} figure */
  inView(figure) {
    return figure.visible && !this.outOfView.has(figure);
  }
  /**
   * Build the rows in view into `container`, painted with what their sources hold; the others hold their
   * places and are built as they come near the view.
   * @param {HTMLElement} container
   */
  async build(container) {
    const rows = this.doc.roots();
    this.holders = new Map(rows.map((row) => [row, document.createElement("div")]));
    container.append(...this.holders.values());
    const later = [];
    let below = false;
    for (const row of rows) {
      below ||= row.visible && this.holder(row).getBoundingClientRect().top >= innerHeight;
      if (below || !row.visible) {
        later.push(row);
        continue;
      }
      if (this.outOfView.delete(row)) this.catchUp(row);
      await this.buildRow(row);
    }
    this.unbuilt = new Set(later);
    this.building = Promise.resolve();
    const rowOf = new Map(later.map((row) => [this.holder(row), row]));
    this.nearby = new IntersectionObserver((entries) => {
      for (const { target, isIntersecting } of entries) if (isIntersecting) this.buildSoon(rowOf.get(target));
    }, { rootMargin: NEARBY_MARGIN });
    for (const row of later) {
      this.holdPlace(row);
      row.properties.visible.change.connect(() => this.holdPlace(row));
    }
    const { notifications } = this.doc.config;
    if (notifications != null) (await this.views.build_view(notifications)).build(container);
  }
  /** @param {Model} row */
  holder(row) {
    return (
      /** @type {HTMLElement} */
      this.holders?.get(row)
    );
  }
  /**
   * An unbuilt row holds its place, so that the page scrolls as far and the rows below it are where they will
   * be; a hidden one is built once it is shown near the view (observed again, it reports itself).
   * @param {Model} row
   */
  holdPlace(row) {
    if (!this.unbuilt.has(row) || this.nearby === void 0) return;
    const holder = this.holder(row);
    holder.style.height = row.visible ? `${row.height ?? LEGEND_HEIGHT_PX}px` : "0";
    this.nearby.unobserve(holder);
    this.nearby.observe(holder);
  }
  /**
   * One row a task, in the order they come near (top to bottom), so that a scroll goes on between them.
   * @param {Model} row
   */
  buildSoon(row) {
    if (!row.visible || !this.unbuilt.delete(row)) return;
    this.nearby?.unobserve(this.holder(row));
    this.building = this.building?.then(() => new Promise((next) => setTimeout(next, 0))).then(() => this.buildRow(row));
  }
  /** @param {Model} row */
  async buildRow(row) {
    if (this.stopped) return;
    const view = await this.views.build_view(row);
    if (this.stopped) {
      view.remove();
      return;
    }
    const holder = this.holder(row);
    holder.style.height = "";
    const paused = this.outOfView.has(row);
    if (paused) view.pause();
    view.build(holder);
    if (paused) view.el.style.contentVisibility = "hidden";
    this.built(row, view);
    if (this.plots.has(row)) {
      this.plotViews.set(view.el, view);
      this.viewport.observe(view.el);
    }
  }
  /**
   * A plot scrolled out of view, or hidden, is neither filled nor painted nor rendered; back in view, it catches
   * up with the run, then paints.
   * @param {View} view
   * @param {boolean} inView
   */
  inOrOut(view, inView) {
    const figure = view.model;
    if (inView && this.outOfView.delete(figure)) {
      this.catchUp(figure);
      view.el.style.contentVisibility = "";
      view.unpause();
    } else if (!inView && !this.outOfView.has(figure)) {
      this.outOfView.add(figure);
      view.pause();
      view.el.style.contentVisibility = "hidden";
    }
  }
  stop() {
    this.stopped = true;
    this.viewport.disconnect();
    this.nearby?.disconnect();
    for (const view of this.views) view.remove();
    const documents = window.Bokeh.documents;
    if (documents.includes(this.doc)) documents.splice(documents.indexOf(this.doc), 1);
  }
};

// app/bench/js/words.js
var WORD_TAG = "word:";
var UPLOAD = "page.upload.";
function marked(text, mark) {
  return mark === "." ? text : text.replace(".", mark);
}
function uploadLabels(words, mark) {
  const labels = { labelDecimalSeparator: mark };
  for (const [key, text] of Object.entries(words)) {
    if (key.startsWith(UPLOAD) && key !== `${UPLOAD}browse`) labels[key.slice(UPLOAD.length)] = text;
  }
  const browse = `<span class="filepond--label-action">${words[`${UPLOAD}browse`] ?? ""}</span>`;
  if (labels.labelIdle) labels.labelIdle = labels.labelIdle.replace("{browse}", browse);
  return labels;
}
var Words = class {
  /** @param {{words: Record<string, string>, language: string}} model  the bench's component */
  constructor(model) {
    this.model = model;
    this.keys = /* @__PURE__ */ new Map();
  }
  /**
   * The words of catalogue `key` in the page's language, each `{name}` filled from `values`; the key itself
   * when the catalogue lacks it, which the pseudo-language's browser test sees.
   * @param {string} key
   * @param {Record<string, string>} [values]
   */
  say(key, values) {
    const words = this.model.words[key] ?? key;
    return values ? words.replace(/\{(\w+)\}/g, (_, name) => values[name]) : words;
  }
  /** The page's decimal mark (the catalogue's format.decimal_mark). */
  get mark() {
    return this.model.words["format.decimal_mark"] ?? ".";
  }
  /**
   * Remember the keys of the figures' titles, axes and legends (their tags' "word:KEY", plots.py) and of the
   * schematic's labels (data-word), to say them again in another language; the axes whose labels carry a unit
   * are named by figures.js instead.
   * @param {Iterable<Model>} models
   * @param {string[]} unitAxes
   * @param {ParentNode} schematic
   */
  remember(models, unitAxes, schematic) {
    for (const model of models) {
      const tag = (model.tags ?? []).find((tag2) => typeof tag2 === "string" && tag2.startsWith(WORD_TAG));
      if (tag === void 0 || unitAxes.includes(model.name)) continue;
      const attribute = model.type === "LegendItem" ? "label" : ["Title", "Label"].includes(model.type) ? "text" : model.type.endsWith("Tool") ? "description" : "axis_label";
      this.keys.set(model, [attribute, tag.slice(WORD_TAG.length)]);
    }
    for (const node of schematic.querySelectorAll("[data-word]")) {
      if (node instanceof SVGElement) this.keys.set(node, ["textContent", node.dataset.word ?? ""]);
    }
  }
  /**
   * Say everything remembered, and every button under `root` marked with its key, in the page's language.
   * @param {ParentNode} root
   */
  apply(root) {
    for (const [model, [attribute, key]] of this.keys) {
      const text = this.say(key);
      if (attribute === "label") model.label = { value: text };
      else model[attribute] = text;
    }
    document.title = this.say("dashboard.title");
    document.documentElement.lang = this.model.language;
    for (const button of root.querySelectorAll("button[data-word]")) {
      if (button instanceof HTMLElement) button.textContent = this.say(button.dataset.word ?? "");
    }
  }
};

// app/bench/js/schematic.js
function benchAt(events, time, initial) {
  const index = rowsUpTo(events.time_s, time) - 1;
  if (index < 0) return initial;
  const state = {};
  for (const name of Object.keys(initial)) state[name] = events[name][index];
  return state;
}
function powerFlow(run, row) {
  const speed = (column) => run[column][row] * Math.PI / 30;
  const fluid = run.fluid_torque_Nm[row];
  const turbine = fluid * speed("turbine_speed_rpm");
  const pump = fluid * speed("pump_speed_rpm");
  const brake = run.brake_torque_Nm[row] * speed("turbine_speed_rpm");
  return {
    motor: run.motor_torque_Nm[row] * speed("motor_speed_rpm"),
    clutch: run.pump_torque_Nm[row] * (speed("motor_speed_rpm") - speed("pump_speed_rpm")),
    pump,
    loss: run.hydraulic_loss_W[row],
    turbine,
    brake,
    flywheel: turbine - brake,
    efficiency: pump > 0 && turbine >= 0 ? turbine / pump : null
  };
}
function powerText(watts, mark = ".") {
  const whole = Number(watts.toFixed(0));
  return Math.abs(whole) >= 1e3 ? `${marked((watts / 1e3).toFixed(2), mark)} kW` : `${whole === 0 ? 0 : whole} W`;
}
function powerLine(flow, say, mark = ".") {
  const { efficiency, ...powers } = flow;
  const values = { efficiency: efficiency === null ? "\u2013" : `${marked((100 * efficiency).toFixed(1), mark)} %` };
  for (const [name, watts] of Object.entries(powers)) values[name] = powerText(watts, mark);
  return say("page.power_line", values);
}
var Schematic = class {
  /**
   * @param {HTMLElement} drawing  holds the SVG
   * @param {HTMLElement} status  the status line under it
   */
  constructor(drawing, status) {
    this.drawing = drawing;
    this.status = status;
    this.drawn = null;
  }
  /**
   * @param {Bench} bench
   * @param {number} fill  the oil fill now [-]
   * @param {number} brakeSetting  the released brake's torque [N·m]
   * @param {Say} say
   * @param {string} [mark]  the decimal mark
   */
  draw(bench, fill, brakeSetting, say, mark = ".") {
    const locked = bench.brake_locked === 1;
    const brake = locked ? say("page.brake_setting_locked") : `${marked(String(+brakeSetting.toFixed(6)), mark)} N\xB7m`;
    const key = [
      bench.motor_on,
      bench.clutch_engaged,
      locked,
      bench.plug_melted,
      bench.relay_tripped,
      (100 * fill).toFixed(0),
      brake
    ].join("|");
    if (key === this.drawn) return;
    this.drawn = key;
    const motor = bench.motor_on === 1;
    const clutch = bench.clutch_engaged === 1;
    const melted = bench.plug_melted === 1;
    const tripped = bench.relay_tripped === 1;
    const set = (selector, property, value) => {
      const node = this.drawing.querySelector(selector);
      if (node instanceof SVGElement) node.style.setProperty(property, value);
    };
    set("#motor rect", "fill", motor ? "#7bc96f" : tripped ? "#e06666" : "#d9d9d9");
    set("#clutch-open", "display", clutch ? "none" : "inline");
    set("#clutch-closed", "display", clutch ? "inline" : "none");
    set("#clutch-closed rect", "fill", "#7bc96f");
    set("#brake-body", "fill", locked ? "#e06666" : "#f2c46d");
    set("#plug", "fill", melted ? "#e06666" : "#9e9e9e");
    set("#oil", "fill-opacity", (0.6 * fill).toFixed(3));
    const text = (selector, value) => {
      const node = this.drawing.querySelector(selector);
      if (node) node.textContent = value;
    };
    text("#motor-label", say(motor ? "page.motor_on" : tripped ? "page.motor_tripped" : "page.motor_off"));
    text("#brake-label", brake);
    this.status.textContent = say("page.status_line", {
      motor: say(motor ? "page.motor_on" : tripped ? "page.motor_off_tripped" : "page.motor_off"),
      clutch: say(clutch ? "page.clutch_engaged" : "page.clutch_released"),
      brake: say(locked ? "page.brake_locked" : "page.brake_released"),
      plug: say(melted ? "page.plug_melted" : "page.plug_intact"),
      fill: (100 * fill).toFixed(0)
    });
  }
  /** Draw again at the next `draw`, in new words. */
  forget() {
    this.drawn = null;
  }
};

// app/bench/js/sources.js
var SourceFeed = class {
  /**
   * @param {Map<Source, string[]>} columns  the columns each source holds
   */
  constructor(columns) {
    this.columns = columns;
    this.synced = /* @__PURE__ */ new Map();
  }
  /**
   * Bring `source` up to `shown`: stream the rows shown since it was last fed, or set them anew once the rows
   * they came from have changed.
   * @param {Source} source
   * @param {Shown} shown
   */
  feed(source, { rows, count, version }) {
    const synced = this.synced.get(source) ?? { version: null, count: 0 };
    if (synced.version === version && synced.count === count) return;
    const from = synced.version === version && synced.count < count ? synced.count : 0;
    const part = {};
    for (const name of this.columns.get(source) ?? []) part[name] = (rows[name] ?? NO_ROWS).subarray(from, count);
    if (from > 0) source.stream(part);
    else source.data = part;
    this.synced.set(source, { version, count });
  }
};

// app/bench/js/page.js
var CHARACTERISTIC_EVERY_MS = 100;
var FOCUS_AT_FOOT = 0.9;
var BenchPage = class {
  /**
   * @param {Model} model  the bench's component (BenchCanvas)
   * @param {HTMLElement} el
   * @param {Player} player
   */
  constructor(model, el, player) {
    this.model = model;
    this.el = el;
    this.player = player;
    this.tables = model.tables;
    this.words = new Words(model);
    const say = this.say;
    this.controls = new Controls(
      el,
      {
        play: () => player.play(),
        pause: () => player.pause(),
        reset: () => player.reset(),
        energy: () => this.toggleEnergy(),
        act: (action) => player.act(
          /** @type {import("./messages").Action} */
          action
        )
      },
      this.tables.actions,
      model.schematic,
      say
    );
    this.schematic = new Schematic(this.controls.schematic, this.controls.statusLine);
    this.figures = new Figures(model.spec);
    const figures = this.figures;
    this.feed = new SourceFeed(figures.columns);
    this.rows = new Rows(
      figures.doc,
      /* @__PURE__ */ new Set([...figures.runFigures, figures.characteristic]),
      (figure) => this.catchUp(figure),
      (row, view) => this.built(row, view)
    );
    this.lastCharacteristic = -Infinity;
    figures.timeRange.change.connect(() => figures.followTime());
    this.words.remember(figures.doc.all_models, Object.keys(AXIS_UNITS), this.controls.schematic);
    this.onKey = (event) => {
      if (!isPlayKey(event)) return;
      event.preventDefault();
      player.toggle();
    };
    this.onSkip = (event) => {
      if (!isSkipLink(event)) return;
      event.preventDefault();
      this.controls.play.focus();
    };
  }
  /** @type {import("./schematic.js").Say} */
  say = (text, values) => this.words.say(text, values);
  async start() {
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
    const { model } = this;
    this.player.take(model.directive, model.run.data.packed, this.tables.columns);
  }
  // --- what the player calls ---------------------------------------------------------------------------
  shownChanged() {
    for (const [figure, sources] of this.figures.played) {
      if (this.rows.inView(figure)) for (const source of sources) this.feedSource(source);
    }
  }
  runArrived() {
    const { player, figures } = this;
    const directive = (
      /** @type {import("./messages").RunDirective} */
      player.directive
    );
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
    const { player } = this;
    const { clock } = player;
    const title = player.directive?.title ?? "";
    const { mark } = this.words;
    const total = player.manual ? "" : ` ${this.say("page.of")} ${marked(String(+player.end.toFixed(6)), mark)} s`;
    this.controls.showClock(
      this.say(`page.statuses.${clock.status}`),
      `t = ${marked(clock.t.toFixed(2), mark)} s${total} \xB7 ${title ? this.say(title) : ""}`
    );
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
    const { run } = this.player;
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
    const legend = this.figures.legends.find((legend2) => `${legend2.name}-html` === row.name);
    if (legend) view.el.addEventListener("click", (event) => toggleLegendItem(legend, event));
  }
  fitRanges() {
    this.figures.fitRanges((source) => this.shownOf(source), this.player.limit);
  }
  benchNow() {
    const { player } = this;
    return benchAt(this.model.run_events.data, player.clock.t, player.directive?.initial ?? {});
  }
  /** @param {boolean} force  mark them anew, not only when more are shown */
  revealEvents(force) {
    const { run, clock } = this.player;
    const events = this.model.run_events.data;
    const count = rowsUpTo(events.time_s, Math.max(run.shownTime(), clock.t));
    if (!force && count === this.figures.events.data.time_s.length) return;
    const { mark } = this.words;
    const labels = Array.from(events.word).slice(0, count).map((key, index) => this.say(key, { changes: String(events.changes[index]).replace(/(\d)\.(\d)/g, `$1${mark}$2`) }));
    this.figures.markEvents(Array.from(events.time_s).slice(0, count), labels);
  }
  drawCharacteristic() {
    const { run, directive } = this.player;
    const figure = this.figures.characteristic;
    if (run.shown === 0 || directive === null || !this.rows.inView(figure)) return;
    drawCharacteristic(
      { figure, curve: this.figures.curve, point: this.figures.point },
      this.model.characteristic.data,
      directive,
      { pump: run.now("pump_speed_rpm"), slip: run.now("slip"), torque: run.now("fluid_torque_Nm") },
      this.say
    );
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
    const holder = figure === null ? void 0 : this.rows.holder(figure);
    if (holder === void 0) return;
    const { bottom } = holder.getBoundingClientRect();
    if (bottom > innerHeight || bottom < FOCUS_AT_FOOT * innerHeight) holder.scrollIntoView({ block: "end" });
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
    for (const figure of this.figures.setPresentation(shown)) this.catchUp(figure);
    this.showPhases();
    this.revealEvents(true);
    this.drawLegends();
    this.fitRanges();
  }
  toggleEnergy() {
    const shown = this.controls.toggleEnergy();
    this.figures.show(this.figures.energy, shown);
    if (shown) {
      this.shownChanged();
      this.figures.followTime();
      this.fitRanges();
      this.rows.holder(this.figures.named("energy-legend-html"))?.scrollIntoView({ block: "start" });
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
    for (const plugin of [window.FilePondPluginFileValidateType, window.FilePondPluginFileValidateSize]) {
      if (plugin) pond.registerPlugin(plugin);
    }
    pond.setOptions(uploadLabels(this.model.words, this.words.mark));
  }
  labelControls() {
    labelControls(document);
    if (this.controlsLabelled) return;
    this.controlsLabelled = true;
    setTimeout(() => this.labelControls(), 1e3);
  }
  stop() {
    document.removeEventListener("keydown", this.onKey);
    document.removeEventListener("click", this.onSkip);
    this.rows.stop();
  }
};

// app/bench/js/patches.js
var WRITTEN_FOR = ["3.9", "3.10"];
var PATCHES = [
  {
    name: "a <style> is written only when its text changes",
    saves: "Bokeh's paint rewrote each renderer's <style>, mostly with the text it held; each rewrite made the next style read recompute the page's styles: a change redrawn 12 ms sooner (55 ms against 67, 2026-12-21)",
    apply(load) {
      const sheet = load("core/dom")?.InlineStyleSheet?.prototype;
      if (!sheet?._update) return false;
      sheet._update = function(css) {
        if (this.el.textContent !== css) this.el.textContent = css;
      };
      return true;
    }
  },
  {
    name: "glyph renderers' empty elements are not positioned",
    saves: "each paint set the position of every glyph renderer's element, which draws nothing itself, invalidating the page's styles: a change redrawn 4 ms sooner (47 ms against 51, 2026-12-21)",
    apply(load) {
      const glyph = load("models/renderers/glyph_renderer")?.GlyphRendererView?.prototype;
      if (!glyph?.update_position) return false;
      glyph.update_position = () => {
      };
      return true;
    }
  }
];
function applyPatches(bokeh, log = console) {
  const minor = String(bokeh.version).split(".").slice(0, 2).join(".");
  if (!WRITTEN_FOR.includes(minor)) {
    log.warn(`bench: Bokeh ${bokeh.version} is not one of ${WRITTEN_FOR.join(", ")}, which this page's patches were written for: Bokeh's own behaviour is kept (the page may be slower)`);
    return [];
  }
  const load = (module) => {
    try {
      return bokeh.require(module);
    } catch {
      return void 0;
    }
  };
  const applied = [];
  for (const patch of PATCHES) {
    if (patch.apply(load)) applied.push(patch.name);
    else log.warn(`bench: Bokeh ${bokeh.version} has no target for the patch "${patch.name}": Bokeh's own is kept`);
  }
  return applied;
}

// app/bench/js/clock.js
var Clock = class {
  /** @param {number} speed  [× real time] */
  constructor(speed) {
    this.status = "ready";
    this.t = 0;
    this.speed = speed;
    this.anchorTime = 0;
    this.anchorWall = 0;
  }
  get playing() {
    return this.status === "playing";
  }
  /**
   * From wall-clock `wall` [ms] on, the run's time counts on from `time` [s].
   * @param {number} time
   * @param {number} wall
   */
  anchor(time, wall) {
    this.anchorTime = time;
    this.anchorWall = wall;
  }
  /**
   * The run's time [s] at wall-clock `wall` [ms], playing or not, no later than `limit` [s].
   * @param {number} wall
   * @param {number} limit
   */
  at(wall, limit) {
    if (!this.playing) return this.t;
    return Math.min(this.anchorTime + (wall - this.anchorWall) / 1e3 * this.speed, limit);
  }
  /**
   * The run's time [s] at the frame of wall-clock `wall` [ms]: no later than `last`, the last row there is
   * [s], and there it waits (a manual run for its next stretch; a scripted one has reached its `end`).
   * @param {number} wall
   * @param {number} last
   * @param {number} end
   */
  tick(wall, last, end) {
    const time = this.anchorTime + (wall - this.anchorWall) / 1e3 * this.speed;
    if (time <= last) return time;
    const waiting = Math.min(last, end);
    this.anchor(waiting, wall);
    return waiting;
  }
  /**
   * Play on at `speed` [× real time] from wall-clock `wall` [ms], with no jump in the run's time.
   * @param {number} speed
   * @param {number} wall
   * @param {number} limit  the latest time there is to show [s]
   */
  setSpeed(speed, wall, limit) {
    if (this.playing) {
      this.t = this.at(wall, limit);
      this.anchor(this.t, wall);
    }
    this.speed = speed;
  }
};

// app/bench/js/player.js
var EXTEND_LEAD_S = 10;
var Player = class {
  /**
   * @param {{send_msg: (message: Request) => void}} model  the bench's component
   * @param {number} speed  [× real time]
   */
  constructor(model, speed) {
    this.model = model;
    this.clock = new Clock(speed);
    this.run = new RunRows();
    this.directive = null;
    this.stage = null;
    this.held = false;
    this.holdTime = 0;
    this.holdRequest = null;
    this.requests = 0;
    this.extending = false;
    this.stopAt = null;
    this.limit = null;
    this.frame = null;
  }
  get end() {
    return this.directive?.end ?? 0;
  }
  get manual() {
    return this.directive?.manual ?? false;
  }
  /** The run's time now [s]. */
  now() {
    return this.clock.at(performance.now(), this.manual ? this.run.lastTime() : this.end);
  }
  /**
   * Take the run published with `directive` (its rows `packed` in the order of `columns`).
   * @param {RunDirective} directive
   * @param {ArrayLike<number>} packed
   * @param {string[]} columns
   */
  take(directive, packed, columns) {
    if (directive.revision === this.directive?.revision) return;
    this.directive = directive;
    const cut = this.run.take(packed, columns, directive.keep, directive.ghost);
    this.extending = false;
    this.release();
    const clock = this.clock;
    if (directive.keep === null) {
      clock.status = directive.status;
      clock.t = directive.status === "finished" ? this.run.lastTime() : directive.time;
      this.setShown(rowsUpTo(this.run.columns.time_s, clock.t));
      if (clock.playing) clock.anchor(clock.t, performance.now());
    } else if (this.run.shown > cut) {
      this.setShown(cut);
    }
    this.stage?.runArrived();
    this.loop();
  }
  /** @param {number} count */
  setShown(count) {
    this.run.setShown(count);
    this.stage?.shownChanged();
  }
  /** @param {number} time */
  reveal(time) {
    if (this.run.reveal(time)) this.stage?.shownChanged();
  }
  /**
   * Send `request`; one that holds the reveal gets an id, whose answer (or a new run) lets it go on.
   * @param {Request} request
   */
  send(request) {
    if (this.held && "id" in request) {
      request.id = ++this.requests;
      this.holdRequest = request.id;
    }
    this.model.send_msg(request);
  }
  /** @param {Command} command  a message of the server's */
  onCommand(command) {
    if (command.kind === "hold") this.onHold();
    else if (command.kind === "cue") this.onCue(command.until, command.restart);
    else if (command.kind === "answered" && this.held && command.id === this.holdRequest) this.release();
    else if (command.kind === "show_focus") this.stage?.showFocus();
  }
  onHold() {
    const time = this.now();
    if (this.clock.playing) this.holdAt(time);
    this.send({ kind: "held", status: this.clock.status, time, id: null });
  }
  /**
   * Play until `until` [s] (a lesson's next stop; null: the end), from the start if `restart`.
   * @param {number | null} until
   * @param {boolean} restart
   */
  onCue(until, restart) {
    this.stopAt = until;
    if (this.limit !== null) this.limit = until;
    if (restart) this.reset();
    this.play();
  }
  /** @param {number} time */
  holdAt(time) {
    this.held = true;
    this.holdTime = time;
    this.holdRequest = null;
  }
  release() {
    this.held = false;
    this.holdRequest = null;
  }
  loop() {
    if (this.clock.playing && this.frame === null) this.frame = requestAnimationFrame((now) => this.tick(now));
  }
  /** @param {number} now  wall-clock [ms] */
  tick(now) {
    this.frame = null;
    const clock = this.clock;
    if (!clock.playing) return;
    const last = this.run.lastTime();
    const time = clock.tick(now, last, this.end);
    const stopAt = this.nextStop();
    if (stopAt !== null && time >= stopAt) {
      this.stopAt = null;
      this.pause(Math.max(stopAt, clock.t));
      return;
    }
    clock.t = time;
    this.reveal(this.held ? Math.min(time, this.holdTime) : time);
    if (!this.held && time >= this.end - EPS && this.run.shown === this.run.length) {
      clock.status = "finished";
      clock.t = this.end;
      this.send({ kind: "finished", time: clock.t });
    } else if (this.manual && !this.extending && last < this.end - EPS && (last - time) / clock.speed < EXTEND_LEAD_S) {
      this.extending = true;
      this.send({ kind: "extend", time });
    }
    if (this.manual) this.stage?.follow(time);
    this.stage?.draw(now);
    this.loop();
  }
  /** Where playing pauses next [s]: a cued stop or the lesson's limit, the earlier; null: nowhere. */
  nextStop() {
    const stops = [this.stopAt, this.limit].filter((stop) => stop !== null);
    return stops.length > 0 ? Math.min(...stops) : null;
  }
  /**
   * Set how far a lesson lets the run be revealed (null: to the end); playing past it pauses there.
   * @param {number | null} limit  [s]
   */
  setLimit(limit) {
    this.limit = limit;
  }
  /** Whether the lesson's limit forbids going on from time `t` [s] (an open question is there). */
  atLimit(t = this.clock.t) {
    return this.limit !== null && t >= this.limit - EPS;
  }
  play() {
    const clock = this.clock;
    if (clock.playing) return;
    if (this.atLimit(clock.status === "finished" ? 0 : clock.t)) {
      this.stage?.refused();
      return;
    }
    if (clock.status === "finished") {
      clock.t = 0;
      this.setShown(1);
      if ((this.directive?.user_actions ?? 0) > 0) this.holdAt(0);
    }
    clock.status = "playing";
    clock.anchor(clock.t, performance.now());
    this.send({ kind: "play", time: clock.t, id: null });
    this.stage?.draw(performance.now(), true);
    this.loop();
  }
  pause(time = this.now()) {
    const clock = this.clock;
    if (!clock.playing) return;
    clock.t = this.held ? Math.min(time, this.holdTime) : time;
    this.reveal(clock.t);
    clock.status = "paused";
    this.send({ kind: "pause", time: clock.t });
    this.stage?.draw(performance.now(), true);
  }
  reset() {
    const clock = this.clock;
    clock.status = "ready";
    clock.t = 0;
    this.setShown(Math.min(1, this.run.length));
    this.send({ kind: "reset" });
    this.stage?.draw(performance.now(), true);
  }
  /** @param {import("./messages").Action} action */
  act(action) {
    if (this.limit !== null) {
      this.stage?.refused();
      return;
    }
    const time = this.now();
    if (this.clock.playing) this.holdAt(time);
    this.send({ kind: "act", action, time, id: null });
  }
  /** Space plays and pauses. */
  toggle() {
    if (this.clock.playing) this.pause();
    else this.play();
  }
  /** @param {number} speed  [× real time] */
  setSpeed(speed) {
    this.clock.setSpeed(speed, performance.now(), this.manual ? this.run.lastTime() : this.end);
  }
  stop() {
    if (this.frame !== null) cancelAnimationFrame(this.frame);
    this.frame = null;
  }
};

// app/bench/js/index.js
applyPatches(window.Bokeh);
async function render({ model, el }) {
  const player = new Player(model, model.speed);
  const page = new BenchPage(model, el, player);
  const loader = new Loader(document, (request) => {
    if (request.name === "filedropper" && request.failed === null) page.labelUpload();
    model.send_msg(request);
  });
  loader.want(model.extensions);
  model.on("extensions", () => loader.want(model.extensions));
  model.on("msg:custom", (command) => player.onCommand(command));
  model.on("directive", () => queueMicrotask(() => page.takeRun()));
  model.on("limit", () => page.setLimit(model.limit));
  model.on("focus", () => page.setFocus());
  model.on("speed", () => player.setSpeed(model.speed));
  model.on("units", () => page.setUnits());
  model.on("present", () => page.setPresentation());
  model.on("phases", () => page.showPhases());
  model.on("words", () => page.applyWords());
  model.measured.change.connect(() => page.showMeasured());
  model.characteristic.change.connect(() => page.drawCharacteristic());
  model.on("remove", () => {
    player.stop();
    page.stop();
  });
  await page.start();
}
export {
  render
};
