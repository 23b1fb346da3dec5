#!/usr/bin/env bash
# `make interop`: the published results read by pyarrow, pandas and DuckDB,
# and re-analysed independently (tests/interop/check.py). Installs its
# readers into target/interop-venv from PyPI. Where Python 3 with venv or
# PyPI is missing it says so and exits 0, unless INTEROP_REQUIRED=1; a
# disagreement in the check always fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
venv=target/interop-venv
skip() {
    echo "interop: skipped: $1" >&2
    if [ "${INTEROP_REQUIRED:-0}" = 1 ]; then exit 1; fi
    exit 0
}
command -v python3 >/dev/null || skip "no python3 (install it, e.g. apt-get install python3-venv)"
if [ ! -x "$venv/bin/python" ] || ! cmp -s tests/interop/requirements.txt "$venv/requirements.txt"; then
    rm -rf "$venv"
    python3 -m venv "$venv" 2>/dev/null || skip "python3 has no venv module (apt-get install python3-venv)"
    "$venv/bin/pip" install -q --disable-pip-version-check -r tests/interop/requirements.txt \
        || { rm -rf "$venv"; skip "could not install tests/interop/requirements.txt from PyPI"; }
    cp tests/interop/requirements.txt "$venv/requirements.txt"
fi
exec "$venv/bin/python" tests/interop/check.py results
