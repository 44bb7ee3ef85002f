// @ts-check
// The scripts most pages never use (KaTeX, FilePond), loaded once the server names them in the component's
// `extensions` (app/on_demand.py): each extension once, its styles, then its scripts one after another (a
// script may use the one before it, as KaTeX's auto-render uses KaTeX), and then the server is told.

/** @typedef {import("./messages").ExtensionFiles} ExtensionFiles */
/** @typedef {import("./messages").Loaded} Loaded */

export class Loader {
  /**
   * @param {Document} doc  where the scripts and styles go (its head)
   * @param {(request: Loaded) => void} send  tells the server
   */
  constructor(doc, send) {
    this.doc = doc;
    this.send = send;
    /** The extensions loaded or loading. @type {Set<string>} */
    this.started = new Set();
  }

  /**
   * Load each extension of `extensions` not loaded or loading yet.  One that fails may be asked for again.
   * @param {Record<string, ExtensionFiles>} extensions
   */
  want(extensions) {
    for (const [name, files] of Object.entries(extensions)) {
      if (this.started.has(name)) continue;
      this.started.add(name);
      this.load(files).then(
        () => this.send({kind: "loaded", name: /** @type {Loaded["name"]} */ (name), failed: null}),
        (/** @type {string} */ url) => {
          this.started.delete(name);
          this.send({kind: "loaded", name: /** @type {Loaded["name"]} */ (name), failed: url});
        },
      );
    }
  }

  /**
   * Resolves once every file is in; rejects with the URL of the first that is not.
   * @param {ExtensionFiles} files
   */
  async load({scripts, styles}) {
    await Promise.all(styles.map((url) => this.add("link", {rel: "stylesheet", href: url}, url)));
    for (const url of scripts) await this.add("script", {src: url}, url);
  }

  /**
   * @param {"link" | "script"} tag
   * @param {Record<string, string>} attributes
   * @param {string} url
   * @returns {Promise<void>}
   */
  add(tag, attributes, url) {
    return new Promise((resolve, reject) => {
      const element = this.doc.createElement(tag);
      for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, value);
      element.addEventListener("load", () => resolve());
      element.addEventListener("error", () => reject(url));
      this.doc.head.append(element);
    });
  }
}
