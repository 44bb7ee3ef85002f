"""The bench on the page: the session's state and runs, the figures, and the browser code that plays them.

``state`` holds a user's bench with no Panel import; ``view``, ``columns`` and ``plots`` put it on the page,
whose script (``js/``, bundled in ``dist/``) speaks ``protocol``."""
