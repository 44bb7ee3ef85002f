// The loader of the scripts a part of the page needs first (app/bench/js/loader.js), on a document that
// records what is appended to its head and lets the test say when each file has loaded or failed.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {Loader} from "../../app/bench/js/loader.js";

/** A document whose head keeps its elements; `settle(url, ok)` fires the element's load or error. */
function fakeDocument() {
  const appended = [];
  const doc = {
    head: {append: (element) => appended.push(element)},
    createElement: (tag) => {
      const listeners = {};
      return {
        tag,
        attributes: {},
        setAttribute(name, value) { this.attributes[name] = value; },
        addEventListener: (kind, listener) => { listeners[kind] = listener; },
        fire: (kind) => listeners[kind](),
      };
    },
  };
  const urlOf = (element) => element.attributes.src ?? element.attributes.href;
  const settle = (url, ok = true) => appended.find((element) => urlOf(element) === url).fire(ok ? "load" : "error");
  return {doc, appended: () => appended.map((element) => [element.tag, urlOf(element)]), settle};
}

const tick = () => new Promise((resolve) => setTimeout(resolve, 0));
const KATEX = {scripts: ["katex.js", "auto-render.js"], styles: ["katex.css"]};

describe("Loader", () => {
  it("adds the styles, then each script once the one before it has loaded, then tells the server", async () => {
    const {doc, appended, settle} = fakeDocument();
    const sent = [];
    const loader = new Loader(doc, (request) => sent.push(request));
    loader.want({katex: KATEX});
    await tick();
    assert.deepEqual(appended(), [["link", "katex.css"]]);
    settle("katex.css");
    await tick();
    assert.deepEqual(appended(), [["link", "katex.css"], ["script", "katex.js"]]);
    settle("katex.js");
    await tick();
    assert.deepEqual(appended().at(-1), ["script", "auto-render.js"]);
    assert.deepEqual(sent, []);
    settle("auto-render.js");
    await tick();
    assert.deepEqual(sent, [{kind: "loaded", name: "katex", failed: null}]);
  });

  it("loads an extension once, however often it is named", async () => {
    const {doc, appended, settle} = fakeDocument();
    const sent = [];
    const loader = new Loader(doc, (request) => sent.push(request));
    const files = {scripts: ["filepond.js"], styles: []};
    loader.want({filedropper: files});
    loader.want({filedropper: files});
    await tick();
    settle("filepond.js");
    await tick();
    loader.want({filedropper: files});
    await tick();
    assert.deepEqual(appended(), [["script", "filepond.js"]]);
    assert.deepEqual(sent, [{kind: "loaded", name: "filedropper", failed: null}]);
  });

  it("names the file that failed, stops there, and tries again when asked again", async () => {
    const {doc, appended, settle} = fakeDocument();
    const sent = [];
    const loader = new Loader(doc, (request) => sent.push(request));
    loader.want({katex: {scripts: KATEX.scripts, styles: []}});
    await tick();
    settle("katex.js", false);
    await tick();
    assert.deepEqual(sent, [{kind: "loaded", name: "katex", failed: "katex.js"}]);
    assert.deepEqual(appended(), [["script", "katex.js"]], "not the script that needs it");
    loader.want({katex: {scripts: KATEX.scripts, styles: []}});
    await tick();
    assert.deepEqual(appended(), [["script", "katex.js"], ["script", "katex.js"]]);
  });
});
