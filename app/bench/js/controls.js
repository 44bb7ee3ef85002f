// @ts-check
// The bench's own controls above its plots: Play, Pause, Reset, the energy plot's button and the clock; the
// bench buttons; the schematic and the status and power lines.

const STYLE = `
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

/** @typedef {(key: string, values?: Record<string, string>) => string} Say */

/** The schematic's text on a projector: at least this high on the screen [px], and this in its own units. */
const PRESENTED_SCHEMATIC_TEXT_PX = 20.5;
const PRESENTED_SCHEMATIC_TEXT_UNITS = 15;

/**
 * The size of the schematic's text in the drawing's own units for it to stand `px` high on the screen, however
 * the drawing is scaled to fit `box` (the SVG's element, its drawing centred inside it).
 * @param {{width: number, height: number}} box  [px]
 * @param {{width: number, height: number}} view  the drawing's viewBox [its units]
 * @param {number} px
 */
export function schematicTextUnits(box, view, px) {
  const scale = Math.min(box.width / view.width, box.height / view.height);
  return scale > 0 ? Math.max(PRESENTED_SCHEMATIC_TEXT_UNITS, px / scale) : PRESENTED_SCHEMATIC_TEXT_UNITS;
}
/** @typedef {[string, string, () => void]} ButtonSpec  its words' catalogue key, its class, what a click does */

/**
 * A row of buttons, each marked with its words' key (words.js says them again in another language).
 * @param {ButtonSpec[]} buttons
 * @param {Say} say
 */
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

/**
 * @param {string} tag
 * @param {string} className
 */
function element(tag, className) {
  const node = document.createElement(tag);
  node.className = className;
  return node;
}

export class Controls {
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
    const playback = bar([["page.play", "play", on.play], ["page.pause", "pause", on.pause],
      ["page.reset", "", on.reset], ["page.energy_plot", "", on.energy]], say);
    this.energyButton = /** @type {HTMLElement} */ (playback.lastChild);
    /** Play: where the page's skip link brings the keyboard (isSkipLink). */
    this.play = /** @type {HTMLElement} */ (playback.firstChild);
    this.energyButton.setAttribute("aria-pressed", "false");
    this.clock = element("span", "bench-clock");
    playback.appendChild(this.clock);
    const bench = bar(actions.map((action) => [`page.actions.${action}`, "bench", () => on.act(action)]), say);
    bench.setAttribute("role", "group");
    this.benchGroup = bench;
    this.schematic = element("div", "bench-schematic");
    this.schematic.innerHTML = schematic;
    const svg = /** @type {SVGSVGElement | null} */ (this.schematic.querySelector("svg"));
    if (svg) {
      // Scaled with the width, its text is sized again to read from the back of a room.
      new ResizeObserver(() => this.schematic.style.setProperty("--schematic-text",
        `${schematicTextUnits(svg.getBoundingClientRect(), svg.viewBox.baseVal, PRESENTED_SCHEMATIC_TEXT_PX).toFixed(1)}px`))
        .observe(svg);
    }
    this.notice = element("p", "bench-notice");
    this.notice.setAttribute("role", "status");
    this.statusLine = element("p", "bench-status");
    this.statusLine.setAttribute("aria-live", "polite");
    this.powerLine = element("p", "bench-status bench-power");
    this.plots = element("div", "bench-plots");
    el.append(style, playback, bench, this.notice, this.schematic, this.statusLine, this.powerLine, this.plots);
    /** @type {string | null} */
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
    this.clock.replaceChildren(strong, ` · ${rest}`);
  }
}

/**
 * Bokeh gives a slider's handle no accessible name: each takes its slider's title (app/widgets.py hides it from
 * sight, the number box above says the same).  A number box's arrow buttons repeat its arrow keys: out of the tab
 * order and the reader's.
 * @param {Document | ShadowRoot} root
 */
export function labelControls(root) {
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

/**
 * Whether a key press is the page's Space (play, pause): not while it types into or presses a control.
 * @param {KeyboardEvent} event
 */
export function isPlayKey(event) {
  if (event.key !== " " || event.repeat || event.ctrlKey || event.altKey || event.metaKey) return false;
  const target = event.composedPath()[0];
  return !(target instanceof HTMLElement && (target.isContentEditable || target.closest("[role=slider]") ||
    ["INPUT", "TEXTAREA", "SELECT", "BUTTON"].includes(target.tagName)));
}

/**
 * Whether a click (Enter too) is on the page's skip link, the banner's first Tab stop (app/design.py's SKIP_LINK),
 * which is in a shadow root of its own.
 * @param {Event} event
 */
export function isSkipLink(event) {
  const target = event.composedPath()[0];
  return target instanceof Element && target.closest("a.bench-skip") !== null;
}
