"""Panel dashboard of the fluid-coupling test bench; ``python -m app`` serves it."""

from pathlib import Path

_ASSET_FOLDERS = (Path(__file__).with_name("assets"), Path(__file__).resolve().parents[1] / "assets")


def asset(name):
    """The path of ``name`` in the project's assets/: shipped inside the package, or beside it in a checkout."""
    for folder in _ASSET_FOLDERS:
        if (folder / name).is_file():
            return folder / name
    raise FileNotFoundError(f"asset {name!r} is in none of {', '.join(map(str, _ASSET_FOLDERS))}")
