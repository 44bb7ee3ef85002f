"""Lessons: a run played in steps, each asking for a prediction before it is shown.

``state`` reads the lesson files and plays one on a bench, with no Panel import; ``view`` is its panel."""
