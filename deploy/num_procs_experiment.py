#!/usr/bin/env python3
"""Does ``python -m app --num-procs N`` (no balancer) keep a page and its websocket on one process?

    python3 -m app --port 5210 --num-procs 2 &      # then:
    python3 deploy/num_procs_experiment.py --url http://localhost:5210/ [--sessions 10]

With ``--num-procs`` Bokeh forks N processes that accept on one shared socket; the kernel hands each new
connection to whichever process accepts first.  A browser's page (``GET /``, which creates the session) and
its websocket (``/ws``) are two connections, so they may reach different processes.  For each browser-like
session this prints the pid that accepted each connection (read from ``ss -tnp``, Linux, needs the right to see
the server's sockets) and whether the document pulled over the websocket is the page's own (same root ids)
or one built afresh by the other process, which also takes its stylesheets from cdn.holoviz.org instead of
the server's /static (unstyled on a classroom network without Internet access).  It also opens
``bokeh.client.pull_session`` sessions, which use only a websocket and therefore never split.
Exits 0: it reports, it does not judge.
"""

import argparse
import asyncio
import json
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

from tornado.websocket import websocket_connect

sys.path.insert(0, str(Path(__file__).resolve().parent))
import check  # noqa: E402 - deploy/check.py, next to this file

USERS = re.compile(r"pid=(\d+)")


def server_pid(server_port, client_port):
    """The pid owning the server end of the TCP connection from local client_port to server_port."""
    query = f"( sport = :{server_port} and dport = :{client_port} )"
    out = subprocess.run(
        ["ss", "-tnpH", "state", "established", query], capture_output=True, text=True, check=False
    ).stdout
    match = USERS.search(out)
    return int(match.group(1)) if match else None


async def browser_session(target):
    connection = target.connection()
    connection.request("GET", target.path, headers={"Host": target.netloc, "Accept": "text/html"})
    response = connection.getresponse()
    body = response.read().decode()
    page_pid = server_pid(target.port, connection.sock.getsockname()[1])
    connection.close()
    item = json.loads(check.RENDER_ITEMS.search(body).group(1))[0]
    ws = await websocket_connect(
        target.ws_request({"Origin": target.origin}),
        subprotocols=["bokeh", item["token"]],
        max_message_size=20 * 1024 * 1024,
    )
    try:
        ws_pid = server_pid(target.port, ws.protocol.stream.socket.getsockname()[1])
        doc = await check.pull_document(ws)
    finally:
        ws.close()
    own = [root["id"] for root in doc["roots"]] == item["root_ids"]
    return page_pid, ws_pid, own, json.dumps(doc).count(check.PANEL_CDN)


async def browsers(target, count):
    rows = []
    for i in range(count):
        try:
            page_pid, ws_pid, own, cdn = await browser_session(target)
            rows.append((page_pid, ws_pid, own, cdn))
            pulled = "the page's own document" if own else "a NEW document (the session was built again)"
            print(
                f"browser {i + 1:2d}: page on pid {page_pid}, websocket on pid {ws_pid}: "
                f"{'same process' if page_pid == ws_pid else 'DIFFERENT process'}, pulled {pulled}, "
                f"{cdn} stylesheet(s) from {check.PANEL_CDN}",
                flush=True,
            )
        except Exception as error:  # noqa: BLE001
            rows.append((None, None, None, None))
            print(f"browser {i + 1:2d}: FAILED {error!r}", flush=True)
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--url", default="http://localhost:5210/")
    parser.add_argument("--sessions", type=int, default=10)
    args = parser.parse_args(argv)
    target = check.Target(args.url, distinct_clients=False, insecure=False)
    target.connect_host = "127.0.0.1" if target.host == "localhost" else target.host

    check.check_pull_sessions(target, args.sessions)
    rows = asyncio.run(browsers(target, args.sessions))
    done = [row for row in rows if row[0] is not None]
    split = sum(1 for page, ws, _, _ in done if page != ws)
    rebuilt = sum(1 for _, _, own, _ in done if not own)
    cdn = sum(1 for *_, refs in done if refs)
    pids = Counter(pid for row in done for pid in row[:2])
    print(
        f"summary: {len(done)}/{len(rows)} browser sessions worked; {split} had page and websocket on different "
        f"processes; {rebuilt} pulled a rebuilt document instead of the page's; {cdn} refer to stylesheets on "
        f"{check.PANEL_CDN}; connections per pid {dict(pids)}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
