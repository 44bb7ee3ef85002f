// @ts-check
// The browser side of the bench (app/bench/view.py's BenchCanvas): the server computes, the browser plays.
//
// player.js plays the run the server sent and tells the server what the page does; page.js shows it: the
// controls and schematic (controls.js, schematic.js), and the figures (figures.js), built from the server's JSON
// in a document of their own, a row at a time (rows.js), fed only while in view (sources.js).  patches.js holds
// what the page changes in BokehJS; loader.js loads the scripts a part of the page needs first (KaTeX,
// FilePond); messages.d.ts, written by app/bench/protocol.py, types what the two sides say to each other.

import {Loader} from "./loader.js";
import {BenchPage} from "./page.js";
import {applyPatches} from "./patches.js";
import {Player} from "./player.js";

applyPatches(window.Bokeh);

/** @param {{model: any, el: HTMLElement}} component  Panel's ESM render arguments */
export async function render({model, el}) {
  const player = new Player(model, model.speed);
  const page = new BenchPage(model, el, player);
  const loader = new Loader(document, (request) => {
    // Before the server is told, which then sends the upload's pond: it is made in the page's words.
    if (request.name === "filedropper" && request.failed === null) page.labelUpload();
    model.send_msg(request);
  });
  loader.want(model.extensions);
  model.on("extensions", () => loader.want(model.extensions));
  model.on("msg:custom", (/** @type {import("./messages").Command} */ command) => player.onCommand(command));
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
