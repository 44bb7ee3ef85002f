"""Command line: ``python -m model params | modes | run | response | import-csv | compare | fit``.

Every error is one line on stderr, exit status 2, never a traceback.
"""

import argparse
import json
import shlex
import sys

from . import sensors
from .compare import align, metrics, torques_from_speeds
from .errors import ModelInputError
from .fit import fit
from .importer import RecordingError, read_recording
from .messages import message
from .parameters import describe, make_parameters, parameter_names
from .response import INPUTS, OUTPUTS, frequency_response
from .scenario import BUILTIN_NAMES, load_scenario
from .schema import CSV_FLOAT_FORMAT
from .simulator import METHODS, simulate


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _parse_assignment(text, option="--set", example="--set fill=0.7"):
    name, sep, value = text.rpartition("=")
    if not sep or not name.strip():
        raise ModelInputError(message("cli.expects_assignment", option=option, example=example, text=text))
    return name.strip(), value.strip()


def _number(text, option):
    try:
        return float(text)
    except ValueError:
        raise ModelInputError(message("cli.not_seconds", option=option, text=text)) from None


def _params(args):
    table = {name: describe(name) for name in parameter_names()}
    if args.json:
        print(json.dumps(table, indent=2))
        return
    for name, info in table.items():
        valid = " | ".join(info["choices"]) if "choices" in info else f"[{info['min']:g}, {info['max']:g}]"
        print(f"{name:20} {info['value']!s:>10} {info['unit']:8} {valid:22} {info['description']}")


def _modes(_args):
    for name in BUILTIN_NAMES:
        print(f"{name:8} {load_scenario(name).title}")


def _run(args):
    overrides = dict(_parse_assignment(text) for text in args.set)
    duration = None if args.duration is None else _number(args.duration, "--duration")
    interval = _number(args.sample_interval, "--sample-interval")
    if duration is not None and not 0.0 < duration <= 1e5:
        raise ModelInputError(message("cli.duration_out_of_range", text=args.duration))
    if args.seed is not None and args.recorder is None:
        raise ModelInputError(message("cli.seed_without_recorder"))
    if args.recorder is not None:
        recorder = sensors.as_recorder(args.recorder, seed=args.seed)
        interval = min(interval, recorder.sample_interval / sensors.OVERSAMPLING)
    result = simulate(
        args.mode or args.scenario, duration=duration, method=args.method, sample_interval=interval, **overrides
    )
    if args.recorder is None:
        _write(result, args.out)
        written = f"{len(result)} rows"
    else:
        recording = sensors.record(result, recorder)
        _write(recording, args.out)
        written = f"{len(recording['time_s'])} samples of the recorder {args.recorder!r} (seed {recorder.seed})"
    for warning in result.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    last = result.row(len(result) - 1)
    print(
        f"{result.scenario}: {written} to {args.out}; at t = {last['time_s']:g} s: "
        f"pump {last['pump_speed_rpm']:.0f} rpm, turbine {last['turbine_speed_rpm']:.0f} rpm, "
        f"M_P {last['pump_torque_Nm']:.2f} N m, M_T {last['turbine_torque_Nm']:.2f} N m"
    )
    for event in result.events:
        print(f"  t = {event['time_s']:8.4f} s  {event['label']}")


def _response(args):
    overrides = dict(_parse_assignment(text) for text in args.set)
    curve = frequency_response(args.mode or args.scenario, input=args.input, output=args.output, **overrides)
    _write(curve, args.out, index=False, float_format=CSV_FLOAT_FORMAT)
    peak = curve.loc[curve["gain"].idxmax()]
    print(
        f"{args.input} -> {args.output}: {len(curve)} frequencies to {args.out}; gain {curve['gain'].iloc[0]:.4g} "
        f"at {curve['frequency_Hz'].iloc[0]:g} Hz, at most {peak['gain']:.4g} at {peak['frequency_Hz']:.3g} Hz, "
        f"{curve['gain'].iloc[-1]:.4g} at {curve['frequency_Hz'].iloc[-1]:g} Hz"
    )


def _write(table, path, **options):
    """Write ``table`` (a Result, a Recording or a DataFrame, with its ``to_csv`` ``options``) as CSV to
    ``path``; a ModelInputError says why it cannot."""
    try:
        table.to_csv(path, **options)
    except OSError as error:
        raise ModelInputError(message("cli.cannot_write", path=path, reason=str(error.strerror or error))) from None


def _mapping(args):
    return dict(_parse_assignment(text, "--map", "--map 'Drehzahl [U/min]=turbine_speed_rpm'") for text in args.map)


def _as_option(source, channel):
    return message("cli.map_option", option=shlex.quote(f"{source}={channel}"))


def _recording(path, args):
    """The recording at ``path`` read with the --map options; a mapping it suggests is worded as one."""
    try:
        return read_recording(path, _mapping(args))
    except RecordingError as error:
        raise ModelInputError(error.worded(_as_option)) from None


def _metrics_lines(table):
    lines = [f"  {'channel':20} {'RMSE':>10} {'max error':>10} {'R^2':>8} {'samples':>8}"]
    for channel, row in table.items():
        lines.append(
            f"  {channel:20} {row['rmse']:10.4g} {row['max_error']:10.4g} {row['r2']:8.4f} {row['samples']:8d}"
        )
    return lines


def _exclusions(texts):
    """The ``--exclude CHANNEL[,CHANNEL...]=START:END`` options as ``fit``'s ``exclude``."""
    exclude = {}
    for text in texts:
        channels, _, interval = text.partition("=")
        names = [name.strip() for name in channels.split(",")]
        try:
            start, end = (float(bound) for bound in interval.split(":"))
        except ValueError:
            start = end = float("nan")
        if not (start < end and all(names)):
            raise ModelInputError(message("cli.exclude_syntax", text=text))
        for name in names:
            exclude.setdefault(name, []).append((start, end))
    return exclude


def _offset(args, recording, result):
    if args.align:
        return align(recording, result)
    return 0.0 if args.offset is None else _number(args.offset, "--offset")


def _import(args):
    recording = _recording(args.input, args)
    _write(recording, args.out)
    for line in recording.report():
        print(line)
    print(f"wrote {args.out}")


def _compare(args):
    recording = _recording(args.measured, args)
    overrides = dict(_parse_assignment(text) for text in args.set)
    result = simulate(args.mode or args.scenario, sample_interval=0.005, **overrides)
    offset = _offset(args, recording, result)
    table = metrics(recording, result, offset)
    if not table:
        raise ModelInputError(message("cli.no_common_channel"))
    print(f"{recording.name} against {result.scenario}, measured time + {offset:g} s:")
    print("\n".join(_metrics_lines(table)))
    speeds = ("pump_speed_rpm", "turbine_speed_rpm")
    measured_torques = [c for c in ("pump_torque_Nm", "turbine_torque_Nm") if c in recording.columns]
    if all(c in recording.columns for c in speeds) and measured_torques:
        params = make_parameters(load_scenario(args.mode or args.scenario).parameters, **overrides)
        computed = torques_from_speeds(recording["time_s"], *(recording[c] for c in speeds), params)
        columns = {"time_s": recording["time_s"], **{c: computed[c] for c in measured_torques}}
        print("torques computed from the measured speeds by Eq. (18), against the measured torques:")
        print("\n".join(_metrics_lines(metrics(recording, columns, channels=measured_torques))))


def _fit(args):
    recording = _recording(args.measured, args)
    overrides = dict(_parse_assignment(text) for text in args.set)
    names = [name.strip() for name in args.fit.split(",") if name.strip()]
    exclude = _exclusions(args.exclude)
    scenario = args.mode or args.scenario
    offset = _offset(args, recording, simulate(scenario, sample_interval=0.005, **overrides))
    result = fit(
        recording,
        scenario,
        names,
        offset=offset,
        fit_offset=args.fit_offset,
        exclude=exclude or None,
        recorder=args.recorder,
        **overrides,
    )
    print("\n".join(result.lines()))
    if result.offset is not None:
        print(f"offset = {result.offset:.6g} s (fitted with them)")
    if len(names) > 1:
        print("correlation of the fitted values:")
        print("\n".join(result.correlation_lines()))
    print("before:")
    print("\n".join(_metrics_lines(result.before)))
    print("after:")
    print("\n".join(_metrics_lines(result.after)))


def _add_source(parser):
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--mode", choices=BUILTIN_NAMES, help="a built-in scenario")
    source.add_argument("--scenario", metavar="FILE.toml", help="a scenario file")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override a parameter")


def _add_recording(parser, name):
    parser.add_argument(name, metavar="MEASURED.csv", help="a recorder CSV")
    parser.add_argument(
        "--map",
        action="append",
        default=[],
        metavar="SOURCE_COLUMN=channel",
        help="map a column, named exactly as in the file, to a schema channel",
    )


def _add_offset(parser):
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--offset", metavar="S", help="seconds added to the measured time")
    group.add_argument("--align", action="store_true", help="find the offset by cross-correlating turbine speed")


def build_parser():
    """The parser of ``python -m model`` and its commands, each with its handler as ``handler``."""
    parser = _Parser(prog="python -m model", description="Virtual test bench of a hydrodynamic coupling.")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    params = commands.add_parser("params", help="list every parameter with unit, range and description")
    params.add_argument("--json", action="store_true", help="print as JSON")
    params.set_defaults(handler=_params)
    commands.add_parser("modes", help="list the built-in scenarios").set_defaults(handler=_modes)
    run = commands.add_parser("run", help="simulate a scenario and write the run as CSV")
    _add_source(run)
    run.add_argument("--duration", metavar="S", help="run length [s] instead of the scenario's")
    run.add_argument("--sample-interval", metavar="S", default="0.01", help="output row spacing [s]")
    run.add_argument("--method", choices=METHODS, default="adaptive", help="integration method")
    run.add_argument("--out", required=True, metavar="FILE.csv", help="where to write the CSV")
    run.add_argument(
        "--recorder", choices=sensors.PRESETS, help="write what this recorder's sensors record instead of the run"
    )
    run.add_argument("--seed", type=int, metavar="N", help="the recorder's seed for its noise (default 0)")
    run.set_defaults(handler=_run)
    response = commands.add_parser("response", help="gain and phase from a torque ripple to an output, linearised")
    _add_source(response)
    response.add_argument("--input", choices=INPUTS, default="motor_torque", help="where the ripple enters")
    response.add_argument("--output", choices=OUTPUTS, default="turbine_speed_rpm", help="the output's column")
    response.add_argument("--out", required=True, metavar="FILE.csv", help="where to write the curve")
    response.set_defaults(handler=_response)
    importer = commands.add_parser("import-csv", help="read a recorder CSV into the project's schema")
    _add_recording(importer, "input")
    importer.add_argument("--out", required=True, metavar="OUT.csv", help="where to write the schema CSV")
    importer.set_defaults(handler=_import)
    compare = commands.add_parser("compare", help="RMSE, max error and R^2 of a recording against a run")
    _add_recording(compare, "measured")
    _add_source(compare)
    _add_offset(compare)
    compare.set_defaults(handler=_compare)
    fitter = commands.add_parser("fit", help="fit parameters to a recording by least squares")
    _add_recording(fitter, "measured")
    _add_source(fitter)
    _add_offset(fitter)
    fitter.add_argument("--fit", required=True, metavar="NAME,NAME", help="parameters to fit, such as L,Phi,J2")
    fitter.add_argument(
        "--fit-offset",
        action="store_true",
        help="fit the recorder's time offset too, starting from --offset or --align",
    )
    fitter.add_argument(
        "--recorder", choices=sensors.PRESETS, help="the recorder that made the recording, whose lags the fit models"
    )
    fitter.add_argument(
        "--exclude",
        action="append",
        default=[],
        metavar="CHANNEL[,CHANNEL]=START:END",
        help="leave these channels' samples from START to END s of the recording's time out of the fit",
    )
    fitter.set_defaults(handler=_fit)
    return parser


def main(argv=None):
    """Run one command of ``python -m model``.

    Parameters
    ----------
    argv : list of str, optional
        The arguments; by default the command line's.

    Returns
    -------
    int
        Exit status: 0, 2 for bad input (one line on stderr), 1 for an internal error.
    """
    args = build_parser().parse_args(argv)
    try:
        args.handler(args)
    except ModelInputError as error:
        print(f"python -m model: error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        sys.stderr.close()
    except Exception as error:  # noqa: BLE001 - a user never sees a traceback; the message says what broke
        print(f"python -m model: internal error, please report: {type(error).__name__}: {error}", file=sys.stderr)
        return 1
    return 0
