// @ts-check
// The page's words in its language (BenchCanvas.words, keyed by their English), and what the figures and the
// schematic say, set in it.

/** @typedef {any} Model  a BokehJS model */

export class Words {
  /** @param {{words: Record<string, string>}} model  the bench's component */
  constructor(model) {
    this.model = model;
    /** @type {Map<Model | Node, [string, string]>} what each figure model and schematic text says in English */
    this.english = new Map();
  }

  /**
   * The words of `text` in the page's language, each `{name}` filled from `values`.
   * @param {string} text
   * @param {Record<string, string>} [values]
   */
  say(text, values) {
    const words = this.model.words[text] ?? text;
    return values ? words.replace(/\{(\w+)\}/g, (_, name) => values[name]) : words;
  }

  /**
   * Remember what the figures' titles, axes and legends and the schematic's labels say, to say it again in
   * another language; the axes whose labels carry a unit are named by figures.js instead.
   * @param {Iterable<Model>} models
   * @param {string[]} unitAxes
   * @param {ParentNode} schematic
   */
  remember(models, unitAxes, schematic) {
    for (const model of models) {
      if (model.type === "Title" && model.text) this.english.set(model, ["text", model.text]);
      if (model.type?.endsWith("Axis") && model.axis_label && !unitAxes.includes(model.name)) {
        this.english.set(model, ["axis_label", model.axis_label]);
      }
      if (model.type === "LegendItem") this.english.set(model, ["label", model.label.value]);
    }
    for (const node of schematic.querySelectorAll("text:not(.number):not([id])")) {
      this.english.set(node, ["textContent", node.textContent ?? ""]);
    }
  }

  /**
   * Say everything remembered, and every button under `root` marked with its English, in the page's language.
   * @param {ParentNode} root
   */
  apply(root) {
    for (const [model, [attribute, english]] of this.english) {
      const text = this.say(english);
      if (attribute === "label") model.label = {value: text};
      else /** @type {any} */ (model)[attribute] = text;
    }
    for (const button of root.querySelectorAll("button[data-english]")) {
      if (button instanceof HTMLElement) button.textContent = this.say(button.dataset.english ?? "");
    }
  }
}
