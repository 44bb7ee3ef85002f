// @ts-check
// The steady characteristic under the run plots: torque against slip at the pump's speed now, the other
// characteristic dashed, and the operating point now.

/** @typedef {any} Model  a BokehJS model */
/** @typedef {(key: string, values?: Record<string, string>) => string} Say */
/** @typedef {{slip: ArrayLike<number>, torque_Nm: ArrayLike<number>, compared_torque_Nm: ArrayLike<number>}} Curve */

/**
 * The server's curve, computed at `referenceSpeed` [rpm] of the pump, at `pumpSpeed` [rpm]: at a given slip
 * the coupling's torque scales with the pump speed squared (the head of Eq. (11) and the flow both scale with
 * it).
 * @param {Curve} reference
 * @param {number} pumpSpeed
 * @param {number} referenceSpeed
 * @returns {{slip: ArrayLike<number>, torque_Nm: number[], compared_torque_Nm: number[]}}
 */
export function curveAt(reference, pumpSpeed, referenceSpeed) {
  const scale = (pumpSpeed / referenceSpeed) ** 2;
  return {slip: reference.slip, torque_Nm: Array.from(reference.torque_Nm, (torque) => torque * scale),
    compared_torque_Nm: Array.from(reference.compared_torque_Nm, (torque) => torque * scale)};
}

/**
 * Draw the curve and the operating point of one row of the run, and name them in the title.
 * @param {{figure: Model, curve: Model, point: Model}} plot
 * @param {Curve} reference  the server's curve
 * @param {import("./messages").RunDirective} directive
 * @param {{pump: number, slip: number, torque: number}} now  the pump speed [rpm], slip [-] and fluid torque
 *   [N·m] of the row on show
 * @param {Say} say
 */
export function drawCharacteristic(plot, reference, directive, now, say) {
  plot.curve.data = curveAt(reference, now.pump, directive.characteristic_speed);
  // A turbine and pump both at rest have no slip (0/0): drawn at stall.
  plot.point.data = {slip: [Number.isNaN(now.slip) ? 1 : now.slip], torque_Nm: [now.torque]};
  const [chosen, compared] = directive.characteristic_names;
  const names = chosen ? say("page.characteristic_names", {chosen, compared}) : "";
  const title = say("page.characteristic_title", {speed: now.pump.toFixed(0)}) + names;
  if (plot.figure.title.text !== title) plot.figure.title.text = title;
}
