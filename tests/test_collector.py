"""Frozen sessions and the compaction that frees what closed ones leave."""

import gc
import weakref

from tornado.ioloop import IOLoop

from app.serving.collector import Collector


class Node:
    pass


def test_a_frozen_cycle_is_freed_by_a_compaction_and_only_by_it():
    collector = Collector()
    cycle = Node()
    cycle.self = cycle
    alive = weakref.ref(cycle)
    frozen = gc.get_freeze_count()
    collector.session_ready()
    assert gc.get_freeze_count() > frozen, "the session's objects are frozen"
    del cycle
    gc.collect()
    assert alive() is not None, "a full collection leaves frozen objects alone"
    collector.compact()
    assert alive() is None and collector.compactions == 1
    assert gc.get_freeze_count() > 0, "what is left is frozen again"


def test_a_compaction_waits_for_a_quarter_of_the_open_sessions_to_close():
    collector = Collector()
    for _ in range(9):
        collector.session_opened()
    collector.session_closed()
    assert collector._scheduled is None, "1 closed against 8 open"
    collector.session_closed()
    assert collector._scheduled is not None, "2 closed against 7 open: a quarter"
    IOLoop.current().remove_timeout(collector._scheduled)
