"""Serve the dashboard: ``python -m app [--port PORT] [--address HOST] ...``."""

import argparse
import collections
import gc
import os
import sys
import time

import panel as pn
from bokeh.settings import settings
from tornado import web
from tornado.ioloop import IOLoop, PeriodicCallback

from model import simulate

from ..bench.plots import figures_spec
from ..dashboard import ALIVE, create_app
from . import workers

SESSION_CHECK_MS = 10_000
SESSION_LIFETIME_MS = 10_000
"""Bokeh keyword names: a session unused this long after its page closed is destroyed."""
ORIGINS_VARIABLE = "BENCH_ALLOWED_ORIGINS"
"""Comma-separated HOST[:PORT] allowed to open the websocket when no --allow-websocket-origin is given."""
MAX_SESSIONS = 200
"""Open sessions one process serves by default; the next page is told the bench is full."""
LIVENESS_PATH = "liveness"


LAG_PROBE_MS = 100
LAG_WINDOW = 600
"""Probes kept: the last minute."""


class LoopLag:
    """How late a 100-ms timer on the event loop runs: how long every session waits for another's work."""

    def __init__(self):
        self.lags = collections.deque(maxlen=LAG_WINDOW)
        self._due = None

    def start(self):
        self._due = time.monotonic() + LAG_PROBE_MS / 1000
        PeriodicCallback(self._probe, LAG_PROBE_MS).start()

    def _probe(self):
        now = time.monotonic()
        self.lags.append(max(0.0, now - self._due))
        self._due = now + LAG_PROBE_MS / 1000

    def summary(self):
        ordered = sorted(self.lags) or [0.0]
        return {
            "loop_lag_p95_ms": round(1000 * ordered[int(0.95 * (len(ordered) - 1))], 1),
            "loop_lag_max_ms": round(1000 * ordered[-1], 1),
        }


LOOP_LAG = LoopLag()


class StatusHandler(web.RequestHandler):
    """``GET /status``: this process's open sessions, their periodic callbacks, the dashboards not yet freed
    and the event loop's lag over the last minute, as JSON (for monitoring)."""

    def get(self):
        sessions = self.application.get_sessions("/")
        self.set_header("Content-Type", "application/json")
        self.set_header("Cache-Control", "no-store")
        self.write(
            {
                "sessions": len(sessions),
                "session_callbacks": sum(len(session.document.session_callbacks) for session in sessions),
                "dashboards_alive": len(ALIVE),
                **LOOP_LAG.summary(),
            }
        )


def allowed_origins(cli_origins, environ=os.environ):
    """The websocket origins: those given on the command line, else the environment's, else None (Bokeh's
    default, the address served).  Never a wildcard unless one is given."""
    if cli_origins:
        return list(cli_origins)
    listed = [origin.strip() for origin in environ.get(ORIGINS_VARIABLE, "").split(",") if origin.strip()]
    return listed or None


def serve(
    port, address="localhost", websocket_origin=None, num_procs=1, show=False, threaded=False, max_sessions=MAX_SESSIONS
):
    """Serve the dashboard at ``/``, a liveness check at ``/liveness`` and ``/status``; blocks unless ``threaded``."""
    # Bokeh checks each new document's integrity, 40-65 ms of server time per page on a 2-core machine;
    # the test suite runs the same checks on the dashboard. BOKEH_VALIDATE_DOC=true turns them back on.
    if "BOKEH_VALIDATE_DOC" not in os.environ:
        settings.perform_document_validation.set_value(False)
    # Panel asks each JSComponent update for attributes the Bokeh model lacks; Bokeh's diagnostics then rank
    # every property name by similarity for an error nobody sees, 3 % of a change's server time.
    if "BOKEH_PERFORM_ERROR_DIAGNOSTICS" not in os.environ:
        settings.perform_error_diagnostics.set_value(False)
    # Compile (or load from cache) the simulator and build the figures before the first page asks for them.
    simulate("runup", duration=0.1)
    figures_spec()
    workers.start()
    # The libraries' own objects (about 250 000) live as long as the server: frozen, they leave every later
    # full collection, such as Panel's after a session closes, which spent about 55 ms on them, stalling pages.
    gc.collect()
    gc.freeze()
    IOLoop.current().add_callback(LOOP_LAG.start)
    return pn.serve(
        {"/": lambda: create_app(max_sessions)},
        port=port,
        address=address,
        websocket_origin=websocket_origin,
        num_procs=num_procs,
        show=show,
        threaded=threaded,
        title="Fluid-coupling test bench",
        liveness=LIVENESS_PATH,
        extra_patterns=[("/status", StatusHandler)],
        check_unused_sessions_milliseconds=SESSION_CHECK_MS,
        unused_session_lifetime_milliseconds=SESSION_LIFETIME_MS,
    )


def build_parser():
    parser = argparse.ArgumentParser(prog="python -m app", description="Serve the fluid-coupling test bench.")
    parser.add_argument("--port", type=int, default=5006, help="port to listen on (default 5006)")
    parser.add_argument("--address", default="localhost", help="address to bind (default localhost)")
    parser.add_argument(
        "--allow-websocket-origin",
        action="append",
        default=[],
        metavar="HOST[:PORT]",
        help="a host allowed to open the websocket, for classroom use (repeatable; default "
        f"${ORIGINS_VARIABLE}, comma-separated, else only the address served)",
    )
    parser.add_argument(
        "--num-procs", type=int, default=1, help="worker processes sharing the port (default 1; 0 for one per core)"
    )
    parser.add_argument(
        "--max-sessions",
        type=int,
        default=MAX_SESSIONS,
        help=f"open sessions per process before new pages are turned away (default {MAX_SESSIONS})",
    )
    parser.add_argument("--show", action="store_true", help="open a browser tab")
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if not 0 <= args.port <= 65535:
        parser.error(f"--port must be in [0, 65535], not {args.port}")
    if args.num_procs < 0:
        parser.error(f"--num-procs must be 0 (one per core) or more, not {args.num_procs}")
    if args.max_sessions < 1:
        parser.error(f"--max-sessions must be at least 1, not {args.max_sessions}")
    try:
        serve(
            port=args.port,
            address=args.address,
            websocket_origin=allowed_origins(args.allow_websocket_origin),
            num_procs=args.num_procs,
            show=args.show,
            max_sessions=args.max_sessions,
        )
    except OSError as error:
        print(
            f"python -m app: error: cannot serve on {args.address}:{args.port}: {error.strerror or error}",
            file=sys.stderr,
        )
        sys.exit(2)
