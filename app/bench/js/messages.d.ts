// Written by app/bench/protocol.py (typescript()); a test keeps it equal. Do not edit.

export type Status = "ready" | "playing" | "paused" | "finished";
export type Action = "motor_on" | "motor_off" | "clutch_engage" | "clutch_release" | "brake_lock" | "brake_release";
export type Extension = "katex" | "filedropper";

/** The page plays from ``time`` [s]. */
export interface Play {
  kind: "play";
  time: number;
  id?: number | null;
}

/** The page paused at ``time`` [s]. */
export interface Pause {
  kind: "pause";
  time: number;
}

/** The page went back to t = 0. */
export interface Reset {
  kind: "reset";
}

/** The page played the run to its end, ``time`` [s]. */
export interface Finished {
  kind: "finished";
  time: number;
}

/** A bench button pressed at playback time ``time`` [s]. */
export interface Act {
  kind: "act";
  action: Action;
  time: number;
  id?: number | null;
}

/** A manual run's playback at ``time`` [s] nears the end of what was computed. */
export interface Extend {
  kind: "extend";
  time: number;
}

/** The page holds its reveal at ``time`` [s], as ``Hold`` asked, in playback ``status``. */
export interface Held {
  kind: "held";
  status: Status;
  time: number;
  id?: number | null;
}

/** The page loaded extension ``name``'s files, or ``failed`` at that URL (``BenchCanvas.extensions``). */
export interface Loaded {
  kind: "loaded";
  name: Extension;
  failed?: string | null;
}

/** Hold the reveal where it is and tell the time (``Held``): changes wait to act there. */
export interface Hold {
  kind: "hold";
}

/** Play, from the start if ``restart``, and pause at ``until`` [s] (None: the end). */
export interface Cue {
  until: number | null;
  restart: boolean;
  kind: "cue";
}

/** The request ``id`` has been handled, and any run it made published. */
export interface Answered {
  id: number;
  kind: "answered";
}

/** A lesson's question or explanation is on show: bring the plot of the line in focus into view below it. */
export interface ShowFocus {
  kind: "show_focus";
}

/** How to show the run now published (``BenchCanvas.directive``). */
export interface RunDirective {
  revision: number;
  keep: number | null;
  status: Status;
  time: number;
  ghost: boolean;
  end: number;
  manual: boolean;
  title: string;
  user_actions: number;
  plug_temperature: number;
  trip_current: number | null;
  current_defined: boolean;
  brake_setting: number;
  characteristic_speed: number;
  characteristic_names: string[];
  initial: Record<string, number>;
}

/** What the page loads for an extension (``BenchCanvas.extensions``), in order: URLs as Panel writes them. */
export interface ExtensionFiles {
  scripts: string[];
  styles: string[];
}

/** The page's fixed tables (``BenchCanvas.tables``); their words the page says by key (``words``). */
export interface Tables {
  actions: Action[];
  columns: string[];
}

export type Request = Play | Pause | Reset | Finished | Act | Extend | Held | Loaded;
export type Command = Hold | Cue | Answered | ShowFocus;
