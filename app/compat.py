"""The private parts of Panel, Bokeh and Tornado the project relies on, each behind one helper.

Each has no public equivalent in the versions pyproject.toml allows.  tests/test_compat.py fails when one of
the names below disappears or stops doing what the helper needs, so a new Panel or Bokeh breaks a test
rather than, silently, the page's latency or the load test.  Panel and Bokeh are imported where they are
used, so that importing this module imports neither.
"""

import contextlib


def answer_after(milliseconds):
    """Class decorator: a Panel component handles a change from the browser ``milliseconds`` after it arrives.

    Panel waits before handling the first change of a burst, so that the changes that follow within the wait
    are handled with it, by the private class attribute ``Syncable._debounce`` [ms] (50 in Panel 1.9, 20 in
    1.11), which its comment invites subclasses to override; there is no public setting.
    """

    def decorate(component_class):
        component_class._debounce = milliseconds
        return component_class

    return decorate


@contextlib.contextmanager
def sent_together():
    """The changes made inside the block reach the browser as one message, sent at its end.

    ``panel.io.unlocked``: exported by panel.io, described only in its API reference.  It also lets a change
    be sent from a callback that Panel runs without the document's lock, such as a widget's watcher.
    """
    from panel.io import unlocked

    with unlocked():
        yield


def send_to_page(component, message):
    """Send ``message`` (JSON-able) to a Panel ``JSComponent``'s page, where ``model.on("msg:custom")`` hears it.

    ``ReactiveESM._send_msg``: the way Panel's JSComponent guide sends from Python, private by its name.
    """
    component._send_msg(message)


def page_urls(urls):
    """Panel's bundled ``urls`` of an extension's files (a model's ``__javascript__`` or ``__css__``) as its page
    links them: relative to the page, with the path prefix of the session's request (behind a proxy).

    ``Resources.adjust_paths``: what Panel's page template applies to the same lists, public by its name but
    not documented.
    """
    from panel.io.resources import Resources

    return Resources(mode="server").adjust_paths(urls)


def loads_its_own_files(model):
    """Whether the Bokeh ``model`` of a Panel extension loads its scripts and styles itself when it renders.

    Panel 1.11 gives such models an ``external_resources`` property, which its page script resolves as the
    component renders; Panel 1.9 has neither the property nor the loading.
    """
    return "external_resources" in model.properties()


def client_stream(session):
    """The Tornado ``IOStream`` under a ``bokeh.client`` session's websocket, e.g. to ``set_nodelay(True)``.

    bokeh.client keeps its connection, its websocket wrapper and Tornado's websocket private, and Tornado's
    websocket client its stream.
    """
    return session._connection._socket._socket.stream


def run_until_closed(session):
    """Run a ``bokeh.client`` session's IOLoop, handling the server's messages, until its websocket closes.

    ``ClientSession._loop_until_closed`` is documented "for testing only", and calls this method of the
    session's private connection.
    """
    session._connection.loop_until_closed()


@contextlib.contextmanager
def certificates_unchecked():
    """Inside the block, a websocket opened without TLS options of its own accepts any certificate.

    For ``bokeh.client.pull_session`` against a deployment with a self-signed certificate: pull_session takes
    no TLS options, and Tornado's ``websocket_connect`` fills the request's missing options from the private
    ``HTTPRequest._DEFAULTS``, not from the public ``AsyncHTTPClient.configure(defaults=...)``.
    """
    from tornado.httpclient import HTTPRequest

    before = HTTPRequest._DEFAULTS
    HTTPRequest._DEFAULTS = {**before, "validate_cert": False}
    try:
        yield
    finally:
        HTTPRequest._DEFAULTS = before
