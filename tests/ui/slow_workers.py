"""Preloaded into a test server's workers (``SLOW_WORKERS``): every simulation a worker runs waits first.

A fit's simulation waits 50 ms and a sweep's run 0.5 s.  Workers start with the bench compiled, so a fit ends
in about 0.1 s and an 8-run sweep in about 0.1 s too: too soon for another page to change something, or for a
user to cancel.  Waiting, not computing, keeps the tests' meaning: were the work run on the server's event
loop, the wait would hold it up just as the work would.
"""

import time

from app.families import state as families
from model import fit

FIT_WAIT_S = 0.05
SWEEP_WAIT_S = 0.5


def _waiting(function, seconds):
    def wait_then_run(*args, **kwargs):
        time.sleep(seconds)
        return function(*args, **kwargs)

    return wait_then_run


fit.simulate = _waiting(fit.simulate, FIT_WAIT_S)
families.simulate = _waiting(families.simulate, SWEEP_WAIT_S)
