"""Panel dashboard of the fluid-coupling test bench; ``python -m app`` serves it."""
