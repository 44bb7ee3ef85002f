#!/usr/bin/env bash
# Serve the dashboard from several `python -m app` processes behind nginx, with one command:
#
#   deploy/serve.sh [--backends K] [--port PUBLIC_PORT] [--host PUBLIC_HOST] [--listen ADDR]
#                   [--first-backend-port P] [--run-dir DIR] [--balance cookie|ip|ip_hash]
#                   [--origin HOST[:PORT]]... [--timeout SECONDS] [-- EXTRA APP ARGS...]
#
# Starts K backends on 127.0.0.1:P, P+1, ... (logs in RUNDIR), waits for each /liveness, renders
# deploy/nginx.conf.template into RUNDIR/nginx.conf, starts nginx on LISTEN:PUBLIC_PORT, waits for
# http://PUBLIC_HOST:PUBLIC_PORT/liveness, prints the URL and stays in the foreground.  SIGINT,
# SIGTERM or any backend or nginx dying stops everything.  Arguments after `--` go to every backend
# (e.g. `-- --max-sessions 100`).  Environment: PYTHON (default python3), NGINX (default nginx).
set -euo pipefail

# A non-interactive shell starts background jobs (`deploy/serve.sh &`) with SIGINT ignored, and bash
# cannot trap a signal ignored on entry: run again with SIGINT restored, so `kill -INT` stops us too.
if [[ -z ${SERVE_SH_SIGNALS:-} && -r /proc/$$/status ]] \
        && (( 16#$(awk '/^SigIgn:/ {print $2}' /proc/$$/status) & 2 )); then
    export SERVE_SH_SIGNALS=restored
    exec "${PYTHON:-python3}" -c 'import os, signal, sys
for name in ("SIGINT", "SIGQUIT", "SIGPIPE", "SIGXFSZ"):
    signal.signal(getattr(signal, name), signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])' bash "${BASH_SOURCE[0]}" "$@"
fi

usage() { sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "$0"; }
die() { echo "serve.sh: error: $*" >&2; exit 2; }

BACKENDS=2
PUBLIC_PORT=8080
PUBLIC_HOST=localhost
LISTEN=0.0.0.0
FIRST_BACKEND_PORT=5101
RUN_DIR=
BALANCE=cookie
TIMEOUT=180
ORIGINS=()
APP_ARGS=()

while (($#)); do
    case $1 in
        --backends) BACKENDS=${2:?}; shift 2 ;;
        --port) PUBLIC_PORT=${2:?}; shift 2 ;;
        --host) PUBLIC_HOST=${2:?}; shift 2 ;;
        --listen) LISTEN=${2:?}; shift 2 ;;
        --first-backend-port) FIRST_BACKEND_PORT=${2:?}; shift 2 ;;
        --run-dir) RUN_DIR=${2:?}; shift 2 ;;
        --balance) BALANCE=${2:?}; shift 2 ;;
        --origin) ORIGINS+=("${2:?}"); shift 2 ;;
        --timeout) TIMEOUT=${2:?}; shift 2 ;;
        -h|--help) usage; exit 0 ;;
        --) shift; APP_ARGS=("$@"); break ;;
        *) usage >&2; die "unknown argument: $1" ;;
    esac
done

is_int() { [[ $1 =~ ^[0-9]+$ ]]; }
is_int "$BACKENDS" && ((BACKENDS >= 1)) || die "--backends must be a positive integer, not '$BACKENDS'"
is_int "$PUBLIC_PORT" && ((PUBLIC_PORT >= 1 && PUBLIC_PORT <= 65535)) || die "bad --port '$PUBLIC_PORT'"
is_int "$FIRST_BACKEND_PORT" && ((FIRST_BACKEND_PORT >= 1 && FIRST_BACKEND_PORT + BACKENDS - 1 <= 65535)) \
    || die "bad --first-backend-port '$FIRST_BACKEND_PORT'"
is_int "$TIMEOUT" || die "bad --timeout '$TIMEOUT'"
SET_COOKIE="# no balancing cookie: --balance $BALANCE"
case $BALANCE in
    cookie) BALANCE_DIRECTIVE='hash $bench_key consistent'; SET_COOKIE='add_header Set-Cookie $bench_set_cookie;' ;;
    ip) BALANCE_DIRECTIVE='hash $remote_addr consistent' ;;
    ip_hash) BALANCE_DIRECTIVE='ip_hash' ;;
    *) die "--balance must be cookie, ip or ip_hash, not '$BALANCE'" ;;
esac

DEPLOY_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO_DIR=$(dirname "$DEPLOY_DIR")
cd "$REPO_DIR"   # `python -m app` imports app/ and model/ from here

PYTHON=${PYTHON:-python3}
command -v "$PYTHON" >/dev/null || die "no Python interpreter '$PYTHON' (set PYTHON)"
if [[ -z ${NGINX:-} ]]; then
    NGINX=$(PATH=$PATH:/usr/sbin:/usr/local/sbin:/usr/local/nginx/sbin command -v nginx) \
        || die "nginx not found (apt-get install -y nginx, or set NGINX=/path/to/nginx)"
fi

if [[ -z $RUN_DIR ]]; then
    RUN_DIR=$(mktemp -d "${TMPDIR:-/tmp}/bench-deploy.XXXXXX")
else
    mkdir -p "$RUN_DIR"
    RUN_DIR=$(cd "$RUN_DIR" && pwd)
fi
mkdir -p "$RUN_DIR/tmp"
rm -f "$RUN_DIR/url"   # written once the deployment answers: something to wait for

# Bokeh compares the browser's Origin (scheme dropped, ":80" assumed when no port) with this list.
if ((PUBLIC_PORT == 80)); then ORIGINS=("$PUBLIC_HOST" "${ORIGINS[@]}"); else ORIGINS=("$PUBLIC_HOST:$PUBLIC_PORT" "${ORIGINS[@]}"); fi
ORIGIN_ARGS=()
for origin in "${ORIGINS[@]}"; do ORIGIN_ARGS+=(--allow-websocket-origin "$origin"); done

# ---------------------------------------------------------------------------------------------
PIDS=()          # every child we started; each leads its own process group when setsid exists
STOPPING=0

stop_all() {
    local status=$?
    ((STOPPING)) && return
    STOPPING=1
    trap '' INT TERM
    if ((${#PIDS[@]})); then
        echo "serve.sh: stopping nginx and ${BACKENDS} backend(s)" >&2
        local pid
        for pid in "${PIDS[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true; done
        local deadline=$((SECONDS + 15))
        for pid in "${PIDS[@]}"; do
            while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.2; done
            if kill -0 "$pid" 2>/dev/null; then
                kill -KILL -- "-$pid" 2>/dev/null || kill -KILL "$pid" 2>/dev/null || true
            fi
            # A forked worker (--num-procs) may outlive its group leader for a moment.
            kill -KILL -- "-$pid" 2>/dev/null || true
            wait "$pid" 2>/dev/null || true
        done
    fi
    rm -f "$RUN_DIR/serve.pid" "$RUN_DIR/url"
    return "$status"
}
trap 'stop_all' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# Start "$@" in the background in its own process group, so that stop_all can end the whole
# group (workers forked by --num-procs included) and a Ctrl-C reaches only this script.
start_child() {
    local log=$1; shift
    if command -v setsid >/dev/null; then
        setsid "$@" >"$log" 2>&1 </dev/null &
    else
        "$@" >"$log" 2>&1 </dev/null &
    fi
    PIDS+=("$!")
}

port_free() {  # port_free ADDRESS PORT
    "$PYTHON" - "$1" "$2" <<'EOF'
import socket, sys
s = socket.socket()
s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
try:
    s.bind((sys.argv[1], int(sys.argv[2])))
except OSError:
    sys.exit(1)
EOF
}

# wait_http URL PID LOG: poll URL until it answers 200, failing early if PID dies.
wait_http() {
    local url=$1 pid=$2 log=$3 deadline=$((SECONDS + TIMEOUT))
    until "$PYTHON" -c 'import sys, urllib.request
try:
    sys.exit(urllib.request.urlopen(sys.argv[1], timeout=2).status != 200)
except Exception:
    sys.exit(1)' "$url"; do
        if ! kill -0 "$pid" 2>/dev/null; then
            echo "serve.sh: error: the process for $url exited; last lines of $log:" >&2
            tail -n 20 "$log" >&2
            exit 1
        fi
        if ((SECONDS >= deadline)); then
            echo "serve.sh: error: $url did not answer within ${TIMEOUT}s; last lines of $log:" >&2
            tail -n 20 "$log" >&2
            exit 1
        fi
        sleep 0.5
    done
}

# ---------------------------------------------------------------------------------------------
# Each open page holds sockets in nginx and in its backend: take the open-file limit as high as allowed.
ulimit -n "$(ulimit -Hn)" 2>/dev/null || true
BACKEND_PORTS=()
for ((i = 0; i < BACKENDS; i++)); do BACKEND_PORTS+=($((FIRST_BACKEND_PORT + i))); done
for port in "${BACKEND_PORTS[@]}"; do port_free 127.0.0.1 "$port" || die "port 127.0.0.1:$port is in use"; done
port_free "$LISTEN" "$PUBLIC_PORT" || die "port $LISTEN:$PUBLIC_PORT is in use"
echo $$ >"$RUN_DIR/serve.pid"

for port in "${BACKEND_PORTS[@]}"; do
    start_child "$RUN_DIR/backend-$port.log" "$PYTHON" -m app --address 127.0.0.1 --port "$port" \
        "${ORIGIN_ARGS[@]}" "${APP_ARGS[@]}"
done
for i in "${!BACKEND_PORTS[@]}"; do
    port=${BACKEND_PORTS[$i]}
    wait_http "http://127.0.0.1:$port/liveness" "${PIDS[$i]}" "$RUN_DIR/backend-$port.log"
    echo "serve.sh: backend 127.0.0.1:$port is up (log $RUN_DIR/backend-$port.log)" >&2
done

# Render nginx.conf.  Workers run as the invoking user, except under root, where nginx would
# switch them to nobody: then they must be able to reach the temp paths in the run directory.
USER_DIRECTIVE="# no user directive: the workers run as the user who started nginx"
if ((EUID == 0)); then
    USER_DIRECTIVE="user nobody $(id -gn nobody 2>/dev/null || echo nogroup);"
    chmod 755 "$RUN_DIR"
fi
WORKER_CONNECTIONS=$(ulimit -n)
[[ $WORKER_CONNECTIONS == unlimited ]] && WORKER_CONNECTIONS=8192
((WORKER_CONNECTIONS > 8192)) && WORKER_CONNECTIONS=8192
((WORKER_CONNECTIONS < 512)) && WORKER_CONNECTIONS=512
SERVERS=
for port in "${BACKEND_PORTS[@]}"; do
    SERVERS+="        server 127.0.0.1:$port max_fails=3 fail_timeout=10s;"$'\n'
done
SERVERS=${SERVERS%$'\n'}
if [[ $LISTEN == *:* ]]; then LISTEN_DIRECTIVE="[$LISTEN]:$PUBLIC_PORT"; else LISTEN_DIRECTIVE="$LISTEN:$PUBLIC_PORT"; fi

shopt -u patsub_replacement 2>/dev/null || true   # bash 5.2: no '&' magic in ${var//x/y}
conf=$(<"$DEPLOY_DIR/nginx.conf.template")
conf=${conf//@USER_DIRECTIVE@/$USER_DIRECTIVE}
conf=${conf//@RUNDIR@/$RUN_DIR}
conf=${conf//@WORKER_CONNECTIONS@/$WORKER_CONNECTIONS}
conf=${conf//@BALANCE@/$BALANCE_DIRECTIVE}
conf=${conf//@SERVERS@/$SERVERS}
conf=${conf//@LISTEN@/$LISTEN_DIRECTIVE}
conf=${conf//@SET_COOKIE@/$SET_COOKIE}
[[ ! $conf =~ @[A-Z_]+@ ]] || die "unrendered placeholder left in nginx.conf"
printf '%s\n' "$conf" >"$RUN_DIR/nginx.conf"

NGINX_ARGS=(-p "$RUN_DIR" -c "$RUN_DIR/nginx.conf")
# nginx >= 1.19.5 takes -e: without it, nginx first tries its compiled-in error log (a warning only).
nginx_help=$("$NGINX" -h 2>&1 || true)
if [[ $nginx_help == *"-e filename"* ]]; then NGINX_ARGS+=(-e "$RUN_DIR/nginx-error.log"); fi
"$NGINX" -t -q "${NGINX_ARGS[@]}" || die "nginx rejected $RUN_DIR/nginx.conf"
start_child "$RUN_DIR/nginx-stderr.log" "$NGINX" "${NGINX_ARGS[@]}" -g 'daemon off;'
NGINX_PID=${PIDS[-1]}

URL="http://$PUBLIC_HOST:$PUBLIC_PORT/"
[[ $PUBLIC_PORT == 80 ]] && URL="http://$PUBLIC_HOST/"
wait_http "${URL}liveness" "$NGINX_PID" "$RUN_DIR/nginx-error.log"
echo "$URL" >"$RUN_DIR/url"
echo "serve.sh: serving $URL ($BACKENDS backends, balance=$BALANCE, run dir $RUN_DIR); stop with Ctrl-C or kill $$" >&2
echo "$URL"

# Stay up until a signal arrives or a child dies (then stop the others too).
set +e
wait -n
status=$?
set -e
((STOPPING)) || echo "serve.sh: error: a backend or nginx exited (status $status); see $RUN_DIR" >&2
exit 1
