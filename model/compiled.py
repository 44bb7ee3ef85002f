"""numba compilation of the bench, with a disk cache keyed on every compiled module's source.

numba's own cache (``cache=True``) checks only the file that defines each
function, so a compiled ``bench.evaluate`` would keep the old physics after an
edit to ``coupling.py``, which it calls.  Here every compiled function's cache
entry is stamped with a digest of all the modules in ``COMPILED_MODULES``: an
edit to any one of them recompiles the lot.
"""

import hashlib
import pathlib

import numba

COMPILED_MODULES = (
    "characteristic",
    "coupling",
    "drivetrain",
    "motor",
    "relay",
    "thermal",
    "bench",
    "integrators",
    "compiled",
)
"""The modules of this package whose functions are compiled, directly or as callees."""


def _sources_digest():
    here = pathlib.Path(__file__).parent
    digest = hashlib.sha256()
    for name in COMPILED_MODULES:
        digest.update((here / f"{name}.py").read_bytes())
    return digest.hexdigest()


SOURCES_DIGEST = _sources_digest()


def jit(func):
    """A function compiled in nopython mode, cached on disk under ``SOURCES_DIGEST``.

    Parameters
    ----------
    func : callable
        A function of one of ``COMPILED_MODULES``.

    Returns
    -------
    numba.core.registry.CPUDispatcher
        The compiled function, callable as ``func``.

    Raises
    ------
    RuntimeError
        For a function of a module outside ``COMPILED_MODULES``, whose edits would not recompile its callers.
    """
    module = func.__module__.rpartition(".")[2]
    if module not in COMPILED_MODULES:
        raise RuntimeError(
            f"{func.__module__} is compiled but not in COMPILED_MODULES, so its edits would not recompile its callers"
        )
    dispatcher = numba.njit(cache=True)(func)
    # numba keeps no public hook for the cache's freshness stamp; a numba without this attribute
    # compiles afresh in every process rather than risk stale physics.
    index = getattr(getattr(dispatcher, "_cache", None), "_cache_file", None)
    if index is None or not hasattr(index, "_source_stamp"):
        return numba.njit(cache=False)(func)
    index._source_stamp = (index._source_stamp, SOURCES_DIGEST)
    return dispatcher
