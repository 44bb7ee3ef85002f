// @ts-check
// Every change this page makes to BokehJS itself, in one place.  Each patch names the Bokeh versions it was
// written and tested for, and what it saves as measured (benchmarks/ab_browser.py against the page without it,
// docs/performance.md); a patch whose saving does not show there is dropped.  On another version, or where its
// target is not found, Bokeh's own behaviour stays and the console says so.  The patches act on every Bokeh view of the page,
// Panel's widgets included, so each keeps Bokeh's result and spares only work.

/** The Bokeh minor versions the patches were written and tested for (Panel 1.9 ships 3.9, 1.10-1.11 3.10). */
export const WRITTEN_FOR = ["3.9", "3.10"];

/**
 * @typedef {object} Patch
 * @property {string} name
 * @property {string} saves  what it spares, as measured
 * @property {(load: (module: string) => any) => boolean} apply  patches; false if its target is missing
 */

/** @type {Patch[]} */
export const PATCHES = [
  {
    name: "a <style> is written only when its text changes",
    saves: "Bokeh's paint rewrote each renderer's <style>, mostly with the text it held; each rewrite made the " +
      "next style read recompute the page's styles: a change redrawn 12 ms sooner (55 ms against 67, " +
      "2026-12-21)",
    apply(load) {
      const sheet = load("core/dom")?.InlineStyleSheet?.prototype;
      if (!sheet?._update) return false;
      sheet._update = function (/** @type {string} */ css) {
        if (this.el.textContent !== css) this.el.textContent = css;
      };
      return true;
    },
  },
  {
    name: "glyph renderers' empty elements are not positioned",
    saves: "each paint set the position of every glyph renderer's element, which draws nothing itself, " +
      "invalidating the page's styles: a change redrawn 4 ms sooner (47 ms against 51, 2026-12-21)",
    apply(load) {
      const glyph = load("models/renderers/glyph_renderer")?.GlyphRendererView?.prototype;
      if (!glyph?.update_position) return false;
      glyph.update_position = () => {};
      return true;
    },
  },
];

/**
 * Apply every patch to `bokeh` (the page's `window.Bokeh`) if its version is one they were written for; the
 * names of those applied.
 * @param {{version: string, require: (module: string) => any}} bokeh
 * @param {{warn: (message: string) => void}} [log]
 */
export function applyPatches(bokeh, log = console) {
  const minor = String(bokeh.version).split(".").slice(0, 2).join(".");
  if (!WRITTEN_FOR.includes(minor)) {
    log.warn(`bench: Bokeh ${bokeh.version} is not one of ${WRITTEN_FOR.join(", ")}, which this page's patches were ` +
      "written for: Bokeh's own behaviour is kept (the page may be slower)");
    return [];
  }
  /** @param {string} module */
  const load = (module) => {
    try {
      return bokeh.require(module);
    } catch {
      return undefined;
    }
  };
  const applied = [];
  for (const patch of PATCHES) {
    if (patch.apply(load)) applied.push(patch.name);
    else log.warn(`bench: Bokeh ${bokeh.version} has no target for the patch "${patch.name}": Bokeh's own is kept`);
  }
  return applied;
}
