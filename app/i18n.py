"""The dashboard's words in every language: one catalogue file a language, ``app/locales/LANGUAGE.toml``.

A catalogue is TOML whose every value is a template (``str.format`` fields, ``{time_s:.2f}``), found by its
dotted key, its tables' names then its own (``[lesson] begin = ...`` is ``lesson.begin``):

- ``name``, the language's own name, as the language picker shows it;
- the dashboard's own words, by feature: ``dashboard``, ``inputs`` (``inputs.KEY.label``, ``.unit`` where the
  unit differs by language, ``inputs.KEY.choices.CHOICE``), ``lesson``, ``measured``, ``families``, and its
  messages: ``input``, ``link``, ``bench``, ``server`` and those of its cards;
- the model's messages and words by their ids (``model.messages``: ``run.relay_tripped``, ``summary.*``,
  ``event.*``...) and the built-in scenarios' titles (``scenario_titles.NAME``, in English their files');
- the bench page's own words, which its script says by key: ``page``, ``figures``, ``schematic``.

The model's English lives in the model, once: ``en.toml`` holds the dashboard's English only, and the English
catalogue is it with ``model.messages.TEMPLATES``.  Every other catalogue has exactly the English keys, less
the model's groups no dashboard user meets (``model.messages.ENGLISH_ONLY``, shown in English), each with the
same fields; ``add_catalogue`` refuses one that does not, naming what is wrong.  Adding a language is adding
its file.  Lessons are content: their texts stay in their files (``lessons.files``).

A ``Message`` (``model.messages``) is worded in a language by ``render``; a value of it that is a message,
or a list of them, is worded in that language too, and a number is written in its decimal mark
(``format.decimal_mark``: 1,5 in French).
"""

import string
import tomllib
import types
from collections.abc import Mapping, Sequence
from pathlib import Path

import param

from model.messages import ENGLISH_ONLY, TEMPLATES, Message, fill
from model.scenario import BUILTIN_NAMES, load_scenario

FOLDER = Path(__file__).with_name("locales")
ENGLISH = "en"


class CatalogueError(ValueError):
    """A catalogue file that cannot be used; the message names the file and what is wrong."""


def _flatten(table, where, prefix=""):
    for key, value in table.items():
        path = prefix + key
        if "." in key:
            raise CatalogueError(f"{where}: key {path!r} holds a dot, which separates a key's parts")
        if isinstance(value, dict):
            yield from _flatten(value, where, path + ".")
        elif isinstance(value, str):
            yield path, value
        else:
            raise CatalogueError(f"{where}: {path} must be text, not {value!r}")


def read_catalogue(path):
    """``{key: template}`` of the catalogue file at ``path``, its tables' keys joined by dots."""
    path = Path(path)
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as error:
        raise CatalogueError(f"{path}: {error}") from None
    return dict(_flatten(table, path))


def fields(template):
    """The names of the fields of ``template``."""
    return {name for _, name, _, _ in string.Formatter().parse(template) if name is not None}


def _english():
    words = read_catalogue(FOLDER / f"{ENGLISH}.toml")
    again = sorted(words.keys() & TEMPLATES.keys())
    if again:
        raise CatalogueError(f"{ENGLISH}.toml repeats the model's own English: {', '.join(again)}")
    # A built-in scenario's English title is its file's.
    titles = {f"scenario_titles.{name}": load_scenario(name).title for name in BUILTIN_NAMES}
    return {**words, **TEMPLATES, **titles}


_CATALOGUES = {ENGLISH: _english()}


def is_english_only(key):
    """Whether ``key`` is a model message no dashboard user meets, shown in English in every language."""
    return key.split(".", 1)[0] in ENGLISH_ONLY


def problems(words):
    """What makes ``words`` (``read_catalogue``) unfit to be a catalogue: keys missing or unknown, fields
    unlike the English ones."""
    english = _CATALOGUES[ENGLISH]
    wanted = {key for key in english if not is_english_only(key)}
    found = [f"missing: {', '.join(sorted(wanted - words.keys()))}"] if wanted - words.keys() else []
    if words.keys() - wanted:
        found.append(
            f"not in the English catalogue, or shown in English only: {', '.join(sorted(words.keys() - wanted))}"
        )
    found += [
        f"{key} has the fields {sorted(fields(words[key]))}, the English {sorted(fields(english[key]))}"
        for key in sorted(wanted & words.keys())
        if fields(words[key]) != fields(english[key])
    ]
    return found


def add_catalogue(path):
    """Take the catalogue file at ``path`` (``LANGUAGE.toml``) as its language, beside those already here; the
    language, which the picker offers from now on.  A CatalogueError names what makes the file unfit."""
    path = Path(path)
    words = read_catalogue(path)
    found = problems(words)
    if found:
        raise CatalogueError(f"{path}: " + "; ".join(found))
    _CATALOGUES[path.stem] = words
    return path.stem


def remove_catalogue(language):
    """Forget the catalogue ``add_catalogue`` took for ``language`` (English stays)."""
    if language != ENGLISH:
        _CATALOGUES.pop(language, None)


class _Languages(Sequence):
    """The languages that have a catalogue, English first, as they are now."""

    def __getitem__(self, index):
        return list(_CATALOGUES)[index]

    def __len__(self):
        return len(_CATALOGUES)


LANGUAGES = _Languages()
"""The languages of the catalogues, English first; one ``add_catalogue`` takes joins it."""


def catalogue(language):
    """Every ``{key: template}`` of ``language``'s catalogue, read-only (the English one with the model's)."""
    return types.MappingProxyType(_CATALOGUES[language])


def template(key, language):
    """The template ``key`` in ``language``; the English one for a message shown in English only."""
    words = _CATALOGUES[language]
    if key not in words and is_english_only(key):
        return _CATALOGUES[ENGLISH][key]
    return words[key]


def word(key, language=ENGLISH, /, **values):
    """The text ``key`` in ``language``, its fields filled from ``values`` (a message among them worded in the
    language too)."""
    return fill(
        template(key, language),
        values,
        word=lambda piece: render(piece, language),
        separator=template("format.list_separator", language),
        decimal_mark=template("format.decimal_mark", language),
    )


def render(text, language):
    """A Message ``text`` in ``language``; "" (no message) stays ""."""
    if isinstance(text, Message):
        return word(text.id, language, **text.values)
    if text == "":
        return ""
    raise TypeError(f"only a Message can be worded in a language, not {text!r}")


def message(key, /, **values):
    """The Message ``key`` of the catalogues with ``values`` in its fields, as English text."""
    return Message(key, word(key, ENGLISH, **values), values)


class Word(Mapping):
    """The text ``key`` in every language, ``word[language]``, its fields filled from ``values``; with
    ``language`` given, the text in that language whatever the language asked (a language's own name)."""

    def __init__(self, key, language=None, /, **values):
        # Not ``values``: a Mapping's values() is its texts.
        self.key, self.language, self.field_values = key, language, values

    def __getitem__(self, language):
        return word(self.key, self.language or language, **self.field_values)

    def __iter__(self):
        return iter(LANGUAGES)

    def __len__(self):
        return len(LANGUAGES)

    def message(self):
        """This word as a Message, to be a value of another."""
        return message(self.key, **self.field_values)


class _LanguageNames(Mapping):
    """Language -> its own name (``Word``) for every language that has a catalogue now."""

    def __getitem__(self, language):
        if language not in _CATALOGUES:
            raise KeyError(language)
        return Word("name", language)

    def __iter__(self):
        return iter(LANGUAGES)

    def __len__(self):
        return len(LANGUAGES)


LANGUAGE_NAMES = _LanguageNames()


class LanguageSelector(param.Selector):
    """A language, checked against ``LANGUAGES`` as they are when it is set: one ``add_catalogue`` took after
    the parameter was declared is accepted too."""

    def _validate_value(self, value, allow_None=None):
        if value not in LANGUAGES:
            raise ValueError(f"{value!r} is not a language of the catalogues ({', '.join(LANGUAGES)})")


def _add_folder():
    for path in sorted(FOLDER.glob("*.toml")):
        if path.stem != ENGLISH:
            add_catalogue(path)


_add_folder()
