// The figures' legends as HTML (app/bench/js/legends.js): what each Bokeh legend item shows, and its button.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {legendHtml, legendItems} from "../../app/bench/js/legends.js";

/** A Bokeh LegendItem as far as legendItems reads it: its label, visibility and renderers' glyphs. */
const item = (label, glyph, {visible = true, shown = [true]} = {}) => ({
  label: {value: label},
  visible,
  renderers: shown.map((rendererVisible) => ({visible: rendererVisible, glyph})),
});

describe("legendItems", () => {
  it("shows a line's colour and dash, a scatter's and an area's fill as a dot, and null for a hidden item", () => {
    const legend = {
      items: [
        item("pump", {type: "Line", line_color: {value: "#1f77b4"}, line_dash: {value: []}}),
        item("compared", {type: "Line", line_color: "#ff7f0e", line_dash: [6, 3]}),
        item("measured", {type: "Scatter", line_color: {value: "#111"}, fill_color: {value: "#2ca02c"}}),
        item("brake work", {type: "VArea", fill_color: {value: "#8c564b"}}),
        item("hidden", {type: "Line", line_color: "#000"}, {visible: false}),
      ],
    };
    assert.deepEqual(legendItems(legend), [
      {label: "pump", colour: "#1f77b4", dot: false, dashed: false, shown: true},
      {label: "compared", colour: "#ff7f0e", dot: false, dashed: true, shown: true},
      {label: "measured", colour: "#2ca02c", dot: true, dashed: false, shown: true},
      {label: "brake work", colour: "#8c564b", dot: true, dashed: false, shown: true},
      null,
    ]);
  });

  it("counts an item shown while any of its renderers is, and draws a line of no colour black", () => {
    const glyph = {type: "Line", line_color: {value: null}};
    const [partly, none] = legendItems({items: [item("a", glyph, {shown: [false, true]}), item("b", glyph, {shown: [false]})]});
    assert.equal(partly.shown, true);
    assert.equal(partly.colour, "#000");
    assert.equal(none.shown, false);
  });
});

describe("legendHtml", () => {
  const items = [
    {label: "pump", colour: "#1f77b4", dot: false, dashed: false, shown: true},
    null,
    {label: "measured", colour: "#2ca02c", dot: true, dashed: true, shown: false},
  ];
  const buttons = (html) => [...html.matchAll(/<button [^>]*>.*?<\/button>/g)].map((match) => match[0]);

  it("makes a button per shown item, numbered by its index among all the items", () => {
    const [pump, measured] = buttons(legendHtml(items, 12));
    assert.match(pump, /data-item="0" aria-pressed="true"/);
    assert.match(measured, /data-item="2" aria-pressed="false"/);
    assert.ok(pump.endsWith("pump</button>") && measured.endsWith("measured</button>"));
  });

  it("draws a line's swatch in its colour and dash, and a dot in its colour", () => {
    const [pump, measured] = buttons(legendHtml([items[0], {...items[2], dot: false}, items[2]], 12));
    assert.match(pump, /class="swatch" style="border-top-color:#1f77b4;border-top-style:solid"/);
    assert.match(measured, /border-top-style:dashed/);
    assert.match(legendHtml([items[2]], 12), /class="dot" style="background:#2ca02c"/);
  });

  it("sets the legend's font size", () => {
    assert.match(legendHtml(items, 18), /font: 18px sans-serif/);
    assert.equal(buttons(legendHtml([null], 12)).length, 0);
  });

  it("writes a label as text, not as HTML", () => {
    const html = legendHtml([{label: "<b>M_T</b> & \"x\"", colour: "#000", dot: false, dashed: false, shown: true}], 12);
    assert.ok(html.includes("&#60;b&#62;M_T&#60;/b&#62; &#38; &#34;x&#34;</button>"), html);
    assert.ok(!html.includes("<b>"));
  });
});
