// @ts-check
// The figures' legends, as HTML buttons in the Div above each figure (plots.py keeps Bokeh's legends off the
// figures: drawn on a canvas, a legend is drawn again with every frame, and even hidden it renders its items
// again whenever a renderer they name changes).  A click on an item hides or shows its lines.

/** @typedef {any} Model  a BokehJS model */

/**
 * `text` as HTML text: a label comes from a catalogue file, which anyone may write.
 * @param {string} text
 */
function escaped(text) {
  return text.replace(/[&<>"]/g, (character) => `&#${character.charCodeAt(0)};`);
}

/**
 * @typedef {object} Item  what a legend shows of one of its items
 * @property {string} label
 * @property {string} colour
 * @property {boolean} dot  a dot (points, areas), else a line
 * @property {boolean} dashed
 * @property {boolean} shown  whether its lines are shown
 */

/** @param {Model} property  a glyph's visual property: a value, or {value} (whose value may be null: none) */
const plainValue = (property) => (property !== null && typeof property === "object" && "value" in property ?
  property.value : property);

/**
 * @param {Model} legend  a Bokeh Legend
 * @returns {(Item | null)[]}  its items in order, null for one hidden
 */
export function legendItems(legend) {
  return legend.items.map((/** @type {Model} */ item) => {
    if (!item.visible) return null;
    const glyph = item.renderers[0].glyph;
    const area = glyph.type === "VArea";
    const colour = (area ? plainValue(glyph.fill_color) : plainValue(glyph.line_color)) || "#000";
    const dot = glyph.type === "Scatter" || area;
    return {label: item.label.value, colour: dot ? plainValue(glyph.fill_color) || colour : colour, dot,
      dashed: (plainValue(glyph.line_dash)?.length ?? 0) > 0,
      shown: item.renderers.some((/** @type {Model} */ renderer) => renderer.visible)};
  });
}

/**
 * A legend as HTML: one button per item (by its index), at `size` px.
 * @param {(Item | null)[]} items
 * @param {number} size
 */
export function legendHtml(items, size) {
  const buttons = items.map((item, index) => {
    if (item === null) return "";
    const swatch = item.dot ? `<span class="dot" style="background:${item.colour}"></span>` :
      `<span class="swatch" style="border-top-color:${item.colour};border-top-style:${item.dashed ? "dashed" : "solid"}"></span>`;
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

/**
 * Draw every legend into the Div above its figure; a Div whose text holds already is left alone (a new text
 * lays the page out again).
 * @param {Model[]} legends
 * @param {(name: string) => Model} named
 * @param {number} size  [px]
 */
export function drawLegends(legends, named, size) {
  for (const legend of legends) {
    const html = legendHtml(legendItems(legend), size);
    const div = named(`${legend.name}-html`);
    if (div.text !== html) div.text = html;
  }
}

/**
 * Hide or show the lines of the item clicked in `legend`'s Div.
 * @param {Model} legend
 * @param {Event} event
 */
export function toggleLegendItem(legend, event) {
  const button = event.composedPath().find((node) => node instanceof HTMLElement && node.dataset.item !== undefined);
  if (!(button instanceof HTMLElement)) return;
  const item = legend.items[Number(button.dataset.item)];
  const shown = button.getAttribute("aria-pressed") !== "true";
  for (const renderer of item.renderers) renderer.visible = shown;
  button.setAttribute("aria-pressed", String(shown));
}
