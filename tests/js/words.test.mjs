// The page's words (app/bench/js/words.js): a number in the page's decimal mark, and the upload's words as
// FilePond's options.
import assert from "node:assert/strict";
import {describe, it} from "node:test";

import {marked, uploadLabels, Words} from "../../app/bench/js/words.js";

describe("marked", () => {
  it("writes a number's point as the mark, and leaves a whole number and the point's own page alone", () => {
    assert.equal(marked("1.25", ","), "1,25");
    assert.equal(marked("12", ","), "12");
    assert.equal(marked("1.25", "."), "1.25");
  });
});

describe("Words.mark", () => {
  it("is the catalogue's format.decimal_mark, else the point", () => {
    assert.equal(new Words({words: {"format.decimal_mark": ","}, language: "fr"}).mark, ",");
    assert.equal(new Words({words: {}, language: "en"}).mark, ".");
  });
});

describe("uploadLabels", () => {
  const words = {
    "page.upload.labelIdle": "Glissez-déposez votre fichier ou {browse}",
    "page.upload.browse": "parcourez",
    "page.upload.labelMaxFileSize": "La taille maximale d'un fichier est de {filesize}",
    "page.play": "Lecture",
  };

  it("names FilePond's options by the catalogue's keys, the browse link as FilePond styles it", () => {
    assert.deepEqual(uploadLabels(words, ","), {
      labelDecimalSeparator: ",",
      labelIdle: 'Glissez-déposez votre fichier ou <span class="filepond--label-action">parcourez</span>',
      // FilePond fills its own fields.
      labelMaxFileSize: "La taille maximale d'un fichier est de {filesize}",
    });
  });
});
