// @ts-check
// The page's words in its language (BenchCanvas.words: the catalogue's page, figures, schematic, event and
// scenario_titles sections, by key), and what the figures and the schematic say, set in it.

/** @typedef {any} Model  a BokehJS model */

/** The prefix of the tag that holds a figure model's catalogue key (plots.WORD_TAG). */
const WORD_TAG = "word:";
/** The catalogue's section of FilePond's words, by its options' names (and `browse`, the link in `labelIdle`). */
const UPLOAD = "page.upload.";

/**
 * `text`, a number as JavaScript writes it, with `mark` for its decimal point.
 * @param {string} text
 * @param {string} mark
 */
export function marked(text, mark) {
  return mark === "." ? text : text.replace(".", mark);
}

/**
 * FilePond's options that word the upload (Panel's FileDropper) in the page's language: each of the catalogue's
 * `page.upload.*` by its option's name, the link of `labelIdle` as FilePond styles it, and the decimal mark of
 * the files' sizes.
 * @param {Record<string, string>} words  the page's words (BenchCanvas.words)
 * @param {string} mark
 * @returns {Record<string, string>}
 */
export function uploadLabels(words, mark) {
  /** @type {Record<string, string>} */
  const labels = {labelDecimalSeparator: mark};
  for (const [key, text] of Object.entries(words)) {
    if (key.startsWith(UPLOAD) && key !== `${UPLOAD}browse`) labels[key.slice(UPLOAD.length)] = text;
  }
  const browse = `<span class="filepond--label-action">${words[`${UPLOAD}browse`] ?? ""}</span>`;
  if (labels.labelIdle) labels.labelIdle = labels.labelIdle.replace("{browse}", browse);
  return labels;
}

export class Words {
  /** @param {{words: Record<string, string>, language: string}} model  the bench's component */
  constructor(model) {
    this.model = model;
    /** @type {Map<Model | Node, [string, string]>} each figure model's and schematic text's attribute and key */
    this.keys = new Map();
  }

  /**
   * The words of catalogue `key` in the page's language, each `{name}` filled from `values`; the key itself
   * when the catalogue lacks it, which the pseudo-language's browser test sees.
   * @param {string} key
   * @param {Record<string, string>} [values]
   */
  say(key, values) {
    const words = this.model.words[key] ?? key;
    return values ? words.replace(/\{(\w+)\}/g, (_, name) => values[name]) : words;
  }

  /** The page's decimal mark (the catalogue's format.decimal_mark). */
  get mark() {
    return this.model.words["format.decimal_mark"] ?? ".";
  }

  /**
   * Remember the keys of the figures' titles, axes and legends (their tags' "word:KEY", plots.py) and of the
   * schematic's labels (data-word), to say them again in another language; the axes whose labels carry a unit
   * are named by figures.js instead.
   * @param {Iterable<Model>} models
   * @param {string[]} unitAxes
   * @param {ParentNode} schematic
   */
  remember(models, unitAxes, schematic) {
    for (const model of models) {
      const tag = (model.tags ?? []).find((/** @type {unknown} */ tag) => typeof tag === "string" &&
        tag.startsWith(WORD_TAG));
      if (tag === undefined || unitAxes.includes(model.name)) continue;
      const attribute = model.type === "LegendItem" ? "label" : ["Title", "Label"].includes(model.type) ? "text" :
        model.type.endsWith("Tool") ? "description" : "axis_label";
      this.keys.set(model, [attribute, tag.slice(WORD_TAG.length)]);
    }
    for (const node of schematic.querySelectorAll("[data-word]")) {
      if (node instanceof SVGElement) this.keys.set(node, ["textContent", node.dataset.word ?? ""]);
    }
  }

  /**
   * Say everything remembered, and every button under `root` marked with its key, in the page's language.
   * @param {ParentNode} root
   */
  apply(root) {
    for (const [model, [attribute, key]] of this.keys) {
      const text = this.say(key);
      if (attribute === "label") model.label = {value: text};
      else /** @type {any} */ (model)[attribute] = text;
    }
    document.title = this.say("dashboard.title");
    // The browser's hyphenation, its reader's voice and its number boxes follow the page's language.
    document.documentElement.lang = this.model.language;
    for (const button of root.querySelectorAll("button[data-word]")) {
      if (button instanceof HTMLElement) button.textContent = this.say(button.dataset.word ?? "");
    }
  }
}
