"""What the page is to a keyboard and a screen reader: a focus ring on every control, and the landmarks of the
page (its banner, its inputs, its main part).

Panel draws each component in a shadow root of its own, which no stylesheet of the page's head reaches: the
ring (``focus.css``) is given to every widget and to the bench by Panel's design system, as one stylesheet
the page loads once; the figures of the bench, which the page's script builds from their own document, carry
its text (``app/bench/plots.py``).
"""

import html
from pathlib import Path

import panel as pn
import param
from panel.theme.base import Inherit
from panel.theme.native import Native
from panel.widgets import Widget

from .bench.plots import FOCUS_CSS
from .bench.view import BenchCanvas
from .lessons.view import ChoiceButtons

_FOCUS = FOCUS_CSS.relative_to(Path(__file__).parent).as_posix()
"""focus.css as Panel finds it, beside this module, and serves it (by a URL of the design's class)."""


class BenchDesign(Native):
    """Panel's own design, and the focus ring of ``focus.css`` on every widget, on the bench's own controls and
    on a lesson's choices."""

    modifiers = {
        Widget: {"stylesheets": [Inherit, _FOCUS]},
        BenchCanvas: {"stylesheets": [Inherit, _FOCUS]},
        ChoiceButtons: {"stylesheets": [Inherit, _FOCUS]},
    }


class _Landmark(param.Parameterized):
    """A Panel layout whose element carries HTML attributes: Panel sends a parameter to the Bokeh property of its
    name, and Bokeh sets ``StyledElement.html_attributes`` on the element."""

    html_attributes = param.Dict(
        default={}, doc="The HTML attributes of the layout's element (Bokeh's own property): its ARIA role and name."
    )


class LandmarkRow(_Landmark, pn.Row):
    """A Row that is a landmark of the page: ``html_attributes={"role": "banner"}``, say."""


class LandmarkColumn(_Landmark, pn.Column):
    """A Column that is a landmark of the page: ``html_attributes={"role": "main"}``, say."""


SKIP_LINK = "bench-skip"
"""The class of the skip link, which the page's script answers by giving Play the focus (js/page.js)."""
SKIP_LINK_CSS = f"""
a.{SKIP_LINK} {{ display: inline-block; margin: 6px 8px; padding: 4px 8px; color: #fff; font-weight: bold; }}
a.{SKIP_LINK}:not(:focus) {{ position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%);
  white-space: nowrap; }}
a.{SKIP_LINK}:focus-visible {{ outline: 3px solid var(--bench-focus-color, #0b3d91); outline-offset: 2px; }}
"""
"""Out of sight until it has the focus; then in the banner, ringed as its controls are (focus.css)."""


def skip_link(text):
    """The page's first Tab stop, ``text`` (HTML-escaped), which brings the keyboard to the bench's Play."""
    return f'<a class="{SKIP_LINK}" href="#bench">{html.escape(text)}</a>'
