// What the page's scripts find on `window`: BokehJS, loaded by Panel before this module (any-typed: the
// modules type their own data and read Bokeh's documented models through the `Model` alias), and FilePond and
// its validation plugins once loader.js has loaded the upload's scripts.
declare global {
  interface Window {
    Bokeh: any;
    FilePond?: {setOptions: (options: Record<string, unknown>) => unknown, registerPlugin: (...plugins: unknown[]) => void};
    FilePondPluginFileValidateType?: unknown;
    FilePondPluginFileValidateSize?: unknown;
  }
}
export {};
