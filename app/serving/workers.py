"""A session's heavy work in a process of its own, so that no session waits for another's.

Parsing an upload (up to 20 MiB, seconds of work) or fitting the model (dozens
of runs) would hold the server's one event loop, and Python's lock, for every
session while it runs.  A ``Job`` runs such a function in a child process forked
from a server process that has imported the model once; progress and the result
come back through a pipe that the session polls; cancelling kills the child.
At most ``MAX_RUNNING`` jobs run at once in a server process, and at most
``MAX_WAITING`` wait for their turn; beyond that a job is refused with a
message.  Nothing here imports Panel.
"""

import collections
import multiprocessing
import traceback

from model import ModelInputError

from ..i18n import message

MAX_RUNNING = 2
MAX_WAITING = 20
PRELOAD = [
    "model",
    "model.importer",
    "model.fit",
    "model.compare",
    "app.measured.state",
    "app.families.state",
    "app.serving.warm",
]

_context = multiprocessing.get_context("forkserver")
_context.set_forkserver_preload(PRELOAD)
_running = []
_waiting = collections.deque()


class BusyError(ModelInputError):
    """Too many jobs are running or waiting in this server process."""


def _child(connection, function, args, kwargs, reports_progress):
    try:
        if reports_progress:
            kwargs = {**kwargs, "progress": lambda *values: connection.send(("progress", values))}
        connection.send(("result", function(*args, **kwargs)))
    except ModelInputError as error:
        connection.send(("refused", error.message))
    except Exception:  # noqa: BLE001  (the parent logs it and tells the user; the server goes on)
        connection.send(("failed", traceback.format_exc()))
    finally:
        connection.close()


class Job:
    """``function(*args, **kwargs)`` in a child process; ``poll`` tells how it goes.

    ``state`` is "waiting", "running", "done" (``result``), "refused" (a
    ModelInputError, ``message`` its Message), "failed" (``message`` is the child's
    traceback) or "cancelled"; ``progress`` is the last values the function
    passed to its ``progress`` callback, when ``reports_progress``.
    """

    def __init__(self, function, *args, reports_progress=False, **kwargs):
        if _working() >= MAX_RUNNING and len(_waiting) >= MAX_WAITING:
            raise BusyError(message("server.busy", jobs=_working() + len(_waiting)))
        self._call = (function, args, kwargs, reports_progress)
        self.state, self.result, self.message, self.progress = "waiting", None, "", None
        self._process = self._connection = None
        _waiting.append(self)
        _schedule()

    def _start(self):
        receiver, sender = _context.Pipe(duplex=False)
        self._process = _context.Process(target=_child, args=(sender, *self._call), daemon=True)
        self._process.start()
        sender.close()
        self._connection = receiver
        self.state = "running"
        _running.append(self)

    def poll(self):
        """Read what the child has sent; returns True while the job waits or runs."""
        if self.state == "running":
            try:
                while self._connection.poll():
                    kind, value = self._connection.recv()
                    if kind == "progress":
                        self.progress = value
                    else:
                        self._finish(kind, value)
                        break
            except EOFError:
                self._finish("failed", f"the worker process ended with exit code {self._process.exitcode}")
            if self.state == "running" and not self._process.is_alive() and not self._connection.poll():
                self._finish("failed", f"the worker process ended with exit code {self._process.exitcode}")
        _schedule()
        return self.state in ("waiting", "running")

    def cancel(self):
        if self.state == "waiting":
            _waiting.remove(self)
            self.state = "cancelled"
        elif self.state == "running":
            self._process.kill()
            self._finish("cancelled", None)
        _schedule()

    def _finish(self, kind, value):
        if kind == "result":
            self.state, self.result = "done", value
        else:
            self.state, self.message = kind, value or ""
        self._connection.close()
        self._process.join(timeout=5)
        _running.remove(self)


def _working():
    """Jobs whose process still works (one that has ended holds no slot while its result waits to be read)."""
    return sum(job._process.is_alive() for job in _running)


def _schedule():
    while _waiting and _working() < MAX_RUNNING:
        _waiting.popleft()._start()


def start():
    """Start the fork server now, so that the first job does not wait for it to import the model."""
    probe = _context.Process(target=int, daemon=True)
    probe.start()
    probe.join()
