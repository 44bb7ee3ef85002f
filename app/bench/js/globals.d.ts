// What the page's scripts find on `window`: BokehJS, loaded by Panel before this module (any-typed: the
// modules type their own data and read Bokeh's documented models through the `Model` alias).
declare global {
  interface Window {
    Bokeh: any;
  }
}
export {};
