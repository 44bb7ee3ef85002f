// The browser side of the bench (app/bench/view.py): the server computes, the browser plays.
//
// The page builds its own figures from the server's JSON (app/bench/plots.py) in a document of its own, which
// is never synced: revealing the run frame by frame sends the server nothing.  The server sends a run
// once, as the rows after `directive.keep` (all of them when `keep` is null); this script keeps them,
// reveals them at the playback speed, and tells the server what it does, with the playback time, through
// `request` (one at a time, each acknowledged by `ack`).  Acting mid-run holds the reveal at the time of
// the action until the continuation arrives, so that what has been shown never changes.

const EPS = 1e-9;
const EXTEND_LEAD_S = 10;  // wall-clock seconds of a manual run left when the next stretch is asked for
const CHARACTERISTIC_EVERY_MS = 100;
const NEARBY_MARGIN = "25% 0px";  // a row within a quarter of the window's height above or below the view is built
const LEGEND_HEIGHT_PX = 22;  // the place a legend not built yet holds (a figure holds its height)
const STATUS_TEXT = {ready: "Ready", playing: "Playing", paused: "Paused", finished: "Finished"};
const BENCH_ACTIONS = [["motor_on", "Motor on"], ["motor_off", "Motor off"], ["clutch_engage", "Clutch engage"],
                       ["clutch_release", "Clutch release"], ["brake_lock", "Brake lock"],
                       ["brake_release", "Brake release"]];
const UNIT_LABELS = {"rpm": "rpm", "rad/s": "rad/s", "N m": "N·m", "daN m": "daN·m"};
const AXIS_LABELS = {"speeds-axis": ["speed", "speed"], "torques-axis": ["torque", "torque"],
                     "characteristic-axis": ["torque", "torque"]};
const STYLE = `
  .bench-bar { display: flex; flex-wrap: wrap; gap: 6px; align-items: center; margin: 4px 0; }
  .bench-bar button { font: inherit; padding: 4px 12px; border-radius: 4px; border: 1px solid #888;
                      background: #f4f4f4; cursor: pointer; }
  .bench-bar button.play { background: #2e7d32; color: #fff; border-color: #2e7d32; }
  .bench-bar button.pause { background: #f0ad4e; border-color: #d08a2a; }
  .bench-bar button.bench { background: #1565c0; color: #fff; border-color: #1565c0; }
  .bench-bar button[aria-pressed="true"] { background: #555; color: #fff; }
  .bench-clock { margin-left: 8px; }
  .bench-status { margin: 2px 0 6px 0; color: #333; }
  .presenting .bench-status, .presenting .bench-clock { font-size: 20px; color: #000; }
  .presenting .bench-bar button { font-size: 18px; padding: 6px 12px; }
  .bench-schematic svg { width: 100%; height: auto; max-height: 160px; }
`;
const legendStyle = (size) => `<style>
  .legend { display: flex; flex-wrap: wrap; gap: 2px 12px; font: ${size}px sans-serif; }
  .legend button { border: none; background: none; padding: 1px 2px; cursor: pointer; font: inherit; color: #222; }
  .legend button[aria-pressed="false"] { opacity: 0.4; text-decoration: line-through; }
  .legend .swatch { display: inline-block; width: 18px; height: 0; margin: 0 4px 3px 0; vertical-align: middle;
                    border-top: 3px solid; }
  .legend .dot { display: inline-block; width: 7px; height: 7px; margin: 0 5px 1px 0; border-radius: 50%; }
</style>`;

function spareStyleRecalcs() {
  // Bokeh's paint rewrites each renderer's <style> element, most often with the text it holds already, and
  // then reads styles: each visual property first from a CSS variable such as `--bk-line-color` (2,700 reads
  // per change of the run, through getComputedStyle), and each plot's font size.  Every rewrite invalidates
  // the page's styles, and the next read recomputes them: 30 ms of a change's 150 in Chromium's profiler.  So
  // a <style> is written only when its text changes; no stylesheet of this page sets a `--bk-` variable (each
  // read returned "", measured), so the models' own values are drawn without asking; and a plot's font size,
  // its :host's fixed 13px, is read once.  Where Bokeh's modules are not found, Bokeh works as before.
  const module = (name) => window.Bokeh?.require?.(name);
  const sheet = module("core/dom")?.InlineStyleSheet?.prototype;
  if (sheet?._update) {
    sheet._update = function (css) { if (this.el.textContent !== css) this.el.textContent = css; };
  }
  const glyph = module("models/renderers/glyph_renderer")?.GlyphRendererView?.prototype;
  if (glyph?.update_position) glyph.update_position = () => {};
  const visual = module("core/visuals/visual")?.VisualProperties?.prototype;
  if (visual?._get_css_value) visual._get_css_value = () => "";
  const plot = module("models/plots/plot_canvas")?.PlotView?.prototype;
  const fontSize = plot && Object.getOwnPropertyDescriptor(plot, "base_font_size")?.get;
  if (fontSize) {
    Object.defineProperty(plot, "base_font_size", {
      configurable: true, get() { return this.spareFontSize ??= fontSize.call(this); }});
  }
}

function spareRecomputedIndices() {
  // Bokeh computes the rows a renderer draws again on each of the two signals that new data send: here
  // every renderer draws every row, so while the number of rows holds, they are the rows it has (0.3 ms a
  // renderer, ten renderers a change).
  const view = window.Bokeh?.require?.("models/sources/cds_view")?.CDSViewView?.prototype;
  const compute = view?.compute_indices;
  if (!compute) return;
  view.compute_indices = function () {
    const {model} = this;
    const rows = this.parent.data_source.get_value().get_length() ?? 1;
    const indices = model.properties.indices.is_unset ? null : model.indices;
    if (model.filter.type === "AllIndices" && indices?.size === rows && indices.count === rows) return;
    compute.call(this);
  };
}

spareStyleRecalcs();
spareRecomputedIndices();

const NO_ROWS = new Float64Array(0);

function joined(head, tail) {
  const column = new Float64Array(head.length + tail.length);
  column.set(head);
  column.set(tail, head.length);
  return column;
}

function rowsUpTo(times, time, from = 0) {
  let index = from;
  while (index < times.length && times[index] <= time + EPS) index++;
  return index;
}

class BenchPlayer {
  constructor(model, el) {
    this.model = model;
    this.el = el;
    this.buffer = {};
    this.length = 0;
    this.shown = 0;
    this.version = 0;
    this.ghost = {rows: {}, count: 0, version: 0};
    this.synced = new Map();
    this.status = "ready";
    this.t = 0;
    this.speed = model.speed;
    this.held = false;
    this.holdSeq = null;
    this.extending = false;
    this.queue = [];
    this.seq = model.ack;
    this.waiting = null;
    this.frame = null;
    this.lastCharacteristic = -Infinity;
    this.drawn = {};
    this.stopAt = null;
    this.cueSeq = model.cue.seq;
    this.onKey = (event) => this.keyDown(event);
    this.english = new Map();
  }

  say(text, values) {
    // The page's words in its language (`model.words`, keyed by the English text), `{name}` filled from `values`.
    const words = this.model.words[text] ?? text;
    return values ? words.replace(/\{(\w+)\}/g, (_, name) => values[name]) : words;
  }

  // --- page ------------------------------------------------------------------

  async start() {
    const style = document.createElement("style");
    style.textContent = STYLE;
    const bar = this.bar([["Play", "play", () => this.play()], ["Pause", "pause", () => this.pause()],
                          ["Reset", "", () => this.reset()]]);
    this.energyButton = this.bar([["Energy plot", "", () => this.toggleEnergy()]]).firstChild;
    this.energyButton.setAttribute("aria-pressed", "false");
    bar.appendChild(this.energyButton);
    this.clock = document.createElement("span");
    this.clock.className = "bench-clock";
    bar.appendChild(this.clock);
    const actions = this.bar(BENCH_ACTIONS.map(([action, label]) => [label, "bench", () => this.act(action)]));
    actions.setAttribute("role", "group");
    actions.setAttribute("aria-label", "Bench");
    this.schematic = document.createElement("div");
    this.schematic.className = "bench-schematic";
    this.schematic.innerHTML = this.model.schematic;
    this.statusLine = document.createElement("p");
    this.statusLine.className = "bench-status";
    this.statusLine.setAttribute("aria-live", "polite");
    this.powerLine = document.createElement("p");
    this.powerLine.className = "bench-status bench-power";
    const plots = document.createElement("div");
    this.el.append(style, bar, actions, this.schematic, this.statusLine, this.powerLine, plots);

    // The figures get their words, units, layout and data before their views exist: each of those set on a
    // shown figure lays out and paints the page again (a legend's text alone cost 180 ms of a page's load).
    const {Document} = window.Bokeh.require("document");
    this.doc = Document.from_json(JSON.parse(this.model.spec));
    const named = (name) => this.doc.get_model_by_name(name);
    this.energySource = named("energy_live");
    this.runFigures = [...this.doc.all_models].filter((m) => m.type === "Figure" && m.name !== "characteristic");
    // What each played figure draws from: a run plot its live and ghost sources, the energy plot its own.
    this.played = new Map(this.runFigures.map((figure) => [figure, figure.name === "energy" ? [this.energySource] :
      [named(`live-${figure.name}`), named(`ghost-${figure.name}`)]]));
    this.liveSources = new Set([...this.played.values()].map(([live]) => live));
    this.ghostSources = new Set([...this.played.values()].flatMap(([, ghost]) => (ghost ? [ghost] : [])));
    this.columns = new Map([...this.played.values()].flat().map((source) => [source, Object.keys(source.data)]));
    this.measured = named("measured");
    this.events = named("events");
    this.plug = named("plug_limit");
    this.curve = named("characteristic_curve");
    this.point = named("operating_point");
    this.phaseSource = named("phases");
    this.timeRange = named("time_range");
    this.energyRange = named("energy_time_range");
    this.timeRange.change.connect(() => this.followTime());
    this.characteristicFigure = named("characteristic");
    this.outOfView = new Set([...this.runFigures, this.characteristicFigure]);  // till built (buildRows)
    this.scaled = [...this.doc.all_models].filter((m) => m.type === "GlyphRenderer" && m.tags.length > 0);
    this.measuredLegend = [...this.doc.all_models].filter((m) => m.type === "LegendItem" &&
                                                          (m.name ?? "").endsWith("-measured"));
    this.measuredRenderers = [...this.doc.all_models].filter((m) => m.type === "GlyphRenderer" &&
                                                             m.data_source === this.measured);

    const m = this.model;
    m.on("directive", () => queueMicrotask(() => this.applyDirective()));
    m.on("ack", () => this.onAck());
    m.on("hold", () => this.onHold());
    m.on("speed", () => this.setSpeed(m.speed));
    m.on("units", () => this.setUnits());
    m.on("present", () => this.setPresentation());
    m.on("cue", () => this.onCue());
    m.on("phases", () => this.showPhases());
    m.on("words", () => this.applyWords());
    m.measured.change.connect(() => this.copyMeasured());
    m.characteristic.change.connect(() => this.drawCharacteristic(true));
    this.legends = [...this.doc.all_models].filter((m) => m.type === "Legend");
    this.rememberEnglish();
    // The figures arrive in English, the bar's buttons in the page's language already.
    if (Object.keys(this.model.words).length > 0) this.applyWords();
    else this.labelControls();
    this.copyMeasured();
    this.showPhases();
    this.applyDirective();
    this.setUnits();
    this.setPresentation();

    await this.buildRows(plots);
    document.addEventListener("keydown", this.onKey);
  }

  async buildRows(plots) {
    // Each row (a figure, or the legend above it) is a root of the document, built into an element of its own:
    // the rows in view first, painted with the run; the others once they come near the view, one task at a
    // time.  At 1366×768 the page shows its plots about 170 ms sooner, and a page never scrolled builds three
    // figures fewer (building them all at once after the first paint left the page garbage that V8 collected
    // during the second change of the fill: 30 ms, measured).  A figure not built yet counts as out of view:
    // once built, the viewport catches it up like any other.
    const rows = this.doc.roots();
    this.holders = new Map(rows.map((row) => [row, document.createElement("div")]));
    plots.append(...this.holders.values());
    const {ViewManager} = window.Bokeh.require("core/view_manager");
    this.views = new ViewManager([], window.Bokeh.index);
    this.doc.views_manager = this.views;
    this.watchViewport();
    const later = [];
    let below = false;
    for (const row of rows) {
      below ||= row.visible && this.holders.get(row).getBoundingClientRect().top >= innerHeight;
      if (below || !row.visible) {
        later.push(row);
        continue;
      }
      if (this.outOfView.delete(row)) this.catchUp(row);
      await this.buildRow(row);
    }
    this.unbuilt = new Set(later);
    this.building = Promise.resolve();
    const rowOf = new Map(later.map((row) => [this.holders.get(row), row]));
    this.nearby = new IntersectionObserver((entries) => {
      for (const {target, isIntersecting} of entries) if (isIntersecting) this.buildSoon(rowOf.get(target));
    }, {rootMargin: NEARBY_MARGIN});
    // The observer reports after the next frame is painted: the rows near the view are built after it.
    for (const row of later) {
      this.holdPlace(row);
      row.properties.visible.change.connect(() => this.holdPlace(row));
    }
    const {notifications} = this.doc.config;
    if (notifications != null) (await this.views.build_view(notifications)).build(plots);
  }

  holdPlace(row) {
    // An unbuilt row holds its place, so that the page scrolls as far and the rows below it are where they
    // will be; a hidden one is built once it is shown near the view (observed again, it reports itself).
    if (!this.unbuilt.has(row)) return;
    const holder = this.holders.get(row);
    holder.style.height = row.visible ? `${row.height ?? LEGEND_HEIGHT_PX}px` : "0";
    this.nearby.unobserve(holder);
    this.nearby.observe(holder);
  }

  buildSoon(row) {
    // One row a task, in the order they come near (top to bottom), so that a scroll goes on between them.
    if (!row.visible || !this.unbuilt.delete(row)) return;
    this.nearby.unobserve(this.holders.get(row));
    this.building = this.building.then(() => new Promise((next) => setTimeout(next, 0)))
      .then(() => this.buildRow(row));
  }

  async buildRow(row) {
    if (this.stopped) return;
    const view = await this.views.build_view(row);
    if (this.stopped) {
      view.remove();
      return;
    }
    const holder = this.holders.get(row);
    holder.style.height = "";  // the place it held
    const paused = this.outOfView.has(row);
    if (paused) view.pause();
    view.build(holder);
    if (paused) view.el.style.contentVisibility = "hidden";
    const legend = this.legends.find((legend) => `${legend.name}-html` === row.name);
    if (legend) view.el.addEventListener("click", (event) => this.toggleLegendItem(legend, event));
    if (this.played.has(row) || row === this.characteristicFigure) {
      this.plotViews.set(view.el, view);
      this.viewport.observe(view.el);
    }
  }

  watchViewport() {
    // A plot scrolled out of view, or hidden, is neither filled nor painted (Bokeh's pause): at 1366×768 a
    // change of the run or a frame of the playback fills and paints the two plots in view, not all five.  Nor
    // does the browser render it (content-visibility): each of its two canvases otherwise cost every frame
    // of the page about 2 ms more to commit, painted or not (measured: 17 ms a commit with all six plots'
    // canvases, 6 ms with those in view).  Back in view, it catches up with the run, then paints.
    this.plotViews = new Map();
    this.viewport = new IntersectionObserver((entries) => {
      for (const {target, isIntersecting} of entries) {
        const view = this.plotViews.get(target);
        const figure = view.model;
        if (isIntersecting && this.outOfView.delete(figure)) {
          this.catchUp(figure);
          view.el.style.contentVisibility = "";
          view.unpause();
        } else if (!isIntersecting && !this.outOfView.has(figure)) {
          this.outOfView.add(figure);
          view.pause();
          view.el.style.contentVisibility = "hidden";
        }
      }
    });
  }

  setPresentation() {
    // For a projector: only the plots that matter for the mode, large type, thick dark lines.
    const shown = this.model.present;
    const on = shown.length > 0;
    this.el.classList.toggle("presenting", on);
    const shownAgain = [];
    for (const figure of [...this.runFigures, this.characteristicFigure]) {
      if (figure.name === "energy") continue;  // its own button
      const visible = !on || shown.includes(figure.name);
      if (visible && !figure.visible) shownAgain.push(figure);
      figure.visible = visible;
      this.doc.get_model_by_name(`${figure.name}-legend-html`).visible = visible;
      figure.title.text_font_size = on ? "20px" : "13px";
      for (const axis of [...figure.left, ...figure.below, ...figure.right]) {
        axis.axis_label_text_font_size = on ? "18px" : "13px";
        axis.major_label_text_font_size = on ? "16px" : "11px";
        axis.axis_line_width = on ? 2 : 1;
      }
      for (const renderer of figure.renderers) {
        const glyph = renderer.glyph;
        if (glyph.type !== "Line" || !this.liveSources.has(renderer.data_source)) continue;
        glyph.line_width = on ? 4 : 2;
      }
    }
    // Should the viewport not have seen them hidden, it will not report them shown again.
    for (const figure of shownAgain) this.catchUp(figure);
    this.drawLegends();
    this.fitRanges();
  }

  rememberEnglish() {
    // What the figures and the schematic say in English, to translate from whatever they show.
    const units = Object.keys(AXIS_LABELS);
    for (const model of this.doc.all_models) {
      if (model.type === "Title" && model.text) this.english.set(model, ["text", model.text]);
      if (model.type?.endsWith("Axis") && model.axis_label && !units.includes(model.name)) {
        this.english.set(model, ["axis_label", model.axis_label]);
      }
      if (model.type === "LegendItem") this.english.set(model, ["label", model.label.value]);
    }
    for (const node of this.schematic.querySelectorAll("text:not(.number):not([id])")) {
      this.english.set(node, ["textContent", node.textContent]);
    }
  }

  applyWords() {
    for (const [model, [attribute, english]] of this.english) {
      const text = this.say(english);
      if (attribute === "label") model.label = {value: text};
      else model[attribute] = text;
    }
    for (const button of this.el.querySelectorAll("button[data-english]")) {
      button.textContent = this.say(button.dataset.english);
    }
    this.drawn = {};
    this.labelControls();
    this.drawLegends();
    this.setUnits();
    this.revealEvents(true);
    if (this.buffer.time_s) this.draw(performance.now(), true);
  }

  labelControls() {
    // Bokeh gives a slider's handle no accessible name: each takes its slider's title (app/widgets.py hides it
    // from sight, the number box above says the same).  A number box's arrow buttons repeat its arrow keys:
    // out of the tab order and the reader's.  The sidebar may render after this view: once more then.
    const label = (root) => {
      for (const host of root.querySelectorAll("*")) {
        if (!host.shadowRoot) continue;
        const title = host.shadowRoot.querySelector(".bk-slider-title");
        const handle = host.shadowRoot.querySelector(".noUi-handle");
        if (title && handle) handle.setAttribute("aria-label", title.textContent.trim());
        for (const button of host.shadowRoot.querySelectorAll("button.bk-spin-btn")) {
          button.setAttribute("tabindex", "-1");
          button.setAttribute("aria-hidden", "true");
        }
        label(host.shadowRoot);
      }
    };
    label(document);
    if (!this.controlsLabelled) {
      this.controlsLabelled = true;
      setTimeout(() => this.labelControls(), 1000);
    }
  }

  keyDown(event) {
    // Space plays and pauses, unless it types into or presses a control.
    if (event.key !== " " || event.repeat || event.ctrlKey || event.altKey || event.metaKey) return;
    const target = event.composedPath()[0];
    if (target instanceof HTMLElement && (target.isContentEditable || target.closest("[role=slider]") ||
        ["INPUT", "TEXTAREA", "SELECT", "BUTTON"].includes(target.tagName))) return;
    event.preventDefault();
    if (this.status === "playing") this.pause();
    else this.play();
  }

  onCue() {
    // The server asks to play until a time (a lesson's next stop), from the start if `restart`.
    const cue = this.model.cue;
    if (cue.seq === this.cueSeq) return;
    this.cueSeq = cue.seq;
    this.stopAt = cue.until ?? null;
    if (cue.restart) this.reset();
    this.play();
  }

  showPhases() {
    this.phaseSource.data = {...this.model.phases};
  }

  stop() {
    this.stopped = true;
    document.removeEventListener("keydown", this.onKey);
    this.viewport?.disconnect();
    this.nearby?.disconnect();
    if (this.frame !== null) cancelAnimationFrame(this.frame);
    this.frame = null;
    for (const view of this.views ?? []) view.remove();
    const documents = window.Bokeh.documents;
    if (documents.includes(this.doc)) documents.splice(documents.indexOf(this.doc), 1);
  }

  bar(buttons) {
    const bar = document.createElement("div");
    bar.className = "bench-bar";
    for (const [label, kind, action] of buttons) {
      const button = document.createElement("button");
      button.type = "button";
      button.dataset.english = label;
      button.textContent = this.say(label);
      if (kind) button.className = kind;
      button.addEventListener("click", action);
      bar.appendChild(button);
    }
    return bar;
  }

  followTime() {
    // The energy plot has a time axis of its own, which follows the others only while it is shown, so
    // that a hidden plot has nothing to redraw.
    if (this.energyShown()) this.energyRange.setv({start: this.timeRange.start, end: this.timeRange.end});
  }

  toggleEnergy() {
    // Hidden until asked for: a figure not shown costs no repaint when a run changes.
    const shown = this.energyButton.getAttribute("aria-pressed") !== "true";
    this.energyButton.setAttribute("aria-pressed", String(shown));
    for (const name of ["energy", "energy-legend-html"]) this.doc.get_model_by_name(name).visible = shown;
    if (shown) {
      this.syncInView();
      this.followTime();
      this.fitRanges();
    }
  }

  // --- talking to the server -------------------------------------------------

  send(request) {
    this.seq += 1;
    this.queue.push({...request, seq: this.seq});
    this.pump();
    return this.seq;
  }

  pump() {
    if (this.waiting !== null || this.queue.length === 0) return;
    const request = this.queue.shift();
    this.waiting = request.seq;
    this.model.request = request;
  }

  onAck() {
    const ack = this.model.ack;
    if (this.waiting !== null && ack >= this.waiting) this.waiting = null;
    // A request that held the reveal and brought no new run (it was refused) lets it go on.
    queueMicrotask(() => {
      if (this.held && this.holdSeq !== null && ack >= this.holdSeq) this.release();
      this.pump();
    });
  }

  onHold() {
    const time = this.now();
    if (this.status === "playing") this.holdAt(time);
    const seq = this.send({kind: "held", status: this.status, time});
    if (this.held) this.holdSeq = seq;
  }

  holdAt(time) {
    this.held = true;
    this.holdTime = time;
    this.holdSeq = null;
  }

  release() {
    this.held = false;
    this.holdSeq = null;
  }

  // --- the run ---------------------------------------------------------------

  applyDirective() {
    const d = this.model.directive;
    if (!d || d.revision === this.revision) return;
    this.revision = d.revision;
    this.end = d.end;
    this.manual = d.manual;
    this.initial = d.initial;
    this.title = d.title;
    const packed = this.model.run.data.packed;
    const columns = this.model.columns;
    const count = packed.length / columns.length;
    const keep = d.keep === null || d.keep === undefined ? null : d.keep;
    if (keep === null && d.ghost) this.keepAsGhost();
    const cut = keep === null ? 0 : rowsUpTo(this.buffer.time_s ?? [], keep);
    // Typed columns, views of the message's buffer, not copies: Bokeh looks through every element of a plain
    // array for models whenever a source's data change, and skips typed ones (1.4 ms of a change, profiled).
    const rows = ArrayBuffer.isView(packed) ? new Float64Array(packed.buffer, packed.byteOffset, packed.length) :
      Float64Array.from(packed);
    const buffer = {};
    columns.forEach((name, index) => {
      const values = rows.subarray(index * count, (index + 1) * count);
      buffer[name] = cut === 0 ? values : joined(this.buffer[name].subarray(0, cut), values);
    });
    this.buffer = buffer;
    this.length = buffer.time_s.length;
    this.extending = false;
    this.release();
    if (keep === null) {
      this.status = d.status;
      this.t = d.status === "finished" ? this.lastTime() : d.time;
      this.setShown(rowsUpTo(buffer.time_s, this.t));
      if (this.status === "playing") this.anchor(this.t, performance.now());
    } else if (this.shown > cut) {
      this.setShown(cut);
    }
    if (this.plug.data.oil_temperature_C[0] !== d.plug_temperature) {
      this.plug.data = {time_s: [0, 1e6], oil_temperature_C: [d.plug_temperature, d.plug_temperature]};
    }
    this.timeRange.end = this.manual ? Math.max(30, this.t + 30) : this.end;
    this.revealEvents(true);
    this.fitRanges();
    this.draw(performance.now(), true);
    this.loop();
  }

  lastTime() {
    return this.length > 0 ? this.buffer.time_s[this.length - 1] : 0;
  }

  inView(figure) {
    return figure.visible && !this.outOfView.has(figure);
  }

  catchUp(figure) {
    // A figure back in view gets what it missed meanwhile.
    if (!this.inView(figure)) return;
    for (const source of this.played.get(figure) ?? []) this.sync(source);
    if (figure === this.characteristicFigure) this.drawCharacteristic();
  }

  energyShown() {
    return this.energyButton.getAttribute("aria-pressed") === "true";
  }

  setShown(count) {
    this.shown = count;
    this.version += 1;
    this.syncInView();
  }

  reveal(time) {
    const count = rowsUpTo(this.buffer.time_s, time, this.shown);
    if (count <= this.shown) return;
    this.shown = count;
    this.syncInView();
  }

  rowsOf(source) {
    // A played source shows the first `count` of its `rows`; what it holds stays theirs while `version` does.
    if (this.liveSources.has(source)) return {rows: this.buffer, count: this.shown, version: this.version};
    if (this.ghostSources.has(source)) return this.ghost;
    return null;
  }

  syncInView() {
    for (const [figure, sources] of this.played) {
      if (this.inView(figure)) for (const source of sources) this.sync(source);
    }
  }

  sync(source) {
    // Catch up: stream the rows shown since, or set them anew once the rows they came from have changed.
    const {rows, count, version} = this.rowsOf(source);
    const synced = this.synced.get(source) ?? {version: null, count: 0};
    if (synced.version === version && synced.count === count) return;
    const from = synced.version === version && synced.count < count ? synced.count : 0;
    const part = {};
    for (const name of this.columns.get(source)) part[name] = (rows[name] ?? NO_ROWS).subarray(from, count);
    if (from > 0) source.stream(part);
    else source.data = part;
    this.synced.set(source, {version, count});
  }

  revealEvents(force = false) {
    const events = this.model.run_events.data;
    const shownTime = this.shown > 0 ? this.buffer.time_s[this.shown - 1] : 0;
    const count = rowsUpTo(events.time_s, Math.max(shownTime, this.t));
    if (!force && count === this.events.data.time_s.length) return;
    // A setting's label, "set brake_torque = 10", keeps its identifier in every language.
    const label = (text) => (text.startsWith("set ") ? this.say("set") + text.slice(3) : this.say(text));
    const times = Array.from(events.time_s).slice(0, count);
    const labels = Array.from(events.label).slice(0, count).map(label);
    // The marks are in every run plot, five renderers to fill again: not when they are the ones shown.
    const shown = this.events.data;
    if (times.length === shown.time_s.length &&
        times.every((time, index) => time === shown.time_s[index] && labels[index] === shown.label[index])) return;
    this.events.data = {time_s: times, label: labels};
  }

  keepAsGhost() {
    // The previous run as it was shown: its rows are here already (a new run comes in a new buffer).
    this.ghost = {rows: this.buffer, count: this.shown, version: this.ghost.version + 1};
  }

  copyMeasured() {
    const data = this.model.measured.data;
    this.measured.data = {...data};
    const any = (data.time_s?.length ?? 0) > 0;
    if (any) this.putMeasuredOnFigures();
    for (const item of this.measuredLegend) item.visible = any;
    for (const renderer of this.measuredRenderers) renderer.visible = any;
    this.fitRanges();
    this.drawLegends();
  }

  putMeasuredOnFigures() {
    // With the first recording (app/bench/plots.py keeps them off): under the live lines.
    for (const item of this.measuredLegend) {
      const figure = this.doc.get_model_by_name(item.name.replace(/-measured$/, ""));
      if (figure.renderers.includes(item.renderers[0])) continue;
      const at = figure.renderers.findIndex((renderer) => this.liveSources.has(renderer.data_source));
      figure.renderers = [...figure.renderers.slice(0, at), ...item.renderers, ...figure.renderers.slice(at)];
    }
  }

  drawLegends() {
    for (const legend of this.legends) {
      const items = legend.items.map((item, index) => {
        if (!item.visible) return "";
        const glyph = item.renderers[0].glyph;
        const area = glyph.type === "VArea";
        const colour = (area ? glyph.fill_color?.value ?? glyph.fill_color :
          glyph.line_color?.value ?? glyph.line_color) || "#000";
        const dot = glyph.type === "Scatter" || area;
        const fill = (glyph.fill_color?.value ?? glyph.fill_color) || colour;
        const dash = (glyph.line_dash?.value ?? glyph.line_dash)?.length ? "dashed" : "solid";
        const swatch = dot ? `<span class="dot" style="background:${fill}"></span>` :
          `<span class="swatch" style="border-top-color:${colour};border-top-style:${dash}"></span>`;
        const shown = item.renderers.some((renderer) => renderer.visible);
        return `<button type="button" data-item="${index}" aria-pressed="${shown}">${swatch}${item.label.value}</button>`;
      }).join("");
      const style = legendStyle(this.model.present.length > 0 ? 18 : 12);
      const html = `${style}<div class="legend">${items}</div>`;
      const div = this.doc.get_model_by_name(`${legend.name}-html`);
      if (div.text !== html) div.text = html;  // a new text lays the page out again
    }
  }

  toggleLegendItem(legend, event) {
    const button = event.composedPath().find((node) => node.dataset?.item !== undefined);
    if (button === undefined) return;
    const item = legend.items[Number(button.dataset.item)];
    const shown = button.getAttribute("aria-pressed") !== "true";
    for (const renderer of item.renderers) renderer.visible = shown;
    button.setAttribute("aria-pressed", String(shown));
  }

  fitRanges() {
    // Each y axis spans every line it shows, the whole run's (shown or still to come), the ghost's and the
    // recording's, in the units shown.
    for (const figure of this.runFigures) {
      if (!figure.visible) continue;  // set when it is shown
      const bounds = new Map();
      for (const renderer of figure.renderers) {
        const field = renderer.glyph?.y?.field;
        if (field === undefined || !renderer.visible) continue;
        const source = renderer.data_source;
        const played = this.rowsOf(source);
        const values = (played === null ? source.data : played.rows)[field] ?? [];
        // The whole run, but the ghost only as it was shown.
        const end = this.ghostSources.has(source) ? Math.min(played.count, values.length) : values.length;
        const factor = renderer.glyph.y.transform ? renderer.glyph.y.transform.compute(1) : 1;
        const [low, high] = bounds.get(renderer.y_range_name) ?? [Infinity, -Infinity];
        let [min, max] = [low, high];
        for (let row = 0; row < end; row++) {
          const value = values[row];
          if (Number.isFinite(value)) {
            min = Math.min(min, value * factor);
            max = Math.max(max, value * factor);
          }
        }
        bounds.set(renderer.y_range_name, [min, max]);
      }
      for (const [name, [lowest, max]] of bounds) {
        // A stacked figure's areas rise from zero, below its lowest line.
        const min = figure.tags.includes("from-zero") ? Math.min(0, lowest) : lowest;
        if (!(min <= max)) continue;
        const pad = max > min ? 0.05 * (max - min) : Math.max(1, Math.abs(max)) * 0.05;
        const range = name === "default" ? figure.y_range : figure.extra_y_ranges.get?.(name) ??
          figure.extra_y_ranges[name];
        range.setv({start: min - pad, end: max + pad});
      }
    }
  }

  // --- playback --------------------------------------------------------------

  anchor(time, now) {
    this.anchorTime = time;
    this.anchorWall = now;
  }

  now() {
    if (this.status !== "playing") return this.t;
    const time = this.anchorTime + (performance.now() - this.anchorWall) / 1000 * this.speed;
    return Math.min(time, this.manual ? this.lastTime() : this.end);
  }

  setSpeed(speed) {
    if (this.status === "playing") {
      this.t = this.now();
      this.anchor(this.t, performance.now());
    }
    this.speed = speed;
  }

  loop() {
    if (this.status === "playing" && this.frame === null) {
      this.frame = requestAnimationFrame((now) => this.tick(now));
    }
  }

  tick(now) {
    this.frame = null;
    if (this.status !== "playing") return;
    let time = this.anchorTime + (now - this.anchorWall) / 1000 * this.speed;
    const last = this.lastTime();
    if (time > last) {
      // A manual run waits here for its next stretch; a scripted run has reached its end.
      time = Math.min(last, this.end);
      this.anchor(time, now);
    }
    if (this.stopAt !== null && time >= this.stopAt) {
      const stop = Math.max(this.stopAt, this.t);
      this.stopAt = null;
      this.pause(stop);
      return;
    }
    this.t = time;
    this.reveal(this.held ? Math.min(time, this.holdTime) : time);
    if (!this.held && time >= this.end - EPS && this.shown === this.length) {
      this.status = "finished";
      this.t = this.end;
      this.send({kind: "finished", time: this.t});
    } else if (this.manual && !this.extending && last < this.end - EPS &&
               (last - time) / this.speed < EXTEND_LEAD_S) {
      this.extending = true;
      this.send({kind: "extend", time});
    }
    if (this.manual && time > this.timeRange.end - 2) this.timeRange.end = time + 30;
    this.revealEvents();
    this.draw(now);
    this.loop();
  }

  play() {
    if (this.status === "playing") return;
    if (this.status === "finished") {
      // From the start again, without the bench actions: the server sends that run if it differs.
      this.t = 0;
      this.setShown(1);
      this.revealEvents(true);
      if (this.model.directive.user_actions > 0) this.holdAt(0);
    }
    this.status = "playing";
    this.anchor(this.t, performance.now());
    const seq = this.send({kind: "play", time: this.t});
    if (this.held) this.holdSeq = seq;
    this.draw(performance.now(), true);
    this.loop();
  }

  pause(time = this.now()) {
    if (this.status !== "playing") return;
    this.t = this.held ? Math.min(time, this.holdTime) : time;
    this.reveal(this.t);
    this.status = "paused";
    this.send({kind: "pause", time: this.t});
    this.draw(performance.now(), true);
  }

  reset() {
    this.status = "ready";
    this.t = 0;
    this.setShown(Math.min(1, this.length));
    this.revealEvents(true);
    this.send({kind: "reset"});
    this.draw(performance.now(), true);
  }

  act(action) {
    const time = this.now();
    if (this.status === "playing") this.holdAt(time);
    const seq = this.send({kind: "act", action, time});
    if (this.held) this.holdSeq = seq;
  }

  // --- drawing ---------------------------------------------------------------

  setUnits() {
    const units = this.model.units;
    for (const renderer of this.scaled) {
      const kind = renderer.tags[0];
      const transform = this.doc.get_model_by_name(`${kind}:${units[kind]}`);
      const glyph = renderer.glyph;
      glyph.y = {field: glyph.y.field, transform};
    }
    for (const [name, [label, kind]] of Object.entries(AXIS_LABELS)) {
      this.doc.get_model_by_name(name).axis_label = `${this.say(label)} [${this.say(UNIT_LABELS[units[kind]])}]`;
    }
    this.fitRanges();
  }

  benchNow() {
    const events = this.model.run_events.data;
    const index = rowsUpTo(events.time_s, this.t) - 1;
    if (index < 0) return this.initial;
    const state = {};
    for (const name of Object.keys(this.initial)) state[name] = events[name][index];
    return state;
  }

  draw(now, force = false) {
    const total = this.manual ? "" : ` ${this.say("of")} ${+this.end.toFixed(6)} s`;
    const clock = `${this.say(STATUS_TEXT[this.status])}|t = ${this.t.toFixed(2)} s${total} · ${this.say(this.title)}`;
    if (clock !== this.drawn.clock) {
      const [status, rest] = clock.split("|");
      this.clock.innerHTML = "";
      const strong = document.createElement("strong");
      strong.textContent = status;
      this.clock.append(strong, ` · ${rest}`);
      this.drawn.clock = clock;
    }
    this.drawSchematic();
    if (force || now - this.lastCharacteristic > CHARACTERISTIC_EVERY_MS) {
      this.drawCharacteristic();
      this.drawPowerFlow();
      this.lastCharacteristic = now;
    }
  }

  drawSchematic() {
    const bench = this.benchNow();
    const fill = this.shown > 0 ? this.buffer.fill[this.shown - 1] : 0;
    const d = this.model.directive;
    const locked = bench.brake_locked === 1;
    const brake = locked ? this.say("locked") : `${+d.brake_setting.toFixed(6)} N·m`;
    const key = [bench.motor_on, bench.clutch_engaged, locked, bench.plug_melted, bench.relay_tripped,
                 (100 * fill).toFixed(0), brake].join("|");
    if (key === this.drawn.schematic) return;
    this.drawn.schematic = key;
    const svg = this.schematic;
    const motor = bench.motor_on === 1;
    const clutch = bench.clutch_engaged === 1;
    const melted = bench.plug_melted === 1;
    const tripped = bench.relay_tripped === 1;
    const motorState = this.say(motor ? "on" : tripped ? "off, relay tripped" : "off");
    const set = (selector, property, value) => {
      const node = svg.querySelector(selector);
      if (node) node.style[property] = value;
    };
    set("#motor rect", "fill", motor ? "#7bc96f" : tripped ? "#e06666" : "#d9d9d9");
    set("#clutch-open", "display", clutch ? "none" : "inline");
    set("#clutch-closed", "display", clutch ? "inline" : "none");
    set("#clutch-closed rect", "fill", "#7bc96f");
    set("#brake-body", "fill", locked ? "#e06666" : "#f2c46d");
    set("#plug", "fill", melted ? "#e06666" : "#9e9e9e");
    set("#oil", "fillOpacity", (0.6 * fill).toFixed(3));
    const text = (selector, value) => {
      const node = svg.querySelector(selector);
      if (node) node.textContent = value;
    };
    text("#motor-label", this.say(motor ? "on" : tripped ? "tripped" : "off"));
    text("#brake-label", brake);
    this.statusLine.textContent = this.say(
      "Motor {motor} · {clutch} · {brake} · plug {plug} · fill {fill} %",
      {motor: motorState, clutch: this.say(clutch ? "clutch engaged" : "clutch released"),
       brake: this.say(locked ? "brake locked" : "brake released"),
       plug: this.say(melted ? "melted, oil drained" : "intact"), fill: (100 * fill).toFixed(0)});
  }

  drawPowerFlow() {
    // The power now along the line of Fig. 4, from the torques and speeds of the row on show.  The one
    // fluid torque acts on both wheels, so the coupling's efficiency is w2 / w1 = 1 - slip at every instant.
    if (this.shown === 0) return;
    const row = this.shown - 1;
    const b = this.buffer;
    const w = (column) => b[column][row] * Math.PI / 30;
    const fluid = b.fluid_torque_Nm[row];
    const turbine = fluid * w("turbine_speed_rpm");
    const pump = fluid * w("pump_speed_rpm");
    const brake = b.brake_torque_Nm[row] * w("turbine_speed_rpm");
    const power = (watts) => (Math.abs(watts) >= 1000 ? `${(watts / 1000).toFixed(2)} kW` : `${watts.toFixed(0)} W`);
    const efficiency = pump > 0 && turbine >= 0 ? `${(100 * turbine / pump).toFixed(1)} %` : "–";
    this.powerLine.textContent = this.say(
      "Power now: motor {motor} → clutch loss {clutch} → pump to oil {pump} → " +
      "hydraulic loss {loss} → turbine {turbine} → brake {brake}, flywheel {flywheel} · coupling efficiency " +
      "{efficiency}", {motor: power(b.motor_torque_Nm[row] * w("motor_speed_rpm")),
                       clutch: power(b.pump_torque_Nm[row] * (w("motor_speed_rpm") - w("pump_speed_rpm"))),
                       pump: power(pump), loss: power(b.hydraulic_loss_W[row]), turbine: power(turbine),
                       brake: power(brake), flywheel: power(turbine - brake), efficiency});
  }

  drawCharacteristic() {
    if (this.shown === 0 || !this.inView(this.characteristicFigure)) return;  // drawn once in view
    const row = this.shown - 1;
    const pump = this.buffer.pump_speed_rpm[row];
    const reference = this.model.characteristic.data;
    const scale = (pump / this.model.directive.characteristic_speed) ** 2;
    this.curve.data = {slip: reference.slip, torque_Nm: Array.from(reference.torque_Nm, (m) => m * scale),
                       compared_torque_Nm: Array.from(reference.compared_torque_Nm, (m) => m * scale)};
    const slip = this.buffer.slip[row];
    this.point.data = {slip: [Number.isNaN(slip) ? 1 : slip], torque_Nm: [this.buffer.fluid_torque_Nm[row]]};
    const [chosen, compared] = this.model.directive.characteristic_names ?? [];
    const names = chosen ? this.say(": {chosen} (dashed: {compared})", {chosen, compared}) : "";
    const title = this.say("Steady characteristic at {speed} rpm pump speed", {speed: pump.toFixed(0)}) + names;
    if (this.characteristicFigure.title.text !== title) this.characteristicFigure.title.text = title;
  }
}

export async function render({model, el}) {
  const player = new BenchPlayer(model, el);
  model.on("remove", () => player.stop());
  await player.start();
}
