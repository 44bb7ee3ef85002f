"""Every message the model gives a person, declared once: its id and its English template.

A ``Message`` is the English text, so a caller that prints it (the command line) needs nothing more; it
also carries the ``id`` of its template and the ``values`` of its fields, from which a dashboard words it in
another language (``app.i18n``).  A value may itself be a message, or a list of messages, worded piece by
piece: ``message("table.problems", file="x.toml", problems=[...])``.  Numbers are formatted by the
template's own format spec, in the language's decimal mark (``format.decimal_mark``; a number's ``!r`` too).

An id is ``group.name``.  The groups ``scenario``, ``table``, ``cli`` and ``api`` are what only a
scenario file, a characteristic table, the command line or a caller of the Python API can meet; the others
(``format``, ``parameter``, ``run``, ``recording``, ``fit``, ``summary``) a user of the dashboard meets too.
"""

import numbers
import string

SEPARATOR = "; "
"""Between the messages of a list, in English."""
DECIMAL_MARK = "."
"""Between a number's whole part and its fraction, in English."""

TEMPLATES = {
    # how messages are put together
    "format.list_separator": SEPARATOR,
    "format.decimal_mark": DECIMAL_MARK,
    "format.joined": "{parts}",
    # model/parameters.py
    "parameter.unknown": "unknown parameter {name!r}; known: {known}",
    "parameter.not_a_choice": "{name} = {value!r} is not valid; {name} must be one of {choices}",
    "parameter.not_a_number": "{name} must be a number in {range}, not {value!r}",
    "parameter.out_of_range": "{name} = {value!r} is outside its valid range {range}",
    "parameter.not_whole": "{name} = {value!r} must be a whole number in {range}",
    "parameter.r1_not_below_r2": "r1 = {r1:g} m must be smaller than r2 = {r2:g} m",
    "parameter.flywheel_not_below_J2": (
        "J_flywheel = {J_flywheel:g} kg m^2 must be smaller than J2 = {J2:g} kg m^2 "
        "(J2 includes the flywheel and the turbine wheel)"
    ),
    "parameter.compliant_without_flywheel": (
        "shafts = 'compliant' needs a flywheel of J_flywheel >= 0.0001 kg m^2 beyond meter 7 for the driven "
        "shaft to turn; J_flywheel is {J_flywheel:g} kg m^2"
    ),
    "parameter.armature_not_below_J1": (
        "J_armature = {J_armature:g} kg m^2 must be smaller than J1 = {J1:g} kg m^2 "
        "(J1 includes the clutch armature and the pump)"
    ),
    "parameter.Lm_not_below_Ls_Lr": "Lm = {Lm:g} H must be smaller than Ls and Lr (leakage must be positive)",
    "parameter.over_fill": (
        "fill {fill_percent:.0f} % is above the {limit_percent:.0f} % maximum: "
        "thermal expansion of the hot oil can overpressure the casing"
    ),
    # model/simulator.py and model/steady.py: what a run can refuse or warn of
    "run.plug_melted": (
        "the fusible plug melted at t = {time_s:.2f} s (oil at {oil_C:.0f} degC): "
        "the oil drains and the coupling stops transmitting torque"
    ),
    "run.relay_tripped": (
        "the motor's overload relay (class {relay_class}, set at {setting_A:g} A) tripped at t = {time_s:.2f} s "
        "with the motor drawing {current_A:.1f} A: the motor is off"
    ),
    "run.relay_still_hot": (
        "the overload relay tripped and is still hot: it can be reset, and the motor started, in about "
        "{wait_s:.0f} s (relay_class = {relay_class})"
    ),
    "run.scripted_start_refused": "t = {time_s:.2f} s, motor_on: {reason}",
    "run.fill_after_melt": "fill cannot be set after the fusible plug has melted; start a new run",
    "run.chattering": (
        "the bench switched {events} times by t = {time_s:.6g} s (clutch or brake chattering "
        "between stick and slip); change clutch_capacity, brake_torque or the inertias"
    ),
    "run.too_stiff": (
        "the bench is too stiff to simulate at t = {time_s:.6g} s: {part} has a time constant of "
        "{time_constant} (set by {names}); {advice}"
    ),
    "run.time_constant": "{seconds:.2g} s",
    "run.no_time_constant": "no finite time constant",
    "run.part_motor": "the motor",
    "run.part_fluid": "the fluid",
    "run.part_pump_shaft": "the pump shaft",
    "run.part_turbine_shaft": "the turbine shaft",
    "run.part_drive_shaft": "the compliant drive shaft",
    "run.part_driven_shaft": "the compliant driven shaft",
    "run.advice_motor": "raise J_motor or Rr, or use fewer pole pairs or a higher supply frequency",
    "run.advice_constant_motor": "lower motor_torque, raise J_motor, or use fewer pole pairs or a higher frequency",
    "run.advice_fluid": "raise Phi or lower L",
    "run.advice_pump_shaft": "raise J1",
    "run.advice_turbine_shaft": "raise J2",
    "run.advice_drive_shaft": "lower drive_stiffness or drive_damping, or raise J_armature",
    "run.advice_driven_shaft": "lower driven_stiffness or driven_damping, or raise J_flywheel",
    "run.no_steady_point": (
        "initial.steady: below its synchronous speed the motor gives at most {most_Nm:.3g} N m, "
        "so it cannot carry {name} = {load_Nm:.3g} N m; lower {name}, strengthen the "
        "motor, or give the initial speeds instead"
    ),
    # model/importer.py: a recording's problems, where they are, and what was read
    "recording.at_row_column": "row {row}, column {column!r}: {problem}",
    "recording.at_row": "row {row}: {problem}",
    "recording.at_column": "column {column!r}: {problem}",
    "recording.with_remedy": "{problem}; {remedy}",
    "recording.remedy_other_channel": "to read one of them as another channel, {map}",
    "recording.remedy_time": "name it 'Time [s]' or {map}",
    "recording.any_column": "COLUMN",
    "recording.any_channel": "CHANNEL",
    "recording.empty": "the file is empty",
    "recording.undecodable": "the file starts as {encoding} but cannot be decoded: {reason}",
    "recording.nul_bytes": "the file is binary or undecodable (it holds NUL bytes), not a CSV text",
    "recording.control_characters": ("the file is binary or undecodable (it holds control characters), not a CSV text"),
    "recording.too_large": "the file is {size_MiB:.1f} MiB, over the {limit_MiB:.0f} MiB limit",
    "recording.no_data_rows": "the file has a header but no data rows",
    "recording.no_table": (
        "no table found: a CSV needs a header row naming its columns, and columns separated by one of {separators}"
    ),
    "recording.mapped_to_no_channel": (
        "the mapping reads column {source!r} as {channel!r}, which is not a channel; channels: {channels}"
    ),
    "recording.mapped_column_missing": (
        "the mapping names column {source!r}, which the file does not have; its columns: {columns}"
    ),
    "recording.duplicated_channel": "columns {first!r} and {second!r} are both {channel}: duplicated channel",
    "recording.no_time_column": "no time column: none of {columns} is recognised as time",
    "recording.unknown_unit": "unit {unit!r} is not a {kind} unit this importer knows ({known})",
    "recording.kind_time": "time",
    "recording.kind_speed": "speed",
    "recording.kind_torque": "torque",
    "recording.kind_temperature": "temperature",
    "recording.kind_velocity": "velocity",
    "recording.kind_energy": "energy",
    "recording.kind_power": "power",
    "recording.kind_ratio": "ratio",
    "recording.kind_current": "current",
    "recording.neither_number_nor_timestamp": "{cell!r} is neither a number nor a timestamp",
    "recording.timestamps_unreadable": "the timestamps cannot be read",
    "recording.not_a_number": "{cell!r} is not a number",
    "recording.not_finite": "{cell!r} is too large a number: it overflows to infinity here",
    "recording.too_many_columns": "the header has {count} columns, more than the {limit} a recording may have",
    "recording.header_cell_too_long": (
        "a header cell of {length} characters is longer than the {limit} a column's name may have"
    ),
    "recording.time_not_increasing": "time {time_s:g} s does not increase (previous {previous_s:g} s)",
    "recording.time_not_finite": "time holds values that are not finite",
    "recording.mapped": "{source!r} -> {channel}",
    "recording.simulated": "{scenario} simulated with the recorder {recorder!r} (seed {seed}): not a measurement",
    "recording.time_scaled": "time: {unit} -> s (x {factor:g})",
    "recording.scaled": "{channel}: {unit} -> {target} (x {factor:g})",
    "recording.converted": "{channel}: {unit} -> {target}",
    "recording.timestamps": "time: timestamps -> s from {first}",
    "recording.empty_cells": "{count} empty cells read as missing values",
    "recording.ignored_columns": "ignored columns: {columns}",
    "recording.ignored_many": "{count} columns ignored, the first: {columns}",
    "recording.rows": "{rows} rows read, {skipped} skipped",
    # model/fit.py
    "fit.no_names": "name at least one parameter to fit; fittable: {fittable}",
    "fit.not_fittable": "{name!r} cannot be fitted; fittable: {fittable}",
    "fit.twice": "each parameter may be fitted once",
    "fit.L_with_table": (
        "L has no effect with the characteristic table {table!r}, which sets the loss coefficient itself; "
        "fit Phi, or use characteristic = 'paper'"
    ),
    "fit.no_channel": "the recording has no channel to fit: it needs a speed, torque or temperature",
    "fit.no_overlap": "the recording and the run do not overlap with offset {offset_s:g} s",
    "fit.not_finite": "the recording's {channel} holds an infinite value: it cannot be fitted",
    "fit.undetermined": (
        "the recording cannot tell {names}: the uncertainty would be infinite (no channel compared depends on "
        "it, or two unknowns trade off exactly); fit fewer parameters or compare more channels"
    ),
    "fit.cancelled": "fit cancelled after {evaluations} simulations",
    "fit.value": "{name} = {value:.6g} ± {stderr:.2g}",
    "fit.value_unit": "{name} = {value:.6g} ± {stderr:.2g} {unit}",
    "fit.at_lower_bound": "{line}   (at its lower bound: the best value may lie beyond the valid range)",
    "fit.at_upper_bound": "{line}   (at its upper bound: the best value may lie beyond the valid range)",
    # model/simulator.py and model/scenario.py: a run's logged events, as its plots mark them
    "event.motor_on": "motor on",
    "event.motor_off": "motor off",
    "event.clutch_engage": "clutch engage",
    "event.clutch_release": "clutch release",
    "event.brake_lock": "brake lock",
    "event.brake_release": "brake release",
    "event.set": "set {changes}",
    "event.clutch_locked": "clutch locked",
    "event.clutch_slipping": "clutch slipping",
    "event.turbine_held": "turbine held",
    "event.turbine_turning": "turbine turning",
    "event.plug_melted": "fusible plug melted",
    "event.drained": "coupling drained",
    "event.relay_tripped": "relay tripped",
    "event.motor_on_refused": "motor on refused: relay tripped",
    # model/summary.py: the figures of a run
    "summary.peak_turbine_torque": "Peak turbine torque M_T",
    "summary.steady_slip": "Slip in steady running",
    "summary.time_to_stop": "Time to stop the turbine",
    "summary.peak_oil_temperature": "Peak oil temperature",
    # model/scenario.py: a scenario file
    "scenario.not_a_number": "{field} must be a number in [{low:g}, {high:g}] {unit}, not {value!r}",
    "scenario.out_of_range": "{field} = {value!r} is outside its valid range [{low:g}, {high:g}] {unit}",
    "scenario.not_a_table": "{field} must be a table, not {value!r}",
    "scenario.unknown_initial": "initial.{key} is not a known field; known: {known}",
    "scenario.initial_choice": "initial.{key} must be one of {choices}, not {value!r}",
    "scenario.steady_not_boolean": "initial.steady must be true or false, not {value!r}",
    "scenario.steady_with_speed": "initial.steady = true computes the speeds; remove initial.{key}",
    "scenario.steady_needs_drive": "initial.steady = true needs initial.motor = 'on' and initial.clutch = 'engaged'",
    "scenario.in_field": "{field}: {problem}",
    "scenario.time_missing": "{field}.time is missing",
    "scenario.action_missing": "{field}.action is missing; actions: {actions}",
    "scenario.unknown_action": "{field}.action {action!r} is not a known action; actions: {actions}",
    "scenario.action_takes_no_values": "{field}: action {action!r} takes no values, got {names}",
    "scenario.set_needs_values": "{field}: action 'set' needs at least one parameter, such as brake_torque = 10",
    "scenario.not_live": "{field}.{name} cannot change during a run; set it in [parameters]",
    "scenario.unknown_field": "{key} is not a known scenario field; known: {known}",
    "scenario.duration_missing": "duration is missing: give the run length in seconds, such as duration = 10",
    "scenario.duration_not_positive": "duration must be positive, in (0, {most_s:g}] s",
    "scenario.initial_missing": "[initial] is missing: give at least motor, clutch and brake",
    "scenario.events_not_a_list": "events must be a list of [[events]] tables",
    "scenario.events_out_of_order": (
        "events[{index}].time = {time_s:g} s is earlier than events[{previous}].time = {previous_s:g} s: "
        "events must be in time order"
    ),
    "scenario.not_text": "{key} must be text, not {value!r}",
    "scenario.unreadable": "cannot read scenario file {path!r}: {reason}",
    "scenario.not_toml": "{file} is not valid TOML: {reason}",
    "scenario.unknown": "unknown scenario {source!r}: give a built-in ({builtins}) or a .toml file",
    "scenario.rigid_start": (
        "coupling = 'rigid' joins pump and turbine: start them at one speed with no "
        "fluid velocity, and give the speeds rather than initial.steady"
    ),
    # model/characteristic.py: a characteristic table file
    "table.unreadable": (
        "characteristic table {file}: {reason}; it needs source, service_fill, fill_exponent, slip and capacity_factor"
    ),
    "table.problems": "characteristic table {file}: {problems}",
    "table.lengths": "slip and capacity_factor must be two lists of 3 to {most} numbers",
    "table.slip_not_rising": "slip must rise strictly from 0 through 1, and end at 2 at most",
    "table.factor_sign": "capacity_factor must be 0 at no slip and positive beyond",
    "table.service_fill": "service_fill must be in (0, 1]",
    "table.fill_exponent": "fill_exponent must be in [0, 5]",
    # model/cli.py
    "cli.expects_assignment": "{option} expects NAME=VALUE, such as {example}, not {text!r}",
    "cli.not_seconds": "{option} must be a number of seconds, not {text!r}",
    "cli.seed_without_recorder": "--seed sets a recorder's noise; give --recorder too",
    "cli.duration_out_of_range": "--duration must be in (0, 100000] s, not {text}",
    "cli.cannot_write": "cannot write {path!r}: {reason}",
    "cli.map_option": "add --map {option}",
    "cli.no_common_channel": "the recording and the run share no channel over a common time span",
    "cli.exclude_syntax": (
        "--exclude expects CHANNEL[,CHANNEL...]=START:END in seconds with START before END, "
        "such as --exclude pump_torque_Nm,turbine_torque_Nm=1.0:1.1, not {text!r}"
    ),
    # what a caller of the Python API passes
    "api.option_out_of_range": "{name} must be a number in ({low:g}, {high:g}], not {value!r}",
    "api.step_unstable": (
        "step = {step:g} s is above {limit:.4g} s, the longest step at which the paper's scheme stays stable "
        "on this bench; give a shorter step or method = 'adaptive'"
    ),
    "api.unknown_method": "method must be one of {methods}, not {method!r}",
    "api.unknown_action": "unknown action {action!r}; actions: {actions}",
    "api.action_takes_no_values": "action {action!r} takes no values, got {names}",
    "api.set_needs_values": "action 'set' needs at least one parameter, such as brake_torque=10",
    "api.not_live": "{name} cannot change during a run; start a new run with it",
    "api.restore_later": "cannot restore a checkpoint at t = {checkpoint_s:g} s, after the present t = {time_s:g} s",
    "api.map_argument": "pass mapping={{{source!r}: {channel!r}}}",
    "api.cannot_read_recording": "cannot read {path!r}: {reason}",
    "api.groups_need_fill": (
        "fill = {fill!r}: the groups of Eq. (17) scale with the circulating oil, so they need a fill above 0"
    ),
    "api.unknown_response_input": "input must be one of {inputs}, not {input!r}",
    "api.unknown_response_output": "output must be one of {outputs}, not {output!r}",
    "api.response_frequencies": "frequencies must be a list of positive, finite numbers of hertz",
    "api.response_turbine_held": (
        "the brake holds the turbine at brake_torque = {load_Nm:g} N m, so no ripple passes it; "
        "lower brake_torque below the coupling's stall torque"
    ),
    "api.response_no_steady_point": "the motor cannot carry brake_torque = {load_Nm:g} N m below synchronism",
    "api.response_no_torque": "the {input} ripple is a share of a torque that is 0 here; give it a torque",
    "api.unknown_recorder": "recorder must be a Recorder or one of {choices}, not {name!r}",
    "api.torques_need_samples": "torques from speeds need at least 3 samples, not {samples}",
    "api.exclude_not_mapping": (
        "exclude must map channels to lists of (start, end) in seconds, "
        "such as {{'turbine_torque_Nm': [(1.0, 1.1)]}}, not {value}"
    ),
    "api.exclude_not_intervals": (
        "exclude[{channel!r}] must be a list of (start, end) pairs of seconds, such as [(1.0, 1.1)], not {value}"
    ),
    "api.exclude_reversed": "exclude: {channel}'s interval {start:g} to {end:g} s must start before it ends",
    "api.exclude_channel": "exclude names {channel!r}, which the fit does not compare; it compares {channels}",
    "api.exclude_everything": "exclude leaves no sample to fit",
}
"""Id -> English template; ``{field}`` as ``str.format`` takes it."""

ENGLISH_ONLY = ("scenario", "table", "cli", "api")
"""The groups of ids no user of the dashboard meets (module docstring)."""


class Message(str):
    """A text for a person: its English, with the ``id`` of its template and the ``values`` of its fields.

    A ``str``, so every caller that prints, joins or compares it goes on working; it pickles with its id and
    values (it crosses from a worker process to the server).  Build one with ``message``.
    """

    def __new__(cls, id, text, values):
        self = super().__new__(cls, text)
        self.id = id
        self.values = values
        return self

    def __reduce__(self):
        return Message, (self.id, str(self), self.values)


def _is_number(value):
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


class _Marked(string.Formatter):
    """``str.format`` that writes the numbers of a template with ``mark`` for their decimal point."""

    def __init__(self, mark):
        self.mark = mark

    def convert_field(self, value, conversion):
        # A number's repr is its digits: those are written in the mark too.
        if conversion == "r" and _is_number(value):
            return value
        return super().convert_field(value, conversion)

    def format_field(self, value, format_spec):
        text = super().format_field(value, format_spec)
        return text.replace(".", self.mark) if _is_number(value) else text


def fill(template, values, word=str, separator=SEPARATOR, decimal_mark=DECIMAL_MARK):
    """``template`` with its fields from ``values``: a message among them as ``word`` words it, a list of
    messages joined by ``separator``, any other value as the field's format spec formats it, a number with
    ``decimal_mark`` for its point."""

    def piece(value):
        if isinstance(value, Message):
            return word(value)
        if isinstance(value, list):
            return separator.join(piece(item) for item in value)
        return value

    fields = {name: piece(value) for name, value in values.items()}
    if decimal_mark == DECIMAL_MARK:
        return template.format(**fields)
    return _Marked(decimal_mark).format(template, **fields)


def joined(parts):
    """One Message for ``parts``, a list of them: the only one, or all of them joined."""
    return parts[0] if len(parts) == 1 else message("format.joined", parts=list(parts))


def message(id, /, **values):
    """The Message ``id`` of ``TEMPLATES`` with ``values`` in its fields."""
    return Message(id, fill(TEMPLATES[id], values), values)
