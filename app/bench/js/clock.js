// @ts-check
// The playback clock: the run's time [s] at a wall-clock time [ms], at the playback speed.

/** @typedef {import("./messages").Status} Status */

export class Clock {
  /** @param {number} speed  [× real time] */
  constructor(speed) {
    /** @type {Status} */
    this.status = "ready";
    /** The run's time when not playing, or when last anchored [s]. */
    this.t = 0;
    this.speed = speed;
    this.anchorTime = 0;
    this.anchorWall = 0;
  }

  get playing() {
    return this.status === "playing";
  }

  /**
   * From wall-clock `wall` [ms] on, the run's time counts on from `time` [s].
   * @param {number} time
   * @param {number} wall
   */
  anchor(time, wall) {
    this.anchorTime = time;
    this.anchorWall = wall;
  }

  /**
   * The run's time [s] at wall-clock `wall` [ms], playing or not, no later than `limit` [s].
   * @param {number} wall
   * @param {number} limit
   */
  at(wall, limit) {
    if (!this.playing) return this.t;
    return Math.min(this.anchorTime + ((wall - this.anchorWall) / 1000) * this.speed, limit);
  }

  /**
   * The run's time [s] at the frame of wall-clock `wall` [ms]: no later than `last`, the last row there is
   * [s], and there it waits (a manual run for its next stretch; a scripted one has reached its `end`).
   * @param {number} wall
   * @param {number} last
   * @param {number} end
   */
  tick(wall, last, end) {
    const time = this.anchorTime + ((wall - this.anchorWall) / 1000) * this.speed;
    if (time <= last) return time;
    const waiting = Math.min(last, end);
    this.anchor(waiting, wall);
    return waiting;
  }

  /**
   * Play on at `speed` [× real time] from wall-clock `wall` [ms], with no jump in the run's time.
   * @param {number} speed
   * @param {number} wall
   * @param {number} limit  the latest time there is to show [s]
   */
  setSpeed(speed, wall, limit) {
    if (this.playing) {
      this.t = this.at(wall, limit);
      this.anchor(this.t, wall);
    }
    this.speed = speed;
  }
}
