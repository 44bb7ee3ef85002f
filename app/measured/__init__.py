"""Measured bench data: an uploaded recording, its comparison with the run, and the fit.

``state`` reads and fits in workers, with no Panel import; ``view`` is the card."""
