// @ts-check
// Playing the run the server sent, and telling the server what the page does.
//
// The server sends a run once (`run`, packed, with its `directive`): the rows after `directive.keep`, or all of
// them when `keep` is null.  The player keeps them (buffers.js), reveals them at the playback speed (clock.js)
// and tells the server what it does, with the playback time, as messages (protocol.py's requests).  Acting
// mid-run holds the reveal at the time of the action until the continuation arrives, or the server answers the
// request without one (it refused it), so that what has been shown never changes.

import {EPS, RunRows, rowsUpTo} from "./buffers.js";
import {Clock} from "./clock.js";

/** @typedef {import("./messages").RunDirective} RunDirective */
/** @typedef {import("./messages").Request} Request */
/** @typedef {import("./messages").Command} Command */
/** @typedef {import("./messages").Status} Status */

/** Wall-clock seconds of a manual run left when the next stretch is asked for. */
const EXTEND_LEAD_S = 10;

/**
 * @typedef {object} Stage  what the player shows on (page.js)
 * @property {() => void} shownChanged  more or other rows are shown
 * @property {() => void} runArrived  a new run (or a continuation) has been taken
 * @property {(now: number, force?: boolean) => void} draw  a frame at wall-clock `now` [ms]
 * @property {(time: number) => void} follow  a manual run's playback is at `time` [s]
 * @property {() => void} refused  the page was asked to play or act past a lesson's open question
 * @property {() => void} showFocus  a lesson's question or explanation is on show: its plot is brought into view
 */

export class Player {
  /**
   * @param {{send_msg: (message: Request) => void}} model  the bench's component
   * @param {number} speed  [× real time]
   */
  constructor(model, speed) {
    this.model = model;
    this.clock = new Clock(speed);
    this.run = new RunRows();
    /** @type {RunDirective | null} */
    this.directive = null;
    /** @type {Stage | null} */
    this.stage = null;
    this.held = false;
    this.holdTime = 0;
    /** The request whose answer lets a held reveal go on. */
    /** @type {number | null} */
    this.holdRequest = null;
    this.requests = 0;
    this.extending = false;
    /** @type {number | null} */
    this.stopAt = null;
    /** How far [s] a lesson lets the run be revealed now (its open question's time); null: to the end. */
    /** @type {number | null} */
    this.limit = null;
    /** @type {number | null} */
    this.frame = null;
  }

  get end() {
    return this.directive?.end ?? 0;
  }

  get manual() {
    return this.directive?.manual ?? false;
  }

  /** The run's time now [s]. */
  now() {
    return this.clock.at(performance.now(), this.manual ? this.run.lastTime() : this.end);
  }

  /**
   * Take the run published with `directive` (its rows `packed` in the order of `columns`).
   * @param {RunDirective} directive
   * @param {ArrayLike<number>} packed
   * @param {string[]} columns
   */
  take(directive, packed, columns) {
    if (directive.revision === this.directive?.revision) return;
    this.directive = directive;
    const cut = this.run.take(packed, columns, directive.keep, directive.ghost);
    this.extending = false;
    this.release();
    const clock = this.clock;
    if (directive.keep === null) {
      clock.status = directive.status;
      clock.t = directive.status === "finished" ? this.run.lastTime() : directive.time;
      this.setShown(rowsUpTo(this.run.columns.time_s, clock.t));
      if (clock.playing) clock.anchor(clock.t, performance.now());
    } else if (this.run.shown > cut) {
      this.setShown(cut);
    }
    this.stage?.runArrived();
    this.loop();
  }

  /** @param {number} count */
  setShown(count) {
    this.run.setShown(count);
    this.stage?.shownChanged();
  }

  /** @param {number} time */
  reveal(time) {
    if (this.run.reveal(time)) this.stage?.shownChanged();
  }

  /**
   * Send `request`; one that holds the reveal gets an id, whose answer (or a new run) lets it go on.
   * @param {Request} request
   */
  send(request) {
    if (this.held && "id" in request) {
      request.id = ++this.requests;
      this.holdRequest = request.id;
    }
    this.model.send_msg(request);
  }

  /** @param {Command} command  a message of the server's */
  onCommand(command) {
    if (command.kind === "hold") this.onHold();
    else if (command.kind === "cue") this.onCue(command.until, command.restart);
    else if (command.kind === "answered" && this.held && command.id === this.holdRequest) this.release();
    else if (command.kind === "show_focus") this.stage?.showFocus();
  }

  onHold() {
    // A change waits to act where the page is: hold there, and say where.
    const time = this.now();
    if (this.clock.playing) this.holdAt(time);
    this.send({kind: "held", status: this.clock.status, time, id: null});
  }

  /**
   * Play until `until` [s] (a lesson's next stop; null: the end), from the start if `restart`.
   * @param {number | null} until
   * @param {boolean} restart
   */
  onCue(until, restart) {
    this.stopAt = until;
    // The lesson goes on to its next stop: its new limit may arrive after this.
    if (this.limit !== null) this.limit = until;
    if (restart) this.reset();
    this.play();
  }

  /** @param {number} time */
  holdAt(time) {
    this.held = true;
    this.holdTime = time;
    this.holdRequest = null;
  }

  release() {
    this.held = false;
    this.holdRequest = null;
  }

  loop() {
    if (this.clock.playing && this.frame === null) this.frame = requestAnimationFrame((now) => this.tick(now));
  }

  /** @param {number} now  wall-clock [ms] */
  tick(now) {
    this.frame = null;
    const clock = this.clock;
    if (!clock.playing) return;
    const last = this.run.lastTime();
    const time = clock.tick(now, last, this.end);
    const stopAt = this.nextStop();
    if (stopAt !== null && time >= stopAt) {
      this.stopAt = null;
      this.pause(Math.max(stopAt, clock.t));
      return;
    }
    clock.t = time;
    this.reveal(this.held ? Math.min(time, this.holdTime) : time);
    if (!this.held && time >= this.end - EPS && this.run.shown === this.run.length) {
      clock.status = "finished";
      clock.t = this.end;
      this.send({kind: "finished", time: clock.t});
    } else if (this.manual && !this.extending && last < this.end - EPS && (last - time) / clock.speed < EXTEND_LEAD_S) {
      this.extending = true;
      this.send({kind: "extend", time});
    }
    if (this.manual) this.stage?.follow(time);
    this.stage?.draw(now);
    this.loop();
  }

  /** Where playing pauses next [s]: a cued stop or the lesson's limit, the earlier; null: nowhere. */
  nextStop() {
    const stops = [this.stopAt, this.limit].filter((stop) => stop !== null);
    return stops.length > 0 ? Math.min(...stops) : null;
  }

  /**
   * Set how far a lesson lets the run be revealed (null: to the end); playing past it pauses there.
   * @param {number | null} limit  [s]
   */
  setLimit(limit) {
    this.limit = limit;
  }

  /** Whether the lesson's limit forbids going on from time `t` [s] (an open question is there). */
  atLimit(t = this.clock.t) {
    return this.limit !== null && t >= this.limit - EPS;
  }

  play() {
    const clock = this.clock;
    if (clock.playing) return;
    if (this.atLimit(clock.status === "finished" ? 0 : clock.t)) {
      this.stage?.refused();
      return;
    }
    if (clock.status === "finished") {
      // From the start again, without the bench actions: the server sends that run if it differs.
      clock.t = 0;
      this.setShown(1);
      if ((this.directive?.user_actions ?? 0) > 0) this.holdAt(0);
    }
    clock.status = "playing";
    clock.anchor(clock.t, performance.now());
    this.send({kind: "play", time: clock.t, id: null});
    this.stage?.draw(performance.now(), true);
    this.loop();
  }

  pause(time = this.now()) {
    const clock = this.clock;
    if (!clock.playing) return;
    clock.t = this.held ? Math.min(time, this.holdTime) : time;
    this.reveal(clock.t);
    clock.status = "paused";
    this.send({kind: "pause", time: clock.t});
    this.stage?.draw(performance.now(), true);
  }

  reset() {
    const clock = this.clock;
    clock.status = "ready";
    clock.t = 0;
    this.setShown(Math.min(1, this.run.length));
    this.send({kind: "reset"});
    this.stage?.draw(performance.now(), true);
  }

  /** @param {import("./messages").Action} action */
  act(action) {
    if (this.limit !== null) {
      // A lesson's run is scripted: an action would change what its questions ask about.
      this.stage?.refused();
      return;
    }
    const time = this.now();
    if (this.clock.playing) this.holdAt(time);
    this.send({kind: "act", action, time, id: null});
  }

  /** Space plays and pauses. */
  toggle() {
    if (this.clock.playing) this.pause();
    else this.play();
  }

  /** @param {number} speed  [× real time] */
  setSpeed(speed) {
    this.clock.setSpeed(speed, performance.now(), this.manual ? this.run.lastTime() : this.end);
  }

  stop() {
    if (this.frame !== null) cancelAnimationFrame(this.frame);
    this.frame = null;
  }
}
