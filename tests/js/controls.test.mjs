// The schematic's text on a projector (app/bench/js/controls.js): sized in the drawing's units to stand 20 px
// high on the screen, however the drawing is scaled.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {schematicTextUnits} from "../../app/bench/js/controls.js";

const VIEW = {width: 900, height: 190};

describe("schematicTextUnits", () => {
  it("grows the text as the drawing shrinks, to stand the height asked for on the screen", () => {
    // 190 units drawn 95 px high: half size, so 20 px needs 40 units.
    assert.equal(schematicTextUnits({width: 1300, height: 95}, VIEW, 20), 40);
  });

  it("takes the scale of the side that limits the drawing, centred in a box of another shape", () => {
    assert.equal(schematicTextUnits({width: 450, height: 400}, VIEW, 20), 40);
  });

  it("keeps the projector's own size where the drawing is large", () => {
    assert.equal(schematicTextUnits({width: 2700, height: 570}, VIEW, 20), 15);
  });

  it("keeps its own size for a drawing not laid out yet", () => {
    assert.equal(schematicTextUnits({width: 0, height: 0}, VIEW, 20), 15);
  });
});
