# The dashboard and simulator; Python 3.11 as in pyproject.toml and CI.
#   docker build -t bench .            docker run -p 5006:5006 bench
#   docker run -e BENCH_ALLOWED_ORIGINS=bench.example.org:5006 ...   (the hosts whose pages may open the websocket)
# BASE may be any Debian-like image with python3 (3.11) and its venv module; deploy/image-test.sh passes one
# made with debootstrap, where no registry is reachable.
ARG BASE=python:3.11-slim
FROM ${BASE}

# Package-index settings for the build only; empty (the default) leaves pip's own, i.e. PyPI.
ARG PIP_INDEX_URL=
ARG PIP_EXTRA_INDEX_URL=
ARG PIP_TRUSTED_HOST=
ARG PIP_CERT=

ENV VIRTUAL_ENV=/opt/venv \
    PATH=/opt/venv/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    BENCH_ALLOWED_ORIGINS=localhost:5006

RUN useradd --create-home --uid 1000 --user-group --shell /bin/sh bench \
    && install -d -o bench -g bench /opt/venv /opt/src

# Everything from here on, the install and the numba warm-up included, runs as the user that runs the app:
# numba caches its compiled kernels beside the installed sources (cache=True), in site-packages owned by bench.
USER bench
WORKDIR /home/bench
RUN python3 -m venv /opt/venv
COPY --chown=bench:bench pyproject.toml README.md constraints.txt /opt/src/
COPY --chown=bench:bench model /opt/src/model
COPY --chown=bench:bench app /opt/src/app
COPY --chown=bench:bench assets /opt/src/assets
# Not editable: the assets ship as package data (app.assets); the sources are removed so only site-packages
# is imported.  constraints.txt pins every package to the versions CI tests (deploy/lock.sh writes it).
RUN python -m pip install --no-cache-dir --disable-pip-version-check -c /opt/src/constraints.txt /opt/src \
    && rm -rf /opt/src/* \
    && python -c "from model import simulate; simulate('runup', duration=0.1)" \
    && python -c "import app; print('assets:', app.asset('bench.svg').parent)"

EXPOSE 5006
HEALTHCHECK --interval=30s --timeout=5s --start-period=60s \
    CMD python -c "import urllib.request,sys; sys.exit(0 if urllib.request.urlopen('http://localhost:5006/liveness', timeout=4).status == 200 else 1)"
# The app is PID 1, which ignores SIGTERM without a handler; on SIGINT Python stops it at once (exit 0).
STOPSIGNAL SIGINT
# The websocket origins come from BENCH_ALLOWED_ORIGINS (no --allow-websocket-origin here).
CMD ["python", "-m", "app", "--address", "0.0.0.0", "--port", "5006"]
