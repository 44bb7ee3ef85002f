"""The measured-data card: upload a recording or record the run, map its columns, align it, read the metrics, fit
the model."""

import html
import io

import panel as pn
import param

from model.importer import MAX_BYTES
from model.messages import Message

from ..i18n import message, render, word
from ..inputs import BY_PARAMETER, FIT_CHOICES
from ..widgets import number_input
from .state import MAX_SEED, RECORDERS, MeasuredSession


def _named(line, names):
    """A fit's result ``line`` (a Message, maybe around another) with the parameter it names as ``names`` has
    it: the page's words for the model's identifier."""
    values = {
        name: _named(value, names) if isinstance(value, Message) else value for name, value in line.values.items()
    }
    if "name" in values:
        values["name"] = names[values["name"]]
    return message(line.id, **values)


class MeasuredPanel(pn.viewable.Viewer):
    """Upload a recording or record the run, map its columns, align it, read the metrics, fit the model to it."""

    measured = param.ClassSelector(class_=MeasuredSession)
    language = param.String(default="en")

    def __init__(self, **params):
        super().__init__(**params)
        m = self.measured
        self.dropper = pn.widgets.FileDropper(
            accepted_filetypes=[".csv", ".txt"],
            max_file_size=f"{MAX_BYTES // 2**20}MB",
            multiple=False,
            sizing_mode="stretch_width",
        )
        self.dropper.param.watch(self._on_upload, "value")
        # Or a recording of the present run, by a simulated recorder, for a class without a bench.
        self.recorder = pn.widgets.Select(value="bench", width=400)
        self.seed = pn.widgets.IntInput(value=0, start=0, end=MAX_SEED, width=130)
        self.record = pn.widgets.Button(color="default", align="end")
        self.record.on_click(lambda _: m.record(self.recorder.value, self.seed.value))
        self.file = pn.pane.Str("", sizing_mode="stretch_width")
        self.download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(m.csv()), filename="recording.csv", color="light", disabled=True
        )
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.mapping = pn.widgets.TextAreaInput.from_param(m.param.mapping, height=70, sizing_mode="stretch_width")
        self.remap = pn.widgets.Button(color="default")
        self.remap.on_click(lambda _: m.remap())
        self.offset = number_input(m.param.offset, "", 0.05, width=150)
        self.align = pn.widgets.Button(color="default")
        self.align.on_click(lambda _: m.auto_align())
        self.table = pn.pane.DataFrame(None, sizing_mode="stretch_width", index=True)
        # Boxes to tick, named in the page's language: a MultiChoice would say "Remove item" in English.
        self.fit_label = pn.pane.HTML("", margin=(5, 10, 0, 10))
        self.fit_names = pn.widgets.CheckBoxGroup.from_param(m.param.fit_names, inline=True)
        self.fit = pn.widgets.Button(color="primary")
        self.fit.on_click(lambda _: m.start_fit())
        self.cancel = pn.widgets.Button(color="warning")
        self.cancel.on_click(lambda _: m.cancel_fit())
        self.apply = pn.widgets.Button(color="success", disabled=True)
        self.apply.on_click(lambda _: m.apply_fit())
        self.progress = pn.indicators.Progress(active=False, value=-1, width=200, visible=False)
        self.fit_text = pn.pane.Str("", sizing_mode="stretch_width")
        self.card = pn.Card(
            self.dropper,
            pn.Row(self.recorder, self.seed, self.record),
            self.file,
            self.download,
            self.error,
            pn.Row(self.mapping, self.remap),
            pn.Row(self.offset, self.align),
            self.table,
            pn.Row(pn.Column(self.fit_label, self.fit_names), self.fit, self.cancel, self.apply),
            self.progress,
            self.fit_text,
            collapsed=False,
            sizing_mode="stretch_width",
        )
        m.param.watch(self._on_recording, ["report", "filename", "reading"])
        m.param.watch(self._on_error, "error")
        m.param.watch(self._on_table, "table")
        m.param.watch(self._on_fit, ["fit_status", "fit_evaluations", "fit_message"])
        self.relabel()

    @param.depends("language", watch=True)
    def relabel(self):
        say = lambda key: word(key, self.language)  # noqa: E731
        self.dropper.label = say("measured.recording")
        self.recorder.param.update(
            label=say("measured.recorder"), options={say(key): preset for preset, key in RECORDERS.items()}
        )
        self.seed.label = say("measured.seed")
        self.record.label = say("measured.record")
        self.download.label = say("measured.download")
        self.mapping.param.update(label=say("measured.mapping"), description=say("measured.mapping_example"))
        self.remap.label = say("measured.apply_mapping")
        self.offset.label = say("measured.offset")
        self.align.label = say("measured.align")
        self.fit_names.label = say("measured.fit_names")
        self.fit_label.object = html.escape(self.fit_names.label)
        self.fit_names.options = {BY_PARAMETER[name].short[self.language]: name for name in FIT_CHOICES}
        self.table.decimal = say("format.decimal_mark")
        self.fit.label = say("measured.fit")
        self.cancel.label = say("measured.cancel")
        self.apply.label = say("measured.apply")
        self._on_recording()
        self._on_error()
        self._on_table()
        self._on_fit()

    def _on_upload(self, event):
        for filename, data in (event.new or {}).items():
            self.measured.load(filename, data if isinstance(data, bytes) else str(data).encode("utf-8"))

    def _on_recording(self, *_):
        m = self.measured
        if m.reading:
            text = render(m.reading, self.language)
        elif m.filename:
            # A simulated recording by what made it: the recorder, its seed, not a measurement.
            name = render(m.recording.origin, self.language) if m.simulated else m.filename
            text = "\n".join([name, *(render(line, self.language) for line in m.report)])
        else:
            text = word("measured.none", self.language, megabytes=MAX_BYTES // 2**20)
        # Panel's Str pane (1.9.6 and later) escapes its text: names from the upload are shown as typed.
        self.file.object = text
        self.card.title = (
            word("measured.title_simulated", self.language, **m.recording.origin.values)
            if m.simulated
            else word("measured.title", self.language)
        )
        self.download.param.update(filename=m.csv_filename() or self.download.filename, disabled=m.recording is None)

    def _on_error(self, *_):
        self.error.object = html.escape(render(self.measured.error, self.language))
        self.error.visible = bool(self.measured.error)

    def _on_table(self, *_):
        import pandas as pd

        say = lambda key: word(key, self.language)  # noqa: E731
        columns = {
            say("measured.column_rmse"): "rmse",
            say("measured.column_max_error"): "max_error",
            say("measured.column_r2"): "r2",
            say("measured.column_samples"): "samples",
        }
        # Each channel by its name and unit in the page's language: its errors are in that unit.
        rows = {
            say(f"columns.{channel}"): {label: row[name] for label, name in columns.items()}
            for channel, row in self.measured.table.items()
        }
        self.table.object = pd.DataFrame.from_dict(rows, orient="index") if rows else None

    def _on_fit(self, *_):
        m = self.measured
        running = m.fit_status == "running"
        self.progress.visible = self.progress.active = running
        self.apply.disabled = m.fit_status != "done"
        say = lambda key, **values: word(key, self.language, **values)  # noqa: E731
        if running:
            self.fit_text.object = say("measured.fitting", count=m.fit_evaluations)
        elif m.fit_status == "done":
            result = m.fit_result
            names = {name: BY_PARAMETER[name].short[self.language] for name in FIT_CHOICES}
            lines = [
                say("measured.fitted", line=_named(line, names), initial=result.initial[name])
                for name, line in zip(result.values, result.lines(), strict=True)
            ]
            lines.append(say("measured.rmse"))
            lines += [
                say(
                    "measured.rmse_change",
                    channel=say(f"columns.{channel}"),
                    before=result.before[channel]["rmse"],
                    after=row["rmse"],
                )
                for channel, row in result.after.items()
            ]
            self.fit_text.object = "\n".join(lines)
        else:
            self.fit_text.object = render(m.fit_message, self.language)

    def __panel__(self):
        return self.card
