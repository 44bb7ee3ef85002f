"""The bench page's browser code (app/bench/js) passes its own checks: each npm script of package.json, run as
CI would run it, and its message types equal what ``protocol.typescript()`` writes."""

import shutil
import subprocess
from pathlib import Path

import pytest

from app.bench import protocol

ROOT = Path(__file__).resolve().parents[1]
WRITE_TYPES = (
    "python3 -c 'from app.bench.protocol import typescript as t; print(t(), end=\"\")' > app/bench/js/messages.d.ts"
)


@pytest.mark.parametrize("script", ["lint", "types", "test", "check-bundle"])
def test_npm_script_passes(script):
    if not (ROOT / "node_modules").is_dir():
        pytest.fail("node_modules is missing: run `npm ci` in the repository root")
    npm = shutil.which("npm")
    if npm is None:
        pytest.fail("npm is not on the PATH: install Node 20, then run `npm ci`")
    done = subprocess.run([npm, "run", script], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"npm run {script} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}"


def test_message_types_equal_the_protocol():
    written = (ROOT / "app" / "bench" / "js" / "messages.d.ts").read_text()
    assert written == protocol.typescript(), f"messages.d.ts is not what protocol.py writes: run `{WRITE_TYPES}`"
