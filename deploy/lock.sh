#!/usr/bin/env bash
# constraints.txt: the version of every package that pyproject.toml's dependencies and test extra bring on
# Python 3.11, the app's first and then the tests' own.  The Docker image installs the app with it and CI
# (.ci/run) installs and tests it.
#
#   deploy/lock.sh [PIP_OPTION...]   write constraints.txt anew from a fresh virtual environment, with the
#                                    newest versions pyproject.toml allows, or those PIP_OPTIONs allow, e.g.
#                                    deploy/lock.sh -c <(python3 -m pip freeze --exclude-editable)
#                                    to lock what python3 has
#   deploy/lock.sh --check           exit 1, naming them, unless $PYTHON has exactly constraints.txt's version
#                                    of each package the project needs, and constraints.txt names them all
#
# Environment: PYTHON (default python3, 3.11 to write).  Writing takes a minute or more (pip downloads what
# its cache lacks); checking, a second.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PYTHON=${PYTHON:-python3}

# The installed distributions that pyproject.toml asks for, recursively: "app" for the project's dependencies,
# "test" for those its test extra adds; one "name==version kind" line each.
needed() {
    "$1" - "$repo/pyproject.toml" <<'PYTHON'
import sys
import tomllib
from importlib.metadata import PackageNotFoundError, distribution

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

project = tomllib.load(open(sys.argv[1], "rb"))["project"]
found = {}
for kind, texts in (("app", project["dependencies"]), ("test", project["optional-dependencies"]["test"])):
    pending = [(Requirement(text), "pyproject.toml") for text in texts]
    while pending:
        requirement, by = pending.pop()
        name = canonicalize_name(requirement.name)
        if name in found or (requirement.marker and not requirement.marker.evaluate({"extra": ""})):
            continue
        try:
            dist = distribution(requirement.name)
        except PackageNotFoundError:
            sys.exit(f"lock.sh: {requirement.name}, required by {by}, is not installed")
        found[name] = (kind, dist)
        for text in dist.requires or []:
            needs = Requirement(text)
            extras = ["", *requirement.extras]
            if not needs.marker or any(needs.marker.evaluate({"extra": extra}) for extra in extras):
                needs.marker = None
                pending.append((needs, dist.metadata["Name"]))
for name, (kind, dist) in sorted(found.items(), key=lambda item: (item[1][0], item[0])):
    print(f"{dist.metadata['Name']}=={dist.version} {kind}")
PYTHON
}

if [[ ${1:-} == --check ]]; then
    "$PYTHON" - "$repo/constraints.txt" <(needed "$PYTHON") <<'PYTHON'
import sys

from packaging.utils import canonicalize_name


def pins(path):
    for line in open(path):
        fields = line.split("#")[0].split()
        if fields:
            name, version = fields[0].split("==")
            yield canonicalize_name(name), version


locked = dict(pins(sys.argv[1]))
installed = dict(pins(sys.argv[2]))
wrong = [f"{name} {version} (constraints.txt: {locked.get(name, 'none')})" for name, version in installed.items()
         if locked.get(name) != version]
if wrong:
    sys.exit("lock.sh --check: installed, not as locked: " + ", ".join(wrong) + "; install with"
             " `pip install -c constraints.txt -e '.[test]'`, or run deploy/lock.sh")
print(f"lock.sh --check: the {len(installed)} packages the project needs are installed as constraints.txt locks them")
PYTHON
    exit
fi

"$PYTHON" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11) and "lock.sh: PYTHON must be Python 3.11")'
venv=$(mktemp -d)
trap 'rm -rf "$venv"' EXIT
"$PYTHON" -m venv "$venv"
# The requirements only: installing the project would build it inside the work tree (build/).
"$venv/bin/python" - "$repo/pyproject.toml" >"$venv/requirements.txt" <<'PYTHON'
import sys
import tomllib

project = tomllib.load(open(sys.argv[1], "rb"))["project"]
print("\n".join(project["dependencies"] + project["optional-dependencies"]["test"]))
PYTHON
"$venv/bin/python" -m pip install -q "$@" -r "$venv/requirements.txt"
{
    echo "# Written by deploy/lock.sh from pyproject.toml on Python $("$venv/bin/python" -c 'import platform; print(platform.python_version())') ($(date -u +%F)); do not edit."
    echo "# The Docker image installs the app with these (pip install -c constraints.txt .), .ci/run the tests."
    echo "# The app's:"
    needed "$venv/bin/python" | awk '$2 == "app" {print $1}'
    echo "# The tests':"
    needed "$venv/bin/python" | awk '$2 == "test" {print $1}'
} >"$repo/constraints.txt"
echo "lock.sh: wrote $repo/constraints.txt"
