"""MkDocs hook: tables read from the model, and the project's figures, so that no page copies them by hand.

A page asks for a table with a line of its own, ``<!-- generated: NAME -->``; NAME is one of ``TABLES``.
The figures and sample recordings of ``assets/`` are published under ``assets/`` in the site, so that a
page links them as ``assets/energy-view.png`` (relative to the docs folder), the same files the README shows.
"""

import re
import tomllib
from pathlib import Path

from mkdocs.exceptions import PluginError
from mkdocs.structure.files import File

from model.parameters import describe, parameter_names
from model.scenario import BUILTIN_NAMES, load_scenario
from model.schema import COLUMNS

ROOT = Path(__file__).resolve().parents[2]
PUBLISHED_ASSETS = ("*.png", "*.svg", "*.csv")
LESSONS = ROOT / "assets" / "lessons"
MARKER = re.compile(r"^<!-- generated: (?P<name>[a-z_]+) -->$", re.MULTILINE)


def _cell(text):
    return str(text).replace("|", "\\|")


def parameter_table():
    """Every bench parameter with its default, unit, valid range and description (``model.parameters``)."""
    lines = ["| name | default | unit | valid range | description |", "|---|---|---|---|---|"]
    for name in parameter_names():
        info = describe(name)
        if "choices" in info:
            valid = " \\| ".join(info["choices"])
        else:
            valid = f"{info['min']:g} – {info['max']:g}"
        value = info["value"] if isinstance(info["value"], str) else f"{info['value']:g}"
        lines.append(f"| `{name}` | {value} | {info['unit']} | {valid} | {_cell(info['description'])} |")
    return "\n".join(lines)


def schema_table():
    """The columns of a run and of every CSV of the project, in order (``model.schema``)."""
    lines = ["| column | unit | meaning |", "|---|---|---|"]
    lines += [f"| `{name}` | {unit} | {_cell(meaning)} |" for name, unit, meaning in COLUMNS]
    return "\n".join(lines)


def _description_markdown(text):
    """A scenario's description as Markdown: its numbered steps set off as a list."""
    lines, in_list = [], False
    for line in text.strip().splitlines():
        numbered = re.match(r"\d+\. ", line) is not None
        if (numbered and not in_list) or (in_list and not numbered and not line.startswith(" ")):
            lines.append("")
        in_list = numbered or (in_list and line.startswith(" "))
        lines.append(line)
    return "\n".join(lines)


def modes_list():
    """Each built-in scenario's name, title, duration and description (``model/scenarios/*.toml``)."""
    blocks = []
    for name in BUILTIN_NAMES:
        scenario = load_scenario(name)
        blocks.append(
            f"**`{name}`**: {scenario.title} ({scenario.duration:g} s).\n\n"
            f"{_description_markdown(scenario.description)}"
        )
    return "\n\n".join(blocks)


def lessons_table():
    """Each lesson of ``assets/lessons/``, in the picker's order: its link, title, mode and number of stops."""
    lessons = [tomllib.loads(path.read_text(encoding="utf-8")) | {"link": path.stem} for path in LESSONS.glob("*.toml")]
    lines = ["| link | title | mode | stops |", "|---|---|---|---|"]
    for lesson in sorted(lessons, key=lambda lesson: lesson["order"]):
        title, stops = _cell(lesson["title"]["en"]), len(lesson["steps"])
        lines.append(f"| `?lesson={lesson['link']}` | {title} | `{lesson['mode']}` | {stops} |")
    return "\n".join(lines)


TABLES = {"parameters": parameter_table, "schema": schema_table, "modes": modes_list, "lessons": lessons_table}


def on_page_markdown(markdown, page, **_):
    def table(match):
        name = match["name"]
        if name not in TABLES:
            raise PluginError(f"{page.file.src_uri}: no generated table {name!r}; known: {', '.join(TABLES)}")
        return TABLES[name]()

    return MARKER.sub(table, markdown)


def on_files(files, config, **_):
    for pattern in PUBLISHED_ASSETS:
        for path in sorted((ROOT / "assets").glob(pattern)):
            files.append(File.generated(config, f"assets/{path.name}", abs_src_path=str(path)))
    return files
