"""Families of runs: pinned runs and parameter sweeps, compared on one plot.

``state`` keeps them and runs the sweeps in workers, with no Panel import; ``view`` is their card."""
