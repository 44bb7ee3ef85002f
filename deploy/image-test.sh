#!/usr/bin/env bash
# Build the project's container image and check that it serves the dashboard. Takes minutes: not in the suite.
#
#   sudo bash deploy/image-test.sh          (from any directory; the repository is this script's parent)
#
# Needs root and apt (Debian 12 or the like): installs podman, runc and debootstrap when missing, builds with
# podman + runc (crun refuses this kind of machine's cgroups), and reaches deb.debian.org (for the base) and
# the package index pip uses (for the build). No container registry is needed: unless BASE_IMAGE is given, the
# base is a Debian bookworm root with Python 3.11 made with debootstrap and imported as
# localhost/debian-python:bookworm (once, ~2 min, 300 MB; kept for the next run).
#
# Checks, each printed PASS or FAIL; exits 1 if any fails:
#   page        GET / answers 200 with the title "Fluid-coupling test bench"
#   healthcheck the image's HEALTHCHECK (GET /liveness) passes: podman healthcheck run
#   non-root    the app runs as bench (uid 1000), not root
#   assets      the package data is installed (app.asset() finds it in site-packages, not a checkout)
#   no-compile  numba loads the kernels from the cache made at build time (no cache file written since start)
#   ws-allowed  default BENCH_ALLOWED_ORIGINS=localhost:5006: a cross-origin websocket upgrade from
#               http://localhost:PORT is accepted (101), one from another host refused (403)
#   stop        podman stop ends the app at once (STOPSIGNAL) with exit code 0
#   ws-refused  with -e BENCH_ALLOWED_ORIGINS=example.org one from http://localhost:PORT is refused (403), one from
#               http://example.org accepted
#
# Environment (all optional):
#   BASE_IMAGE  base passed as --build-arg BASE (default localhost/debian-python:bookworm, made if missing)
#   IMAGE       tag to build (default localhost/bench:test)
#   PORT        port to serve on (default 5006, else a free one; the containers use the host's network)
#   CA_BUNDLE   CA bundle mounted for the build's downloads (default: pip's configured cert)
#   CACHE=1     let the build reuse cached layers (default: a build from scratch, timed)
#   CONTAINERS_CONF  podman config (default deploy/containers.conf: default_ulimits = [])
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(dirname "$here")
BASE_IMAGE=${BASE_IMAGE:-localhost/debian-python:bookworm}
IMAGE=${IMAGE:-localhost/bench:test}
export CONTAINERS_CONF=${CONTAINERS_CONF:-$here/containers.conf}
t0=$(date +%s)
failures=0
containers=()

say() { printf '== %s\n' "$*"; }
pm() { podman --runtime runc --cgroup-manager=cgroupfs "$@"; }
result() {  # NAME OK(0/1) DETAIL
    if [[ $2 == 0 ]]; then printf 'PASS  %-12s %s\n' "$1" "$3"; else printf 'FAIL  %-12s %s\n' "$1" "$3"; failures=$((failures + 1)); fi
}
cleanup() {
    local c
    for c in "${containers[@]}"; do pm stop -t 5 "$c" >/dev/null 2>&1 || true; pm rm -f "$c" >/dev/null 2>&1 || true; done
}
trap cleanup EXIT

[[ $(id -u) == 0 ]] || { echo "image-test.sh: run as root (podman with runc and cgroupfs, debootstrap)" >&2; exit 2; }

# --- tools --------------------------------------------------------------------------------------------------
missing=()
for tool in podman runc debootstrap; do command -v "$tool" >/dev/null || missing+=("$tool"); done
if ((${#missing[@]})); then
    say "installing ${missing[*]}"
    DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}" >/dev/null \
        || { apt-get update >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}" >/dev/null; }
fi
[[ -f $CONTAINERS_CONF ]] || printf '[containers]\ndefault_ulimits = []\n' >"$CONTAINERS_CONF"
say "podman $(podman --version | awk '{print $3}'), runc $(runc --version | awk 'NR==1{print $3}'), CONTAINERS_CONF=$CONTAINERS_CONF"

# --- pip settings for the build: the machine's CA bundle and its index, when it is a URL the build can reach --
pip_value() {  # the last value pip's configuration gives KEY (e.g. cert), empty if none
    { python3 -m pip config list 2>/dev/null || pip config list 2>/dev/null || true; } \
        | sed -n "s/^[^.]*\.$1='\(.*\)'\$/\1/p" | tail -n 1
}
CA_BUNDLE=${CA_BUNDLE:-${PIP_CERT:-$(pip_value cert)}}
CA_BUNDLE=${CA_BUNDLE:-/etc/ssl/certs/ca-certificates.crt}
[[ -f $CA_BUNDLE ]] || { echo "image-test.sh: no CA bundle at $CA_BUNDLE" >&2; exit 2; }
build_args=(--build-arg "BASE=$BASE_IMAGE" --build-arg "PIP_CERT=/etc/ssl/certs/ca-certificates.crt")
index=${PIP_INDEX_URL:-$(pip_value index-url)}
[[ $index == http* ]] && build_args+=(--build-arg "PIP_INDEX_URL=$index")
extra=$(for url in ${PIP_EXTRA_INDEX_URL:-$(pip_value extra-index-url)}; do [[ $url == http* ]] && printf '%s ' "$url"; done || true)
[[ -n $extra ]] && build_args+=(--build-arg "PIP_EXTRA_INDEX_URL=${extra% }")
trusted=${PIP_TRUSTED_HOST:-$(pip_value trusted-host)}
[[ -n $trusted ]] && build_args+=(--build-arg "PIP_TRUSTED_HOST=$trusted")
say "CA bundle $CA_BUNDLE; index ${index:-PyPI, as pip defaults to}${extra:+; extra $extra} (file:// indexes are not passed)"

# --- base image ---------------------------------------------------------------------------------------------
if ! pm image exists "$BASE_IMAGE"; then
    [[ $BASE_IMAGE == localhost/debian-python:bookworm ]] \
        || { echo "image-test.sh: base $BASE_IMAGE is not here; pull it or leave BASE_IMAGE unset" >&2; exit 2; }
    say "making $BASE_IMAGE with debootstrap"
    rootfs=$(mktemp -d /var/tmp/debian-python.XXXXXX)
    tb=$(date +%s)
    debootstrap --variant=minbase --include=python3,python3-venv,python3-pip,ca-certificates bookworm "$rootfs" \
        >"$rootfs.log" 2>&1 || { tail -n 20 "$rootfs.log" >&2; exit 1; }
    tar -C "$rootfs" -c . | pm import - "$BASE_IMAGE" >/dev/null
    rm -rf "$rootfs" "$rootfs.log"
    say "base made in $(( $(date +%s) - tb )) s"
fi

# --- build --------------------------------------------------------------------------------------------------
say "building $IMAGE from $repo (base $BASE_IMAGE)"
log=$(mktemp /var/tmp/bench-build.XXXXXX.log)
previous=$(pm image inspect --format '{{.Id}}' "$IMAGE" 2>/dev/null || true)
cache=(--no-cache)
[[ ${CACHE:-0} == 1 ]] && cache=()
tb=$(date +%s)
# --format docker: the OCI image format has no HEALTHCHECK.
if ! pm build "${cache[@]}" --format docker --network host -v "$CA_BUNDLE:/etc/ssl/certs/ca-certificates.crt:ro" \
        "${build_args[@]}" -t "$IMAGE" -f "$repo/Dockerfile" "$repo" >"$log" 2>&1; then
    tail -n 40 "$log" >&2; echo "image-test.sh: build failed, log in $log" >&2; exit 1
fi
build_time=$(( $(date +%s) - tb ))
rm -f "$log"
[[ -n $previous && $previous != $(pm image inspect --format '{{.Id}}' "$IMAGE") ]] && { pm rmi "$previous" >/dev/null 2>&1 || true; }
size=$(pm image inspect --format '{{.Size}}' "$IMAGE")
say "built in ${build_time} s; image size $(numfmt --to=si --suffix=B "$size") ($size bytes)"

# --- run ----------------------------------------------------------------------------------------------------
port_free() { python3 -c "import socket,sys; s=socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1); s.bind(('0.0.0.0', int(sys.argv[1])))" "$1" 2>/dev/null; }
if [[ -z ${PORT:-} ]]; then
    PORT=5006
    port_free "$PORT" || PORT=$(python3 -c "import socket; s=socket.socket(); s.bind(('0.0.0.0', 0)); print(s.getsockname()[1])")
fi
port_free "$PORT" || { echo "image-test.sh: port $PORT is busy" >&2; exit 2; }
errors=$(mktemp /var/tmp/bench-run.XXXXXX)
trap 'cleanup; rm -f "$errors" "$errors.no-timer"' EXIT
override=()  # with the host's network the container's port is the host's: another port needs another CMD
if [[ $PORT != 5006 ]]; then
    override=(--health-cmd "python -c \"import urllib.request,sys; sys.exit(0 if urllib.request.urlopen('http://localhost:$PORT/liveness', timeout=4).status == 200 else 1)\"")
fi
cmd=() default_env=()
if [[ $PORT != 5006 ]]; then
    cmd=(python -m app --address 0.0.0.0 --port "$PORT") default_env=(-e "BENCH_ALLOWED_ORIGINS=localhost:$PORT")
fi

http_get() {  # URL -> "STATUS BODY..." (status 0 if no answer)
    python3 - "$1" <<'PY'
import sys, urllib.request, urllib.error
try:
    with urllib.request.urlopen(sys.argv[1], timeout=5) as r:
        print(r.status, r.read().decode("utf-8", "replace"))
except urllib.error.HTTPError as e:
    print(e.code, "")
except Exception as e:
    print(0, repr(e))
PY
}
ws_status() {  # ORIGIN -> the HTTP status of a websocket upgrade of /ws sent with that Origin
    # Host 127.0.0.1:PORT: the request is cross-origin, as from a page of another host. (Tornado >= 6.6 lets a
    # same-origin upgrade, Origin equal to Host, through without asking Bokeh's allowlist.)
    python3 - "$PORT" "$1" <<'PY'
import base64, os, socket, sys
port, origin = int(sys.argv[1]), sys.argv[2]
key = base64.b64encode(os.urandom(16)).decode()
request = (f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
           f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\nOrigin: {origin}\r\n\r\n")
with socket.create_connection(("127.0.0.1", port), timeout=5) as s:
    s.sendall(request.encode())
    print(s.recv(4096).decode("latin-1").split("\r\n")[0].split(" ")[1])
PY
}
start() {  # NAME [podman run options...] -> runs it, waits for the page; prints the seconds it took
    local name=$1; shift
    pm rm -f "$name" >/dev/null 2>&1 || true
    # Without systemd podman cannot set the healthcheck's timer (it says so, then runs): checks run on demand only.
    pm run -d --ulimit host --network host --name "$name" "${override[@]}" "$@" "$IMAGE" "${cmd[@]}" \
        >/dev/null 2>"$errors" || { cat "$errors" >&2; return 1; }
    grep -q 'systemd connection' "$errors" && touch "$errors.no-timer"
    local ts; ts=$(date +%s)
    for _ in $(seq 1 240); do
        [[ $(pm inspect --format '{{.State.Running}}' "$name" 2>/dev/null) == true ]] \
            || { echo "image-test.sh: $name exited:" >&2; pm logs "$name" 2>&1 | tail -n 30 >&2; return 1; }
        [[ $(http_get "http://localhost:$PORT/liveness") == 200* ]] && { echo $(( $(date +%s) - ts )); return 0; }
        sleep 0.5
    done
    echo "image-test.sh: $name not serving after 120 s:" >&2; pm logs "$name" 2>&1 | tail -n 30 >&2; return 1
}

name=bench-image-test
containers+=("$name")
say "running $IMAGE as $name on port $PORT (default BENCH_ALLOWED_ORIGINS)"
started_at=$(date +%s)
ready=$(start "$name" "${default_env[@]}")
say "serving after ${ready} s"

page=$(http_get "http://localhost:$PORT/")
[[ $page == 200* && $page == *"Fluid-coupling test bench"* ]] && r=0 || r=1; result page $r "GET / -> ${page%% *}"

configured=$(pm image inspect --format '{{if .Config.Healthcheck}}{{.Config.Healthcheck.Test}}{{end}}' "$IMAGE" 2>/dev/null || true)
if [[ -z $configured ]]; then
    result healthcheck 1 "the image has no HEALTHCHECK"
elif hc=$(pm healthcheck run "$name" 2>&1); then
    result healthcheck 0 "podman healthcheck run: ${hc:-healthy}"
else
    result healthcheck 1 "podman healthcheck run: $hc"
fi

uid=$(pm exec "$name" id -u); user=$(pm top "$name" user args | awk '/python -m app/ {print $1; exit}')
[[ $uid != 0 && $user == bench ]] && r=0 || r=1; result non-root $r "exec id -u = $uid; podman top: app runs as ${user:-?}"

where=$(pm exec "$name" python -c "import app; print(app.asset('bench.svg'))" 2>&1 || true)
[[ $where == /opt/venv/lib/python3*/site-packages/app/assets/bench.svg ]] && r=0 || r=1; result assets $r "app.asset('bench.svg') = $where"

# The app simulated at start and served a page; a compile would have (re)written numba's index or data files.
# shellcheck disable=SC2016
cache=$(pm exec "$name" python -c '
import pathlib, sys
files = [p for p in pathlib.Path("/opt/venv").glob("lib/python3*/site-packages/model/__pycache__/*") if p.suffix in (".nbi", ".nbc")]
print(len(files), sum(p.stat().st_mtime >= float(sys.argv[1]) for p in files))' "$started_at")
read -r ncache nnew <<<"$cache"
loaded=$(pm exec -e NUMBA_DEBUG_CACHE=1 "$name" python -c "from model import simulate; simulate('runup', duration=0.1)" 2>&1 || true)
nsaved=$(grep -c 'data saved' <<<"$loaded" || true); nloaded=$(grep -c 'data loaded' <<<"$loaded" || true)
[[ $ncache -gt 0 && $nnew == 0 && $nsaved == 0 && $nloaded -gt 0 ]] && r=0 || r=1
result no-compile $r "$ncache cache files from the build, $nnew written since start; a new process loaded $nloaded, saved $nsaved"

allowed=$(ws_status "http://localhost:$PORT"); refused=$(ws_status "http://evil.example")
[[ $allowed == 101 && $refused == 403 ]] && r=0 || r=1
result ws-allowed $r "Origin http://localhost:$PORT -> $allowed, Origin http://evil.example -> $refused"

ts=$(date +%s.%N)
pm stop -t 10 "$name" >/dev/null 2>&1 || true
took=$(python3 -c "import sys,time; print(f'{time.time() - float(sys.argv[1]):.1f}')" "$ts")
code=$(pm inspect --format '{{.State.ExitCode}}' "$name" 2>/dev/null || echo '?')
python3 -c "import sys; sys.exit(float(sys.argv[1]) >= 9)" "$took" && [[ $code == 0 ]] && r=0 || r=1
result stop $r "podman stop took ${took} s (stop signal $(pm image inspect --format '{{.Config.StopSignal}}' "$IMAGE")), exit code $code"
pm rm -f "$name" >/dev/null 2>&1

say "running it again with -e BENCH_ALLOWED_ORIGINS=example.org"
ready2=$(start "$name" -e BENCH_ALLOWED_ORIGINS=example.org)
refused=$(ws_status "http://localhost:$PORT"); allowed=$(ws_status "http://example.org")
[[ $refused == 403 && $allowed == 101 ]] && r=0 || r=1
result ws-refused $r "Origin http://localhost:$PORT -> $refused, Origin http://example.org -> $allowed (serving after ${ready2} s)"
pm stop -t 10 "$name" >/dev/null 2>&1 || true

[[ -e $errors.no-timer ]] && say "note: no systemd here, so podman runs the HEALTHCHECK only on demand (podman healthcheck run), not every 30 s"
say "image $IMAGE: $(numfmt --to=si --suffix=B "$size"); build ${build_time} s; first start ${ready} s; elapsed $(( $(date +%s) - t0 )) s"
if ((failures)); then say "$failures check(s) FAILED"; exit 1; fi
say "all checks passed"
