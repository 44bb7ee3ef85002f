// @ts-check
// The bench of Fig. 4 drawn live (assets/bench.svg), its status line, and the power now along its line.

import {rowsUpTo} from "./buffers.js";
import {marked} from "./words.js";

/** @typedef {Record<string, number>} Bench  the bench's discrete state (columns.BENCH_STATE: 1 on, 0 off) */
/** @typedef {(key: string, values?: Record<string, string>) => string} Say */

/**
 * The bench's discrete state at `time` [s]: the state after the last event at or before it, else `initial`.
 * @param {Record<string, ArrayLike<number>>} events  the run's events, the bench after each
 * @param {number} time
 * @param {Bench} initial
 * @returns {Bench}
 */
export function benchAt(events, time, initial) {
  const index = rowsUpTo(events.time_s, time) - 1;
  if (index < 0) return initial;
  /** @type {Bench} */
  const state = {};
  for (const name of Object.keys(initial)) state[name] = events[name][index];
  return state;
}

/**
 * The power [W] now along the line of Fig. 4, from the torques and speeds of one row of the run.  The one fluid
 * torque acts on both wheels, so the coupling's efficiency is w2 / w1 = 1 - slip at every instant.
 * @param {Record<string, ArrayLike<number>>} run
 * @param {number} row
 */
export function powerFlow(run, row) {
  /** @param {string} column */
  const speed = (column) => (run[column][row] * Math.PI) / 30;
  const fluid = run.fluid_torque_Nm[row];
  const turbine = fluid * speed("turbine_speed_rpm");
  const pump = fluid * speed("pump_speed_rpm");
  const brake = run.brake_torque_Nm[row] * speed("turbine_speed_rpm");
  return {
    motor: run.motor_torque_Nm[row] * speed("motor_speed_rpm"),
    clutch: run.pump_torque_Nm[row] * (speed("motor_speed_rpm") - speed("pump_speed_rpm")),
    pump,
    loss: run.hydraulic_loss_W[row],
    turbine,
    brake,
    flywheel: turbine - brake,
    efficiency: pump > 0 && turbine >= 0 ? turbine / pump : null,
  };
}

/**
 * A power in whole watts below 1 kW, else in kW: decided on the watts as written, so that 999.7 W reads
 * "1.00 kW", not "1000 W", and a power a hair below zero "0 W", not "-0 W".
 * @param {number} watts
 * @param {string} [mark]  the decimal mark
 */
export function powerText(watts, mark = ".") {
  const whole = Number(watts.toFixed(0));
  return Math.abs(whole) >= 1000 ? `${marked((watts / 1000).toFixed(2), mark)} kW` : `${whole === 0 ? 0 : whole} W`;
}

/**
 * The line under the schematic: the power now from motor to brake, and the coupling's efficiency.
 * @param {ReturnType<typeof powerFlow>} flow
 * @param {Say} say
 * @param {string} [mark]  the decimal mark
 */
export function powerLine(flow, say, mark = ".") {
  const {efficiency, ...powers} = flow;
  /** @type {Record<string, string>} */
  const values = {efficiency: efficiency === null ? "–" : `${marked((100 * efficiency).toFixed(1), mark)} %`};
  for (const [name, watts] of Object.entries(powers)) values[name] = powerText(watts, mark);
  return say("page.power_line", values);
}

export class Schematic {
  /**
   * @param {HTMLElement} drawing  holds the SVG
   * @param {HTMLElement} status  the status line under it
   */
  constructor(drawing, status) {
    this.drawing = drawing;
    this.status = status;
    /** @type {string | null} */
    this.drawn = null;
  }

  /**
   * @param {Bench} bench
   * @param {number} fill  the oil fill now [-]
   * @param {number} brakeSetting  the released brake's torque [N·m]
   * @param {Say} say
   * @param {string} [mark]  the decimal mark
   */
  draw(bench, fill, brakeSetting, say, mark = ".") {
    const locked = bench.brake_locked === 1;
    const brake = locked ? say("page.brake_setting_locked") : `${marked(String(+brakeSetting.toFixed(6)), mark)} N·m`;
    const key = [bench.motor_on, bench.clutch_engaged, locked, bench.plug_melted, bench.relay_tripped,
      (100 * fill).toFixed(0), brake].join("|");
    if (key === this.drawn) return;
    this.drawn = key;
    const motor = bench.motor_on === 1;
    const clutch = bench.clutch_engaged === 1;
    const melted = bench.plug_melted === 1;
    const tripped = bench.relay_tripped === 1;
    /** @type {(selector: string, property: string, value: string) => void} */
    const set = (selector, property, value) => {
      const node = this.drawing.querySelector(selector);
      if (node instanceof SVGElement) node.style.setProperty(property, value);
    };
    set("#motor rect", "fill", motor ? "#7bc96f" : tripped ? "#e06666" : "#d9d9d9");
    set("#clutch-open", "display", clutch ? "none" : "inline");
    set("#clutch-closed", "display", clutch ? "inline" : "none");
    set("#clutch-closed rect", "fill", "#7bc96f");
    set("#brake-body", "fill", locked ? "#e06666" : "#f2c46d");
    set("#plug", "fill", melted ? "#e06666" : "#9e9e9e");
    set("#oil", "fill-opacity", (0.6 * fill).toFixed(3));
    /** @type {(selector: string, value: string) => void} */
    const text = (selector, value) => {
      const node = this.drawing.querySelector(selector);
      if (node) node.textContent = value;
    };
    text("#motor-label", say(motor ? "page.motor_on" : tripped ? "page.motor_tripped" : "page.motor_off"));
    text("#brake-label", brake);
    this.status.textContent = say("page.status_line", {
      motor: say(motor ? "page.motor_on" : tripped ? "page.motor_off_tripped" : "page.motor_off"),
      clutch: say(clutch ? "page.clutch_engaged" : "page.clutch_released"),
      brake: say(locked ? "page.brake_locked" : "page.brake_released"),
      plug: say(melted ? "page.plug_melted" : "page.plug_intact"),
      fill: (100 * fill).toFixed(0),
    });
  }

  /** Draw again at the next `draw`, in new words. */
  forget() {
    this.drawn = null;
  }
}
