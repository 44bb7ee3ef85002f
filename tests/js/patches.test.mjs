// The page's patches to BokehJS (app/bench/js/patches.js), on a fake `window.Bokeh`: applied only on the
// versions they were written for, each where its target is found, and a missing target said, not a crash.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {PATCHES, WRITTEN_FOR, applyPatches} from "../../app/bench/js/patches.js";

/** Bokeh's modules as far as the patches reach into them, each with its own unpatched target. */
function fakeModules() {
  return {
    "core/dom": {InlineStyleSheet: class { _update() {} }},
    "models/renderers/glyph_renderer": {GlyphRendererView: class { update_position() { this.positioned = true; } }},
  };
}

/** A fake `window.Bokeh` of `version`, whose `require` throws for a module it lacks, as Bokeh's does. */
function fakeBokeh(version, modules = fakeModules()) {
  return {
    version,
    modules,
    require(name) {
      if (!(name in modules)) throw new Error(`no module ${name}`);
      return modules[name];
    },
  };
}

/** A console that keeps what it is told. */
const fakeLog = () => ({warnings: [], warn(message) { this.warnings.push(message); }});

describe("applyPatches", () => {
  it("applies nothing on a Bokeh version the patches were not written for, and says so", () => {
    for (const version of ["3.8.2", "3.1.0", "4.0.0"]) {
      const bokeh = fakeBokeh(version);
      const log = fakeLog();
      assert.deepEqual(applyPatches(bokeh, log), [], version);
      assert.equal(log.warnings.length, 1);
      assert.match(log.warnings[0], new RegExp(`Bokeh ${version.replaceAll(".", "\\.")} is not one of`));
      const glyph = new bokeh.modules["models/renderers/glyph_renderer"].GlyphRendererView();
      glyph.update_position();
      assert.equal(glyph.positioned, true, "Bokeh's own kept");
    }
  });

  it("applies every patch on each version it was written for, quietly", () => {
    for (const minor of WRITTEN_FOR) {
      const log = fakeLog();
      assert.deepEqual(applyPatches(fakeBokeh(`${minor}.1`), log), PATCHES.map((patch) => patch.name));
      assert.deepEqual(log.warnings, []);
    }
  });

  it("patches what the patches say they spare", () => {
    const bokeh = fakeBokeh("3.10.0");
    applyPatches(bokeh, fakeLog());
    const {modules} = bokeh;

    // A <style> is written only when its text changes.
    const sheet = new modules["core/dom"].InlineStyleSheet();
    let writes = 0;
    let text = "a {}";
    sheet.el = {get textContent() { return text; }, set textContent(value) { writes += 1; text = value; }};
    sheet._update("a {}");
    sheet._update("b {}");
    assert.equal(writes, 1);
    assert.equal(text, "b {}");

    const glyph = new modules["models/renderers/glyph_renderer"].GlyphRendererView();
    glyph.update_position();
    assert.equal(glyph.positioned, undefined);
  });

  it("reports a patch whose target is missing and applies the others", () => {
    const modules = fakeModules();
    delete modules["models/renderers/glyph_renderer"]; // require throws for it
    modules["core/dom"] = {InlineStyleSheet: class {}}; // the module is there, its method is not
    const log = fakeLog();
    const applied = applyPatches(fakeBokeh("3.10.1", modules), log);
    const missing = ["a <style> is written only when its text changes", "glyph renderers' empty elements are not positioned"];
    assert.deepEqual(applied, PATCHES.map((patch) => patch.name).filter((name) => !missing.includes(name)));
    assert.equal(log.warnings.length, 2);
    for (const [index, name] of missing.entries()) {
      assert.ok(log.warnings[index].includes(`has no target for the patch "${name}"`), log.warnings[index]);
    }
  });
});
