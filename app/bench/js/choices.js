// @ts-check
// A lesson's choices (app/lessons/view.py's ChoiceButtons): one button each, in a group named by the question;
// the chosen one pressed, as a screen reader says (aria-pressed) and as the eye sees (filled, bold, ticked).

const STYLE = `
  .choices { display: flex; flex-direction: column; gap: 4px; margin: 4px 0; }
  .choices button { font: inherit; font-size: var(--bokeh-font-size, 13px); text-align: left; padding: 4px 10px;
                    border: 1px solid #888; border-radius: 4px; background: #fff; color: #222; cursor: pointer; }
  .choices button[aria-pressed="true"] { background: #1565c0; border-color: #0d47a1; color: #fff; font-weight: bold; }
  .choices button[aria-pressed="true"]::before { content: "✓ "; }
  .choices button:disabled { cursor: default; }
  .choices button:disabled:not([aria-pressed="true"]) { color: #555; background: #f4f4f4; }
`;

/**
 * @typedef {object} ChoiceModel  ChoiceButtons' parameters
 * @property {string[]} options  the choices' texts, in the order offered
 * @property {number | null} value  the index of the chosen one in `options` (null: none yet)
 * @property {boolean} disabled
 * @property {string} label  the group's accessible name: the question
 * @property {(name: string, callback: () => void) => void} on
 */

/**
 * The choices' buttons, `value`'s pressed.
 * @param {ChoiceModel} model
 * @param {(index: number) => void} choose
 */
export function choiceButtons(model, choose) {
  return model.options.map((text, index) => {
    const button = document.createElement("button");
    button.type = "button";
    button.textContent = text;
    button.setAttribute("aria-pressed", String(model.value === index));
    button.disabled = model.disabled;
    button.addEventListener("click", () => choose(index));
    return button;
  });
}

/** @param {{model: ChoiceModel, el: HTMLElement}} component  Panel's ESM render arguments */
export function render({model, el}) {
  const style = document.createElement("style");
  style.textContent = STYLE;
  const group = document.createElement("div");
  group.className = "choices";
  group.setAttribute("role", "group");
  el.append(style, group);
  const draw = () => {
    group.setAttribute("aria-label", model.label);
    group.replaceChildren(...choiceButtons(model, (index) => { model.value = index; }));
  };
  for (const name of ["options", "value", "disabled", "label"]) model.on(name, draw);
  draw();
}
