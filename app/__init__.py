"""Panel dashboard of the fluid-coupling test bench; ``python -m app`` serves it."""

from pathlib import Path

_ASSET_FOLDERS = (Path(__file__).with_name("assets"), Path(__file__).resolve().parents[1] / "assets")


def asset(name):
    """The path of ``name`` in the project's assets/: shipped inside the package, or beside it in a checkout."""
    for folder in _ASSET_FOLDERS:
        if (folder / name).is_file():
            return folder / name
    raise FileNotFoundError(f"asset {name!r} is in none of {', '.join(map(str, _ASSET_FOLDERS))}")


def assets(folder, pattern):
    """The files matching ``pattern`` in the assets' ``folder``, from the first place that has any."""
    for place in _ASSET_FOLDERS:
        found = sorted((place / folder).glob(pattern))
        if found:
            return found
    raise FileNotFoundError(f"no {folder}/{pattern} in {', '.join(map(str, _ASSET_FOLDERS))}")
