# The bench simulator; Python 3.11 as in pyproject.toml and CI.
FROM python:3.11-slim
WORKDIR /bench
COPY pyproject.toml README.md ./
COPY model ./model
RUN python -m pip install --no-cache-dir . \
    && python -c "from model import simulate; simulate('runup', duration=0.1)"
CMD ["python", "-m", "model", "run", "--mode", "braking", "--out", "/tmp/braking.csv"]
