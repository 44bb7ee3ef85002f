"""mutmut 2 hook (copied to the mutation copy's root by run.sh): each mutant runs its own module's tests first.

With ``-x`` the first failure ends the run, so a mutant killed by its module's unit tests costs a few seconds
instead of the numba recompilation that the integration tests need.
"""

from pathlib import Path


def pre_mutation(context):
    """Move ``tests/test_<module>.py`` to the front of the runner's test files, where the runner has it."""
    own = f"tests/test_{Path(context.filename).stem}.py"
    words = context.config.test_command.split()
    if own in words:
        words.remove(own)
        first = next(i for i, word in enumerate(words) if word.startswith("tests/"))
        words.insert(first, own)
        context.config.test_command = " ".join(words)
