"""Serve the dashboard: ``python -m app [--port PORT] [--address HOST] ...``."""

import argparse
import gc
import os
import sys

import panel as pn
from bokeh.settings import settings

from model import simulate

from .views import create_app

SESSION_CHECK_MS = 10_000
SESSION_LIFETIME_MS = 10_000
"""Bokeh keyword names: a session unused this long after its page closed is destroyed."""


def serve(port, address="localhost", websocket_origin=None, num_procs=1, show=False, threaded=False):
    """Serve the dashboard at ``/``; blocks unless ``threaded``, which returns the server's thread."""
    # Bokeh checks each new document's integrity, 40-65 ms of server time per page on a 2-core machine;
    # the test suite runs the same checks on the dashboard. BOKEH_VALIDATE_DOC=true turns them back on.
    if "BOKEH_VALIDATE_DOC" not in os.environ:
        settings.perform_document_validation.set_value(False)
    # Compile (or load from cache) the simulator before the first page asks for it.
    simulate("runup", duration=0.1)
    # The libraries' own objects (about 250 000) live as long as the server: frozen, they leave every later
    # full collection, such as Panel's after a session closes, which spent about 55 ms on them, stalling pages.
    gc.collect()
    gc.freeze()
    return pn.serve({"/": create_app}, port=port, address=address, websocket_origin=websocket_origin,
                    num_procs=num_procs, show=show, threaded=threaded, title="Fluid-coupling test bench",
                    check_unused_sessions_milliseconds=SESSION_CHECK_MS,
                    unused_session_lifetime_milliseconds=SESSION_LIFETIME_MS)


def build_parser():
    parser = argparse.ArgumentParser(prog="python -m app", description="Serve the fluid-coupling test bench.")
    parser.add_argument("--port", type=int, default=5006, help="port to listen on (default 5006)")
    parser.add_argument("--address", default="localhost", help="address to bind (default localhost)")
    parser.add_argument("--allow-websocket-origin", action="append", default=[], metavar="HOST[:PORT]",
                        help="a host allowed to open the websocket, for classroom use (repeatable)")
    parser.add_argument("--num-procs", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--show", action="store_true", help="open a browser tab")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    if not 0 <= args.port <= 65535:
        build_parser().error(f"--port must be in [0, 65535], not {args.port}")
    if args.num_procs < 1:
        build_parser().error(f"--num-procs must be at least 1, not {args.num_procs}")
    try:
        serve(port=args.port, address=args.address, websocket_origin=args.allow_websocket_origin or None,
              num_procs=args.num_procs, show=args.show)
    except OSError as error:
        print(f"python -m app: error: cannot serve on {args.address}:{args.port}: {error.strerror or error}",
              file=sys.stderr)
        sys.exit(2)
