"""Thin Panel views over ``BenchSession``: controls, plots, schematic, messages."""

import html
import io
import re
from pathlib import Path

import panel as pn
import param
from bokeh.layouts import column as bokeh_column
from panel.io import unlocked

from model.importer import MAX_BYTES

from .measured import MeasuredSession
from .plots import CharacteristicFigure, RunFigures
from .state import BENCH_ACTIONS, BenchSession

ASSETS = Path(__file__).resolve().parent.parent / "assets"
# The upload widget is built only when a user opens the measured-data card, so its script must be on every page.
pn.extension("filedropper")
TICK_MS = 50
"""Streaming period [ms]: 20 batches a second."""
FIT_POLL_MS = 150
"""How often a running fit's progress is shown [ms]."""
CHARACTERISTIC_EVERY = 5
"""Ticks between redraws of the steady characteristic while streaming."""
URL_FIELDS = {"mode": "mode", "fill_percent": "fill", "J1": "J1", "J2": "J2", "L": "L", "Phi": "Phi",
              "motor_model": "motor",
              "motor_torque": "motor_torque", "brake_torque": "brake_torque", "playback": "speed",
              "torque_unit": "torque_unit", "speed_unit": "speed_unit"}
BENCH_LABELS = {"motor_on": "Motor on", "motor_off": "Motor off", "clutch_engage": "Clutch engage",
                "clutch_release": "Clutch release", "brake_lock": "Brake lock", "brake_release": "Brake release"}


class NumberInput(pn.widgets.FloatInput):
    """A typed number, sent at once: Panel otherwise holds every change back 50 ms to merge bursts."""

    _debounce = 0


class Choice(pn.widgets.Select):
    """A select whose choice is sent at once (see NumberInput)."""

    _debounce = 0


class Schematic(pn.viewable.Viewer):
    """The bench of Fig. 4 (``assets/bench.svg``), coloured by the live state."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        super().__init__(**params)
        self._svg = (ASSETS / "bench.svg").read_text(encoding="utf-8")
        self._pane = pn.pane.HTML(self._render(), sizing_mode="stretch_width", height=215)

    def _render(self):
        bench = self.state.bench
        fill = self.state.simulator.state["fill"]
        motor, clutch, locked = bench["motor_on"], bench["clutch_engaged"], bench["brake_locked"]
        melted = bench["plug_melted"]
        style = f"""<style>
          #motor rect {{ fill: {'#7bc96f' if motor else '#d9d9d9'}; }}
          #clutch-open {{ display: {'none' if clutch else 'inline'}; }}
          #clutch-closed {{ display: {'inline' if clutch else 'none'}; }}
          #clutch-closed rect {{ fill: #7bc96f; }}
          #brake-body {{ fill: {'#e06666' if locked else '#f2c46d'}; }}
          #plug {{ fill: {'#e06666' if melted else '#9e9e9e'}; }}
          #oil {{ fill-opacity: {0.6 * fill:.3f}; }}
        </style>"""
        svg = re.sub(r'(<text id="motor-label"[^>]*>)[^<]*', rf"\g<1>{'on' if motor else 'off'}", self._svg)
        brake_text = "locked" if locked else f"{self.state.brake_torque:g} N·m"
        svg = re.sub(r'(<text id="brake-label"[^>]*>)[^<]*', rf"\g<1>{html.escape(brake_text)}", svg)
        status = (f"Motor {'on' if motor else 'off'} · clutch {'engaged' if clutch else 'released'} · "
                  f"brake {'locked' if locked else 'released'} · plug {'melted, oil drained' if melted else 'intact'}"
                  f" · fill {100 * fill:.0f} %")
        return f'{style}<div class="bench-schematic">{svg}</div><p class="bench-status">{status}</p>'

    def refresh(self):
        """Redraw if what it shows changed (the dashboard calls it with its other updates)."""
        html_text = self._render()
        if html_text != self._pane.object:
            self._pane.object = html_text

    def __panel__(self):
        return self._pane


class Controls(pn.viewable.Viewer):
    """The sidebar: mode, parameters with units, playback, bench buttons, units, download."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        super().__init__(**params)
        s = self.state
        self.mode = Choice.from_param(s.param.mode, name="Mode")
        self.fill = NumberInput.from_param(s.param.fill_percent, name="Oil fill [%]", step=5.0)
        self.j1 = NumberInput.from_param(s.param.J1, name="J1, pump side [kg·m²]", step=0.01)
        self.j2 = NumberInput.from_param(s.param.J2, name="J2, turbine side with flywheel [kg·m²]",
                                                   step=0.05)
        self.loss = NumberInput.from_param(s.param.L, name="Loss coefficient L [-]", step=0.1)
        self.phi = NumberInput.from_param(s.param.Phi, name="Inertance length Φ [m]", step=0.01)
        self.motor_model = Choice.from_param(
            s.param.motor_model, name="Motor", options={"Induction curve": "induction", "Constant torque": "constant"})
        self.motor_torque = NumberInput.from_param(s.param.motor_torque,
                                                             name="Motor torque, constant [N·m]", step=1.0)
        self.brake_torque = NumberInput.from_param(s.param.brake_torque, name="Brake torque [N·m]",
                                                             step=1.0)
        self.playback = NumberInput.from_param(s.param.playback, name="Playback speed [× real time]",
                                                         step=0.5)
        self.play = pn.widgets.Button(name="Play", button_type="success")
        self.pause = pn.widgets.Button(name="Pause", button_type="warning")
        self.reset = pn.widgets.Button(name="Reset", button_type="default")
        self.play.on_click(lambda _: s.play())
        self.pause.on_click(lambda _: s.pause())
        self.reset.on_click(lambda _: s.reset())
        self.bench_buttons = []
        for action in BENCH_ACTIONS:
            button = pn.widgets.Button(name=BENCH_LABELS[action], button_type="primary", width=130)
            button.on_click(lambda _, action=action: s.act(action))
            self.bench_buttons.append(button)
        self.torque_unit = pn.widgets.RadioButtonGroup.from_param(s.param.torque_unit, name="Torque unit",
                                                                  options={"N·m": "N m", "daN·m": "daN m"})
        self.speed_unit = pn.widgets.RadioButtonGroup.from_param(s.param.speed_unit, name="Speed unit",
                                                                 options={"rpm": "rpm", "rad/s": "rad/s"})
        self.download = pn.widgets.FileDownload(callback=lambda: io.StringIO(s.csv()), filename=s.csv_filename(),
                                                label="Download run (CSV)", button_type="light")
        s.param.watch(lambda _: setattr(self.download, "filename", s.csv_filename()), "mode")

    def __panel__(self):
        return pn.Column(
            self.mode, self.fill, self.j1, self.j2, self.loss, self.phi, self.motor_model, self.motor_torque,
            self.brake_torque,
            self.playback, pn.Row(self.play, self.pause, self.reset),
            pn.pane.Markdown("**Bench**", margin=(10, 5, 0, 5)),
            pn.GridBox(*self.bench_buttons, ncols=2),
            pn.pane.Markdown("**Units**", margin=(10, 5, 0, 5)), self.torque_unit, self.speed_unit,
            self.download, width=310)


class MeasuredPanel(pn.viewable.Viewer):
    """Upload a recording, map its columns, align it, read the metrics, fit the model to it."""

    measured = param.ClassSelector(class_=MeasuredSession)

    def __init__(self, **params):
        super().__init__(**params)
        m = self.measured
        self.dropper = pn.widgets.FileDropper(name="Measured recording", accepted_filetypes=[".csv", ".txt"],
                                              max_file_size=f"{MAX_BYTES // 2**20}MB", multiple=False,
                                              sizing_mode="stretch_width")
        self.dropper.param.watch(self._on_upload, "value")
        self.file = pn.pane.Str(f"No recording yet ({m.limit_text}; nothing is stored on the server).",
                                sizing_mode="stretch_width")
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.mapping = pn.widgets.TextAreaInput.from_param(
            m.param.mapping, name="Column mapping, one SOURCE_COLUMN=channel per line", height=70,
            description="For example: Drehzahl T [U/min]=turbine_speed_rpm", sizing_mode="stretch_width")
        self.remap = pn.widgets.Button(name="Apply mapping", button_type="default")
        self.remap.on_click(lambda _: m.remap())
        self.offset = NumberInput.from_param(m.param.offset, name="Time offset [s]", step=0.05, width=150)
        self.align = pn.widgets.Button(name="Align automatically", button_type="default")
        self.align.on_click(lambda _: m.auto_align())
        self.table = pn.pane.DataFrame(None, sizing_mode="stretch_width", index=True)
        self.fit_names = pn.widgets.MultiChoice.from_param(m.param.fit_names, name="Parameters to fit")
        self.fit = pn.widgets.Button(name="Fit", button_type="primary")
        self.fit.on_click(lambda _: m.start_fit())
        self.cancel = pn.widgets.Button(name="Cancel fit", button_type="warning")
        self.cancel.on_click(lambda _: m.cancel_fit())
        self.apply = pn.widgets.Button(name="Apply fitted values", button_type="success", disabled=True)
        self.apply.on_click(lambda _: m.apply_fit())
        self.progress = pn.indicators.Progress(active=False, value=-1, width=200, visible=False)
        self.fit_text = pn.pane.Str("", sizing_mode="stretch_width")
        m.param.watch(self._on_recording, ["report", "filename"])
        m.param.watch(self._on_error, "error")
        m.param.watch(self._on_table, "table")
        m.param.watch(self._on_fit, ["fit_status", "fit_evaluations", "fit_message"])

    def _on_upload(self, event):
        for filename, data in (event.new or {}).items():
            self.measured.load(filename, data if isinstance(data, bytes) else str(data).encode("utf-8"))

    def _on_recording(self, *_):
        m = self.measured
        # Panel's Str pane renders its text as HTML, so names from the upload are escaped here.
        self.file.object = html.escape(f"{m.filename}\n" + "\n".join(m.report))

    def _on_error(self, *_):
        self.error.object = html.escape(self.measured.error)
        self.error.visible = bool(self.measured.error)

    def _on_table(self, *_):
        import pandas as pd

        rows = {channel: {"RMSE": row["rmse"], "max error": row["max_error"], "R²": row["r2"],
                          "samples": row["samples"]} for channel, row in self.measured.table.items()}
        self.table.object = pd.DataFrame.from_dict(rows, orient="index") if rows else None

    def _on_fit(self, *_):
        m = self.measured
        running = m.fit_status == "running"
        self.progress.visible = self.progress.active = running
        self.apply.disabled = m.fit_status != "done"
        if running:
            self.fit_text.object = f"fitting: {m.fit_evaluations} simulations"
        elif m.fit_status == "done":
            result = m.fit_result
            lines = [f"{line}   (was {result.initial[name]:.6g})" for name, line in zip(result.values, result.lines(),
                                                                                       strict=True)]
            lines += ["RMSE before -> after:"]
            lines += [f"  {c}: {result.before[c]['rmse']:.4g} -> {row['rmse']:.4g}" for c, row in result.after.items()]
            self.fit_text.object = html.escape("\n".join(lines))
        else:
            self.fit_text.object = html.escape(m.fit_message)

    def __panel__(self):
        return pn.Card(
            self.dropper, self.file, self.error, pn.Row(self.mapping, self.remap),
            pn.Row(self.offset, self.align), self.table,
            pn.Row(self.fit_names, self.fit, self.cancel, self.apply), self.progress, self.fit_text,
            title="Measured data", collapsed=False, sizing_mode="stretch_width")


class Dashboard(pn.viewable.Viewer):
    """The whole page; streams the run while the session plays."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        params.setdefault("state", BenchSession())
        super().__init__(**params)
        s = self.state
        self.controls = Controls(state=s)
        self.measured = MeasuredSession(bench=s)
        # Built on demand: most sessions never upload, and the card's widgets cost page time and memory.
        self.open_measured = pn.widgets.Button(name="Measured data: upload, compare, fit", button_type="light")
        self.open_measured.on_click(self._show_measured_panel)
        self.measured_slot = pn.Column(self.open_measured, sizing_mode="stretch_width")
        self.measured.param.watch(self._on_measured, "revision")
        self.measured.param.watch(self._on_fit_status, "fit_status")
        self._fit_callback = None
        self.schematic = Schematic(state=s)
        self.figures = RunFigures(s.end_time, s.simulator.params.plug_temperature)
        self.characteristic = CharacteristicFigure()
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.warning = pn.pane.Alert("", alert_type="warning", visible=False, sizing_mode="stretch_width")
        self.clock = pn.pane.Markdown("", sizing_mode="stretch_width", height=30)
        self._callback = None
        self._ticks = 0
        s.param.watch(self._on_state, ["revision", "bench", "status", "error", "warnings", "torque_unit",
                                       "speed_unit"])
        self._on_revision()
        self._on_messages()

    def _on_state(self, *events):
        # One watcher and one unlocked block, so that a change reaches the browser as one message
        # and is painted once, rather than as a message per model (each may cost a repaint).
        changed = {event.name for event in events}
        with unlocked():
            if changed & {"torque_unit", "speed_unit"}:
                self._on_units()
            if "revision" in changed:
                self._on_revision()
            elif "bench" in changed:
                self.schematic.refresh()
            if "status" in changed:
                self._on_status()
            if changed & {"error", "warnings"}:
                self._on_messages()

    def _on_revision(self):
        s = self.state
        self.figures.show_run(s.run, self._x_end())
        self.figures.show_ghost(s.ghost)
        self.figures.show_events(s.simulator.events)
        self.figures.show_plug_temperature(s.simulator.params.plug_temperature)
        self.schematic.refresh()
        self._draw_characteristic()
        self._draw_clock()

    def _show_measured_panel(self, *_):
        self.measured_slot.objects = [MeasuredPanel(measured=self.measured)]

    def _on_measured(self, *_):
        with unlocked():
            self.figures.show_measured(self.measured.overlay())

    def _on_fit_status(self, *_):
        if self.measured.fit_status == "running" and self._fit_callback is None:
            self._fit_callback = pn.state.add_periodic_callback(self._poll_fit, period=FIT_POLL_MS)

    def _poll_fit(self):
        if not self.measured.poll() and self._fit_callback is not None:
            self._fit_callback.stop()
            self._fit_callback = None

    def _x_end(self):
        s = self.state
        return max(30.0, s.time + 30.0) if s.is_manual else s.end_time

    def _draw_characteristic(self):
        self.characteristic.show(*self.state.characteristic())

    def _draw_clock(self):
        s = self.state
        total = "" if s.is_manual else f" of {s.end_time:g} s"
        self.clock.object = f"**{s.status.capitalize()}** · t = {s.time:.2f} s{total} · {s.scenario.title}"

    def _on_messages(self):
        s = self.state
        self.error.object = html.escape(s.error)
        self.error.visible = bool(s.error)
        self.warning.object = "<br>".join(html.escape(w) for w in s.warnings)
        self.warning.visible = bool(s.warnings)

    def _on_units(self):
        self.figures.set_units(self.state.speed_unit, self.state.torque_unit)
        self.characteristic.set_unit(self.state.torque_unit)

    def _on_status(self):
        playing = self.state.status == "playing"
        if playing and self._callback is None:
            self._callback = pn.state.add_periodic_callback(self._tick, period=TICK_MS)
        elif not playing:
            self.stop()
        self._draw_clock()

    @staticmethod
    def _connected():
        """Whether a browser is still attached to this session (it may be gone long before it is destroyed)."""
        context = pn.state.curdoc.session_context if pn.state.curdoc is not None else None
        session = getattr(context, "session", None)
        return session is None or session.connection_count > 0

    def _tick(self):
        s = self.state
        if not self._connected():
            s.pause()
            return
        with unlocked():
            before = len(s.simulator.events)
            chunk = s.tick()
            if chunk is not None:
                self.figures.stream(chunk)
            if len(s.simulator.events) != before:
                self.figures.show_events(s.simulator.events)
            if s.is_manual and s.time > self.figures.x_range.end - 2.0:
                self.figures.x_range.end = self._x_end()
            self._ticks += 1
            if self._ticks % CHARACTERISTIC_EVERY == 0:
                self._draw_characteristic()
            self._draw_clock()

    def stop(self):
        """Stop streaming (pause, finish, or the session closing)."""
        if self._callback is not None:
            self._callback.stop()
            self._callback = None

    def close(self):
        """The session is closing: stop streaming, cancel a fit, stop following it."""
        self.stop()
        self.measured.stop()
        if self._fit_callback is not None:
            self._fit_callback.stop()
            self._fit_callback = None

    def sync_url(self, location):
        location.sync(self.state, URL_FIELDS, on_error=self.state.reject_url)

    def __panel__(self):
        # One Bokeh layout in one pane: every pane is a DOM component of its own for the browser to lay out.
        figures = [*self.figures.figures.values(), self.characteristic.figure]
        plots = pn.pane.Bokeh(bokeh_column(*figures, sizing_mode="stretch_width"), sizing_mode="stretch_width")
        main = pn.Column(self.clock, self.error, self.warning, self.schematic, plots,
                         self.measured_slot, sizing_mode="stretch_width")
        header = pn.pane.Markdown("## Fluid-coupling test bench", margin=(0, 10))
        return pn.Column(header, pn.Row(self.controls, main, sizing_mode="stretch_width"),
                         sizing_mode="stretch_width")


def create_app():
    """A new dashboard for one browser session, synced to its URL and cleaned up on close."""
    dashboard = Dashboard()
    if pn.state.location is not None:
        dashboard.sync_url(pn.state.location)
    pn.state.on_session_destroyed(lambda _context: dashboard.close())
    return dashboard
