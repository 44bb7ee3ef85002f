#!/usr/bin/env python3
"""Smoke test of a running deployment (deploy/serve.sh, or any nginx in front of ``python -m app``).

    python3 deploy/check.py --url http://localhost:8080/ [--sessions 6] [--browsers 8] [--expect-backends 2]

Prints one ``PASS``/``FAIL`` line per check and exits 1 if any failed:

* ``liveness``: ``GET /liveness`` through nginx answers 200 ``{"/liveness": true}``;
* ``static``: a BokehJS bundle under ``/static`` comes through;
* ``pull-session``: ``bokeh.client.pull_session`` gets a document with models, several times.  It opens only
  the websocket (the session is created by the websocket, no page GET), so it tests the proxying of ``/ws``;
* ``browser-sessions``: what a browser does: ``GET /`` (the backend creates the session and answers a page
  with its token and root ids), then a websocket to ``/ws`` with that token, the public ``Origin`` and the
  cookies the page set, and a PULL-DOC request; the pulled document must be the page's (same root ids, and
  stylesheets from the server's /static rather than Panel's CDN, which a rebuilt session refers to);
* ``sticky``: for each of those, nginx's ``X-Upstream`` header names the same backend for the page and its
  websocket.  (Bokeh would not fail otherwise: a websocket reaching another process builds a second session
  under the same id there: the page shows, but each such page is built twice, the first session idles until
  it expires, and the second one's stylesheets come from cdn.holoviz.org, unstyled without Internet access);
* ``spread``: those browsers, each a fresh cookie jar and, on a loopback URL under Linux, its own client address
  127.0.0.N, landed on at least ``--expect-backends`` different backends;
* ``origin``: a websocket upgrade with ``Origin: http://evil.example`` is refused with 403 while the public
  origin is accepted.

Standard library plus bokeh and tornado; the pull-session check imports ``app.dashboard`` from this repository
for the dashboard's Bokeh models.
"""

import argparse
import asyncio
import http.client
import http.cookies
import ipaddress
import json
import re
import socket
import ssl
import sys
import urllib.parse
from collections import Counter
from contextlib import nullcontext
from pathlib import Path

from bokeh.client import pull_session
from bokeh.client.websocket import WebSocketClientConnectionWrapper
from bokeh.protocol import Protocol
from bokeh.protocol.receiver import Receiver
from bokeh.util.token import generate_jwt_token, generate_session_id
from tornado.httpclient import HTTPClientError, HTTPRequest
from tornado.ioloop import IOLoop
from tornado.websocket import websocket_connect

TIMEOUT = 60.0
FOREIGN_ORIGIN = "http://evil.example"
RENDER_ITEMS = re.compile(r"const render_items = (\[.*?\]);\s*$", re.MULTILINE)
PANEL_CDN = "cdn.holoviz.org"
"""Stylesheets a session refers to there, not to the server's /static, mark a session rebuilt by a process
that did not serve its page: its styling fails on a network without Internet access."""
BOKEH_BUNDLE = re.compile(r'src="(static/js/bokeh\.min\.js[^"]*)"')

failures = []


def report(name, ok, detail):
    print(f"{'PASS' if ok else 'FAIL'} {name}: {detail}", flush=True)
    if not ok:
        failures.append(name)


class Target:
    """The public URL, split, plus the address to connect to and the client addresses to use."""

    def __init__(self, url, distinct_clients, insecure):
        parts = urllib.parse.urlsplit(url)
        if parts.scheme not in ("http", "https"):
            raise SystemExit(f"check.py: --url must be http:// or https://, not {url!r}")
        self.tls = parts.scheme == "https"
        self.host = parts.hostname
        self.port = parts.port or (443 if self.tls else 80)
        self.netloc = parts.netloc  # Host and Origin exactly as a browser sends them
        self.origin = f"{parts.scheme}://{parts.netloc}"
        self.path = parts.path.rstrip("/") + "/"
        self.url = f"{self.origin}{self.path}"
        self.ws_url = f"{'wss' if self.tls else 'ws'}://{parts.netloc}{self.path}ws"
        self.ssl_context = ssl.create_default_context()
        if insecure:
            self.ssl_context.check_hostname = False
            self.ssl_context.verify_mode = ssl.CERT_NONE
        self.connect_host = self.host
        self.sources = [None]
        if distinct_clients and sys.platform.startswith("linux"):
            try:
                address = socket.getaddrinfo(self.host, self.port, socket.AF_INET, socket.SOCK_STREAM)[0][4][0]
            except OSError:
                address = None
            if address and ipaddress.ip_address(address).is_loopback:
                # Linux routes all of 127.0.0.0/8 to lo: each fake browser gets its own client address.
                self.connect_host = address
                self.sources = [f"127.0.0.{10 + i}" for i in range(200)]

    def source(self, i):
        return self.sources[i % len(self.sources)]

    def connection(self, source=None):
        address = (source, 0) if source else None
        if self.tls:
            return http.client.HTTPSConnection(
                self.connect_host, self.port, timeout=TIMEOUT, source_address=address, context=self.ssl_context
            )
        return http.client.HTTPConnection(self.connect_host, self.port, timeout=TIMEOUT, source_address=address)

    def ws_request(self, headers, source=None):
        url = self.ws_url
        if self.connect_host != self.host:
            url = url.replace(f"//{self.netloc}", f"//{self.connect_host}:{self.port}", 1)
        return HTTPRequest(
            url,
            headers={"Host": self.netloc, **headers},
            network_interface=source,
            connect_timeout=TIMEOUT,
            request_timeout=TIMEOUT,
            validate_cert=self.ssl_context.verify_mode != ssl.CERT_NONE,
        )


def http_get(target, path, source=None, cookies=None, accept="*/*"):
    """GET path; returns (status, headers, body).  ``cookies``, a dict, is updated from Set-Cookie."""
    connection = target.connection(source)
    headers = {"Host": target.netloc, "User-Agent": "deploy-check", "Accept": accept}
    if cookies:
        headers["Cookie"] = "; ".join(f"{key}={value}" for key, value in cookies.items())
    try:
        connection.request("GET", target.path + path.lstrip("/"), headers=headers)
        response = connection.getresponse()
        body = response.read()
    finally:
        connection.close()
    if cookies is not None:
        for header in response.headers.get_all("Set-Cookie") or []:
            jar = http.cookies.SimpleCookie()
            jar.load(header)
            cookies.update({key: morsel.value for key, morsel in jar.items()})
    return response.status, response.headers, body


def count_models(value):
    """Model representations ({"type": "object", "id": ...}) anywhere in a document's JSON."""
    if isinstance(value, dict):
        own = 1 if value.get("type") == "object" and "id" in value else 0
        return own + sum(count_models(item) for item in value.values())
    if isinstance(value, list):
        return sum(count_models(item) for item in value)
    return 0


async def read_message(ws, receiver):
    while True:
        fragment = await asyncio.wait_for(ws.read_message(), TIMEOUT)
        if fragment is None:
            raise ConnectionError(f"websocket closed by the server ({ws.close_code} {ws.close_reason})")
        message = await receiver.consume(fragment)
        if message is not None:
            return message


async def pull_document(ws):
    """Speak the Bokeh protocol as BokehJS does: wait for ACK, send PULL-DOC-REQ, return the reply's doc JSON."""
    protocol = Protocol()
    receiver = Receiver(protocol)
    message = await read_message(ws, receiver)
    if message.msgtype != "ACK":
        raise ConnectionError(f"expected ACK, got {message.msgtype}")
    request = protocol.create("PULL-DOC-REQ")
    await request.send(WebSocketClientConnectionWrapper(ws))
    while True:
        message = await read_message(ws, receiver)
        if message.msgtype == "PULL-DOC-REPLY" and message.header.get("reqid") == request.header["msgid"]:
            return message.content["doc"]
        if message.msgtype == "ERROR":
            raise ConnectionError(f"server error: {message.content}")


async def browser_session(target, source):
    """One fresh browser tab: page, then its websocket.  Returns a dict describing what happened."""
    cookies = {}
    status, headers, body = await asyncio.to_thread(http_get, target, "/", source, cookies, "text/html")
    if status != 200:
        raise ConnectionError(f"GET / answered {status}")
    page_upstream = headers.get("X-Upstream")
    match = RENDER_ITEMS.search(body.decode())
    if not match:
        raise ConnectionError("the page has no Bokeh render_items")
    item = json.loads(match.group(1))[0]
    token, root_ids = item["token"], item["root_ids"]
    bundle = BOKEH_BUNDLE.search(body.decode())
    static_upstream = None
    if bundle:
        status, static_headers, _ = await asyncio.to_thread(http_get, target, bundle.group(1), source, cookies)
        static_upstream = static_headers.get("X-Upstream") if status == 200 else f"status {status}"
    ws_headers = {"Origin": target.origin}
    if cookies:
        ws_headers["Cookie"] = "; ".join(f"{key}={value}" for key, value in cookies.items())
    ws = await websocket_connect(
        target.ws_request(ws_headers, source), subprotocols=["bokeh", token], max_message_size=20 * 1024 * 1024
    )
    try:
        ws_upstream = ws.headers.get("X-Upstream")
        doc = await pull_document(ws)
    finally:
        ws.close()
    pulled_ids = [root["id"] for root in doc.get("roots", [])]
    return {
        "source": source,
        "cookies": cookies,
        "page": page_upstream,
        "static": static_upstream,
        "ws": ws_upstream,
        "root_ids": root_ids,
        "pulled_ids": pulled_ids,
        "models": count_models(doc),
        "cdn": json.dumps(doc).count(PANEL_CDN),
    }


def check_liveness(target):
    try:
        status, headers, body = http_get(target, "/liveness")
        ok = status == 200 and json.loads(body) == {"/liveness": True}
        report(
            "liveness",
            ok,
            f"GET {target.url}liveness -> {status} {body.decode().strip()} (X-Upstream {headers.get('X-Upstream')})",
        )
    except Exception as error:  # noqa: BLE001 - any failure is a FAIL line
        report("liveness", False, f"GET {target.url}liveness: {error!r}")


def check_static(target):
    try:
        status, headers, body = http_get(target, "/static/js/bokeh.min.js")
        report(
            "static",
            status == 200 and len(body) > 100_000,
            f"GET /static/js/bokeh.min.js -> {status}, {len(body)} bytes (X-Upstream {headers.get('X-Upstream')})",
        )
    except Exception as error:  # noqa: BLE001
        report("static", False, f"GET /static/js/bokeh.min.js: {error!r}")


def register_models():
    """Define the dashboard's Bokeh models here too (Panel's, and those its components generate, such as
    BenchCanvas1), or pull_session cannot decode the document."""
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    import app.dashboard  # noqa: F401


def check_pull_sessions(target, count):
    try:
        register_models()
    except Exception as error:  # noqa: BLE001
        report("pull-session", False, f"cannot import the dashboard's models (app.dashboard): {error!r}")
        return
    from app.compat import certificates_unchecked  # on the path register_models set

    io_loop = IOLoop(make_current=False)
    counts, errors = [], []
    # pull_session takes no TLS options of its own.
    trusting = certificates_unchecked() if target.ssl_context.verify_mode == ssl.CERT_NONE else nullcontext()
    try:
        with trusting:
            for _ in range(count):
                try:
                    with pull_session(url=target.url, io_loop=io_loop) as session:
                        document = session.document
                        counts.append((len(document.roots), len(document.models)))
                except Exception as error:  # noqa: BLE001
                    errors.append(repr(error))
    finally:
        io_loop.close(all_fds=True)
    ok = not errors and len(counts) == count and all(roots > 0 and models > 10 for roots, models in counts)
    detail = f"{len(counts)}/{count} documents, (roots, models) = {sorted(set(counts))}"
    report("pull-session", ok, detail + (f"; errors: {errors[:3]}" if errors else ""))


async def check_browsers(target, count, max_count, expect_backends):
    sessions, errors = [], []
    i = 0
    while i < count or (len({s["page"] for s in sessions}) < expect_backends and i < max_count and not errors):
        try:
            sessions.append(await browser_session(target, target.source(i)))
        except Exception as error:  # noqa: BLE001
            errors.append(f"{target.source(i) or 'client'}: {error!r}")
        i += 1
    good = [s for s in sessions if s["root_ids"] == s["pulled_ids"] and s["models"] > 10 and not s["cdn"]]
    rebuilt = [s for s in sessions if s["root_ids"] != s["pulled_ids"] or s["cdn"]]
    report(
        "browser-sessions",
        not errors and len(good) == i,
        f"{len(good)}/{i} pages pulled their own document over /ws "
        f"(models per document {sorted({s['models'] for s in sessions})})"
        + (
            f"; {len(rebuilt)} got a document rebuilt by another process (new root ids, stylesheets from {PANEL_CDN})"
            if rebuilt
            else ""
        )
        + (f"; errors: {errors[:3]}" if errors else ""),
    )

    if not sessions:
        report("sticky", False, "no session to look at")
        report("spread", False, "no session to look at")
        return
    if all(s["page"] for s in sessions):
        split = [s for s in sessions if not (s["page"] == s["ws"] == (s["static"] or s["page"]))]
        report(
            "sticky",
            not split,
            f"{len(sessions) - len(split)}/{len(sessions)} sessions had page, static file and websocket on one "
            "backend (X-Upstream)"
            + (f"; split: {[(s['page'], s['static'], s['ws']) for s in split][:3]}" if split else ""),
        )
    else:
        report("sticky", False, "no X-Upstream header: add `add_header X-Upstream $upstream_addr always;` to nginx")
    spread = Counter(s["page"] for s in sessions)
    cookie = any("bench_backend" in s["cookies"] for s in sessions)
    clients = "one client address" if target.sources == [None] else f"client addresses 127.0.0.10-{9 + i}"
    how = f"{'cookie bench_backend, ' if cookie else 'no balancing cookie, '}{clients}"
    hint = (
        ""
        if len(spread) >= expect_backends or cookie
        else "; nginx hashes client addresses (ip_hash groups a whole /24, as 127.0.0.x)"
    )
    report(
        "spread",
        len(spread) >= expect_backends,
        f"{i} fresh browsers ({how}) on {len(spread)} backend(s), expected >= {expect_backends}: "
        f"{dict(sorted(spread.items()))}{hint}",
    )


async def check_origin(target):
    token = generate_jwt_token(generate_session_id())
    outcomes = {}
    for origin in (FOREIGN_ORIGIN, target.origin):
        try:
            ws = await websocket_connect(target.ws_request({"Origin": origin}), subprotocols=["bokeh", token])
            outcomes[origin] = 101
            ws.close()
        except HTTPClientError as error:
            outcomes[origin] = error.code
        except Exception as error:  # noqa: BLE001
            outcomes[origin] = repr(error)
    report(
        "origin",
        outcomes[FOREIGN_ORIGIN] == 403 and outcomes[target.origin] == 101,
        f"websocket upgrade with Origin {FOREIGN_ORIGIN} -> {outcomes[FOREIGN_ORIGIN]} (want 403), "
        f"with Origin {target.origin} -> {outcomes[target.origin]} (want 101)",
    )


async def check_async(target, args):
    await check_browsers(target, args.browsers, max(args.max_browsers, args.browsers), args.expect_backends)
    await check_origin(target)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Smoke-test a deployment of the dashboard behind nginx.")
    parser.add_argument("--url", default="http://localhost:8080/", help="public URL (default http://localhost:8080/)")
    parser.add_argument("--sessions", type=int, default=6, help="bokeh.client.pull_session sessions (default 6)")
    parser.add_argument("--browsers", type=int, default=8, help="browser-like page+websocket sessions (default 8)")
    parser.add_argument(
        "--max-browsers",
        type=int,
        default=24,
        help="keep opening browsers up to this many until --expect-backends are seen (default 24)",
    )
    parser.add_argument(
        "--expect-backends",
        type=int,
        default=2,
        help="distinct backends the browsers must reach (default 2; 1 to skip)",
    )
    parser.add_argument(
        "--one-client-address", action="store_true", help="do not give each browser its own 127.0.0.N client address"
    )
    parser.add_argument("--insecure", action="store_true", help="do not verify an https URL's certificate")
    args = parser.parse_args(argv)
    target = Target(args.url, not args.one_client_address, args.insecure)
    check_liveness(target)
    check_static(target)
    check_pull_sessions(target, args.sessions)
    asyncio.run(check_async(target, args))
    print(
        f"{'FAIL' if failures else 'PASS'} all: {len(failures)} check(s) failed"
        + (f": {', '.join(failures)}" if failures else ""),
        flush=True,
    )
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
