"""Shared fixtures: the `resultant-cli` binary (the reference the bindings must agree with)."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _find_cli():
    cands = []
    if os.environ.get("RESULTANT_CLI"):
        cands.append(Path(os.environ["RESULTANT_CLI"]))
    if os.environ.get("CARGO_TARGET_DIR"):
        cands.append(Path(os.environ["CARGO_TARGET_DIR"]) / "release" / "resultant-cli")
    cands.append(REPO / "target" / "release" / "resultant-cli")
    which = shutil.which("resultant-cli")
    if which:
        cands.append(Path(which))
    for c in cands:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    return None


@pytest.fixture(scope="session")
def cli():
    """A function running `resultant-cli ARGS...` and returning (exit code, stdout, stderr).

    The binary: $RESULTANT_CLI, else $CARGO_TARGET_DIR/release or target/release (built by
    `cargo test --release` / `cargo build --release`). In CI (CI set) its absence fails."""
    path = _find_cli()
    if path is None:
        msg = "resultant-cli not found: run `cargo build --release` or set RESULTANT_CLI"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)

    def run(*args, stdin=None):
        p = subprocess.run([str(path), *map(str, args)], input=stdin, capture_output=True, text=True, timeout=600)
        return p.returncode, p.stdout, p.stderr

    run.path = path
    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    def run(*args, stdin=None):
        code, out, err = cli(*args, stdin=stdin)
        assert code == 0, err
        return json.loads(out)

    return run
