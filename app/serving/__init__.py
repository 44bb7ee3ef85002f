"""Serving the dashboard: the server and its command line, worker processes, and the garbage collector.

Nothing here draws: ``server`` serves ``app.dashboard`` pages; ``workers`` run the heavy jobs off the event loop."""
