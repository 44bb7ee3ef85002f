"""Preloaded into a test server's workers (``workers.PRELOAD``): every simulation of a fit waits 50 ms first.

A fit takes about 0.1 s since its workers start with the bench compiled, too short for another page to change
something while it runs.  Waiting, not computing, keeps the test's meaning: were the fit run on the server's
event loop, the wait would hold up the other page just as the work would.
"""

import time

from model import fit

WAIT_S = 0.05
_simulate = fit.simulate


def _slow_simulate(*args, **kwargs):
    time.sleep(WAIT_S)
    return _simulate(*args, **kwargs)


fit.simulate = _slow_simulate
