# The dashboard and simulator; Python 3.11 as in pyproject.toml and CI.
FROM python:3.11-slim
WORKDIR /bench
COPY pyproject.toml README.md ./
COPY model ./model
COPY app ./app
COPY assets ./assets
RUN python -m pip install --no-cache-dir -e . \
    && python -c "from model import simulate; simulate('runup', duration=0.1)"
EXPOSE 5006
CMD ["python", "-m", "app", "--address", "0.0.0.0", "--port", "5006", "--allow-websocket-origin", "localhost:5006"]
