"""Imported by the workers' fork server only (``workers.PRELOAD``), for its side effect.

One short run there loads numba's compiled bench into the fork server, so that every job forked from it
starts with the bench compiled.  Without it each job loads it again from numba's disk cache, about 0.25 s:
twenty times the run itself for a sweep's 6 s braking runs.
"""

from model import simulate

simulate("braking", duration=0.05)
