"""Command line: ``python -m model params | modes | run``.

Every error is one line on stderr, exit status 2, never a traceback.
"""

import argparse
import json
import sys

from .errors import ModelInputError
from .parameters import describe, parameter_names
from .scenario import BUILTIN_NAMES, load_scenario
from .simulator import METHODS, simulate


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _parse_assignment(text):
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise ModelInputError(f"--set expects NAME=VALUE, such as --set fill=0.7, not {text!r}")
    return name.strip(), value.strip()


def _number(text, option):
    try:
        return float(text)
    except ValueError:
        raise ModelInputError(f"{option} must be a number of seconds, not {text!r}") from None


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
        raise ModelInputError(f"--duration must be in (0, 100000] s, not {args.duration}")
    result = simulate(args.mode or args.scenario, duration=duration, method=args.method,
                      sample_interval=interval, **overrides)
    try:
        result.to_csv(args.out)
    except OSError as error:
        raise ModelInputError(f"cannot write {args.out!r}: {error.strerror or error}") from None
    for warning in result.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    last = result.row(len(result) - 1)
    print(f"{result.scenario}: {len(result)} rows to {args.out}; at t = {last['time_s']:g} s: "
          f"pump {last['pump_speed_rpm']:.0f} rpm, turbine {last['turbine_speed_rpm']:.0f} rpm, "
          f"M_P {last['pump_torque_Nm']:.2f} N m, M_T {last['turbine_torque_Nm']:.2f} N m")
    for event in result.events:
        print(f"  t = {event['time_s']:8.4f} s  {event['label']}")


def build_parser():
    parser = _Parser(prog="python -m model", description="Virtual test bench of a hydrodynamic coupling.")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    params = commands.add_parser("params", help="list every parameter with unit, range and description")
    params.add_argument("--json", action="store_true", help="print as JSON")
    params.set_defaults(handler=_params)
    commands.add_parser("modes", help="list the built-in scenarios").set_defaults(handler=_modes)
    run = commands.add_parser("run", help="simulate a scenario and write the run as CSV")
    source = run.add_mutually_exclusive_group(required=True)
    source.add_argument("--mode", choices=BUILTIN_NAMES, help="a built-in scenario")
    source.add_argument("--scenario", metavar="FILE.toml", help="a scenario file")
    run.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override a parameter")
    run.add_argument("--duration", metavar="S", help="run length [s] instead of the scenario's")
    run.add_argument("--sample-interval", metavar="S", default="0.01", help="output row spacing [s]")
    run.add_argument("--method", choices=METHODS, default="adaptive", help="integration method")
    run.add_argument("--out", required=True, metavar="FILE.csv", help="where to write the CSV")
    run.set_defaults(handler=_run)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        args.handler(args)
    except ModelInputError as error:
        print(f"python -m model: error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        sys.stderr.close()
    return 0
