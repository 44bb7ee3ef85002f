"""Full garbage collections out of the sessions' way.

A full collection scans every object of every open session, about 3 ms a
session: with 100 students each one stalls every session for 300 ms, and under
load they come a dozen times a minute.  So each session's objects are frozen
once its page has loaded (``gc.freeze``: the collector stops scanning them),
and the automatic collections only see what was made since.  Reference
counting still frees what a closed session leaves; the reference cycles it
leaves are freed by a compaction (unfreeze, collect, freeze again) once a
quarter as many sessions have closed as are open (the rule Python itself
applies to its long-lived objects): a pause when a class leaves, none while it
works, and closed sessions never hold more than a quarter of the memory.
"""

import ctypes
import ctypes.util
import gc

from tornado.ioloop import IOLoop

COMPACT_AFTER_S = 5.0
"""Delay [s] from a session's close to the compaction, so that the closes of a class leaving share one."""


def _malloc_trim():
    """glibc's ``malloc_trim``: give the pages freed by closed sessions back to the system (no-op elsewhere)."""
    name = ctypes.util.find_library("c")
    trim = getattr(ctypes.CDLL(name), "malloc_trim", None) if name else None
    return (lambda: trim(0)) if trim is not None else (lambda: None)


_trim = _malloc_trim()


class Collector:
    """Freezes each loaded session; compacts once enough sessions have closed."""

    def __init__(self, delay=COMPACT_AFTER_S):
        self.delay = delay
        self.open = 0
        self.closed = 0
        self.compactions = 0
        self._scheduled = None

    def session_opened(self):
        self.open += 1

    def session_ready(self):
        gc.freeze()

    def session_closed(self):
        self.open -= 1
        self.closed += 1
        if self._scheduled is None and 4 * self.closed >= self.open:
            self._scheduled = IOLoop.current().call_later(self.delay, self.compact)

    def compact(self):
        """Collect everything, the frozen objects included, and freeze what is left."""
        self._scheduled = None
        self.closed = 0
        gc.unfreeze()
        gc.collect()
        gc.freeze()
        _trim()
        self.compactions += 1


COLLECTOR = Collector()
