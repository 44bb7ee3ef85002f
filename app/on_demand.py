"""Scripts most pages never use, loaded into a page when a part of it first needs them.

KaTeX (a lesson's math) and FilePond (the upload) are about 500 KiB that Panel, told by ``pn.extension``,
puts on every page, where fetching and evaluating them took about 60 ms of each load (docs/performance.md),
for parts most sessions never open.  Each session names no extension (``session_extensions``), and a part
asks ``OnDemand.need(extension, then)`` instead: the page loads the extension's scripts and styles, the URLs
Panel would have written into it, and ``then`` runs once they are in, before the part's models reach the page.
"""

import panel as pn
from panel.models.file_dropper import FileDropper
from panel.models.katex import KaTeX

from .bench import protocol
from .compat import loads_its_own_files, page_urls
from .i18n import message

MODELS = {"katex": KaTeX, "filedropper": FileDropper}
"""The Bokeh model of each ``protocol.Extension``, which declares the files its browser side needs."""


def session_extensions():
    """Tell Panel that the session being created uses no extension but those loaded on demand.

    Without it Panel links every extension whose models are imported into each page (``pn.extension`` at
    import time names them for every session alike)."""
    pn.extension()


def extension_files(name):
    """The scripts and styles of extension ``name`` as Panel links them into a page (``protocol.ExtensionFiles``);
    None where its model loads them itself as it renders (Panel 1.11)."""
    model = MODELS[name]
    if loads_its_own_files(model):
        return None
    return protocol.ExtensionFiles(scripts=page_urls(model.__javascript__), styles=page_urls(model.__css__))


class OnDemand:
    """The extensions one page has loaded, and what waits for those it is loading.

    ``publish`` sets the extensions the page is to load (``BenchCanvas.extensions``), ``fail`` tells the session
    what went wrong; ``loaded`` is called with the page's ``protocol.Loaded``."""

    def __init__(self, publish, fail):
        self._publish = publish
        self._fail = fail
        self._loaded = set()
        self._waiting = {}

    def need(self, name, then):
        """Run ``then()`` once extension ``name`` is loaded in the page: now, if it is."""
        if name not in self._loaded and loads_its_own_files(MODELS[name]):
            self._declare(name)
        if name in self._loaded:
            then()
            return
        self._waiting.setdefault(name, []).append(then)
        self._publish_wanted()

    def loaded(self, name, failed=None):
        """The page has loaded ``name``, or ``failed`` at that URL (what waited is dropped, so that a part asked
        again asks the page again)."""
        waiting = self._waiting.pop(name, [])
        if failed is not None:
            self._publish_wanted()
            self._fail(message("bench.extension_failed", url=failed))
            return
        self._declare(name)
        self._publish_wanted()
        for then in waiting:
            then()

    def _declare(self, name):
        self._loaded.add(name)
        # The session's own record: else Panel warns, as its models join the page, that it was not declared.
        pn.extension(name)

    def _publish_wanted(self):
        wanted = {name: extension_files(name) for name in sorted({*self._loaded, *self._waiting})}
        self._publish({name: protocol.as_message(files) for name, files in wanted.items() if files is not None})
