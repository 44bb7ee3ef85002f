"""Heavy work in worker processes: results, refusals, crashes, cancelling, and the limit."""

import os
import time

import pytest

from app.serving import workers
from app.serving.workers import BusyError, Job
from model.importer import import_csv


def finish(job, timeout=30.0):
    deadline = time.monotonic() + timeout
    while job.poll():
        assert time.monotonic() < deadline, "the job did not finish"
        time.sleep(0.01)
    return job


def test_a_job_returns_what_its_function_returns_in_another_process():
    job = finish(Job(import_csv, b"Time [s],Turbine speed [rpm]\n0,1386\n1,1300\n", name="x.csv"))
    assert job.state == "done" and list(job.result["turbine_speed_rpm"]) == [1386.0, 1300.0]
    assert finish(Job(os.getpid)).result != os.getpid(), "it ran in a child process"


def test_a_refusal_is_a_message_and_a_crash_keeps_its_traceback():
    refused = finish(Job(import_csv, b"", name="empty.csv"))
    assert refused.state == "refused" and refused.message == "the file is empty"
    crashed = finish(Job(int, "not a number"))
    assert crashed.state == "failed" and "Traceback" in crashed.message and "ValueError" in crashed.message


def test_cancelling_kills_the_worker():
    job = Job(time.sleep, 60)
    while job.state == "waiting":
        job.poll()
    job.cancel()
    assert job.state == "cancelled" and not job._process.is_alive()


def test_beyond_the_limit_a_job_waits_then_is_refused(monkeypatch):
    monkeypatch.setattr(workers, "MAX_RUNNING", workers._working() + 1)
    monkeypatch.setattr(workers, "MAX_WAITING", len(workers._waiting) + 1)
    first, second = Job(time.sleep, 60), Job(time.sleep, 60)
    assert (first.state, second.state) == ("running", "waiting")
    with pytest.raises(BusyError, match="the server is busy"):
        Job(time.sleep, 60)
    first.cancel()
    assert second.state == "running", "the waiting job starts when a worker is free"
    second.cancel()
