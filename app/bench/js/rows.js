// @ts-check
// The figures' views: each row of the page (a figure, or the legend above it) is a root of the figures'
// document, built into an element of its own, the rows in view first; the others once they come near the view;
// and a plot out of view is neither filled, painted nor rendered.
//
// Measured at 1366×768 (2026-12-18): the page shows its plots about 170 ms sooner than with every row built at
// once, and a page never scrolled builds three figures fewer (building them all right after the first paint
// left garbage that V8 collected during the second change of the fill: 30 ms).  A plot out of view is paused
// (Bokeh's own pause) and not rendered (content-visibility): each of its two canvases otherwise cost every frame
// of the page about 2 ms to commit, painted or not (17 ms a commit with all six plots, 6 ms with those in view).

/** @typedef {any} Model  a BokehJS model */
/** @typedef {any} View  a BokehJS view */

/** A row within a quarter of the window's height above or below the view is built. */
const NEARBY_MARGIN = "25% 0px";
/** The place a legend not built yet holds [px] (a figure holds its height). */
const LEGEND_HEIGHT_PX = 22;

export class Rows {
  /**
   * @param {Model} doc  the figures' document
   * @param {Set<Model>} plots  the figures whose views are watched in and out of view
   * @param {(figure: Model) => void} catchUp  a figure back in view gets what it missed meanwhile
   * @param {(row: Model, view: View) => void} built  a row's view has been built
   */
  constructor(doc, plots, catchUp, built) {
    this.doc = doc;
    this.plots = plots;
    this.catchUp = catchUp;
    this.built = built;
    /** The plots out of view, and those not built yet. */
    this.outOfView = new Set(plots);
    /** @type {Set<Model>} */
    this.unbuilt = new Set();
    /** @type {Map<Element, View>} */
    this.plotViews = new Map();
    this.stopped = false;
    const {ViewManager} = window.Bokeh.require("core/view_manager");
    this.views = new ViewManager([], window.Bokeh.index);
    doc.views_manager = this.views;
    this.viewport = new IntersectionObserver((entries) => {
      for (const {target, isIntersecting} of entries) this.inOrOut(this.plotViews.get(target), isIntersecting);
    });
  }

  /** @param {Model} figure */
  inView(figure) {
    return figure.visible && !this.outOfView.has(figure);
  }

  /**
   * Build the rows in view into `container`, painted with what their sources hold; the others hold their
   * places and are built as they come near the view.
   * @param {HTMLElement} container
   */
  async build(container) {
    const rows = this.doc.roots();
    /** @type {Map<Model, HTMLElement>} */
    this.holders = new Map(rows.map((/** @type {Model} */ row) => [row, document.createElement("div")]));
    container.append(...this.holders.values());
    const later = [];
    let below = false;
    for (const row of rows) {
      below ||= row.visible && this.holder(row).getBoundingClientRect().top >= innerHeight;
      if (below || !row.visible) {
        later.push(row);
        continue;
      }
      if (this.outOfView.delete(row)) this.catchUp(row);
      await this.buildRow(row);
    }
    this.unbuilt = new Set(later);
    this.building = Promise.resolve();
    /** @type {Map<Element, Model>} */
    const rowOf = new Map(later.map((row) => [this.holder(row), row]));
    this.nearby = new IntersectionObserver((entries) => {
      for (const {target, isIntersecting} of entries) if (isIntersecting) this.buildSoon(rowOf.get(target));
    }, {rootMargin: NEARBY_MARGIN});
    // The observer reports after the next frame is painted: the rows near the view are built after it.
    for (const row of later) {
      this.holdPlace(row);
      row.properties.visible.change.connect(() => this.holdPlace(row));
    }
    const {notifications} = this.doc.config;
    if (notifications != null) (await this.views.build_view(notifications)).build(container);
  }

  /** @param {Model} row */
  holder(row) {
    return /** @type {HTMLElement} */ (this.holders?.get(row));
  }

  /**
   * An unbuilt row holds its place, so that the page scrolls as far and the rows below it are where they will
   * be; a hidden one is built once it is shown near the view (observed again, it reports itself).
   * @param {Model} row
   */
  holdPlace(row) {
    if (!this.unbuilt.has(row) || this.nearby === undefined) return;
    const holder = this.holder(row);
    holder.style.height = row.visible ? `${row.height ?? LEGEND_HEIGHT_PX}px` : "0";
    this.nearby.unobserve(holder);
    this.nearby.observe(holder);
  }

  /**
   * One row a task, in the order they come near (top to bottom), so that a scroll goes on between them.
   * @param {Model} row
   */
  buildSoon(row) {
    if (!row.visible || !this.unbuilt.delete(row)) return;
    this.nearby?.unobserve(this.holder(row));
    this.building = this.building?.then(() => new Promise((next) => setTimeout(next, 0)))
      .then(() => this.buildRow(row));
  }

  /** @param {Model} row */
  async buildRow(row) {
    if (this.stopped) return;
    const view = await this.views.build_view(row);
    if (this.stopped) {
      view.remove();
      return;
    }
    const holder = this.holder(row);
    holder.style.height = "";  // the place it held
    const paused = this.outOfView.has(row);
    if (paused) view.pause();
    view.build(holder);
    if (paused) view.el.style.contentVisibility = "hidden";
    this.built(row, view);
    if (this.plots.has(row)) {
      this.plotViews.set(view.el, view);
      this.viewport.observe(view.el);
    }
  }

  /**
   * A plot scrolled out of view, or hidden, is neither filled nor painted nor rendered; back in view, it catches
   * up with the run, then paints.
   * @param {View} view
   * @param {boolean} inView
   */
  inOrOut(view, inView) {
    const figure = view.model;
    if (inView && this.outOfView.delete(figure)) {
      this.catchUp(figure);
      view.el.style.contentVisibility = "";
      view.unpause();
    } else if (!inView && !this.outOfView.has(figure)) {
      this.outOfView.add(figure);
      view.pause();
      view.el.style.contentVisibility = "hidden";
    }
  }

  stop() {
    this.stopped = true;
    this.viewport.disconnect();
    this.nearby?.disconnect();
    for (const view of this.views) view.remove();
    const documents = window.Bokeh.documents;
    if (documents.includes(this.doc)) documents.splice(documents.indexOf(this.doc), 1);
  }
}
