"""Shared fixtures: the `tt` command the package is compared with.

The command is the newer of the workspace's `target/debug/tt` (built by
`cargo test`) and `target/release/tt`, or the one `TT_BIN` names; if none is there it is
built with `cargo build -p tt`.
"""

import os
import pathlib
import subprocess

import pytest

WORKSPACE = pathlib.Path(__file__).resolve().parents[2]


def _find_cli() -> pathlib.Path:
    named = os.environ.get("TT_BIN")
    if named:
        return pathlib.Path(named)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", WORKSPACE / "target"))
    built = [target / profile / "tt" for profile in ("debug", "release")]
    built = [path for path in built if path.exists()]
    if built:
        # the newest build, so that a stale one is not compared
        return max(built, key=lambda path: path.stat().st_mtime)
    subprocess.run(["cargo", "build", "-p", "tt"], cwd=WORKSPACE, check=True)
    return target / "debug" / "tt"


@pytest.fixture(scope="session")
def cli() -> pathlib.Path:
    """The path of the `tt` command."""
    return _find_cli()


@pytest.fixture(scope="session")
def workspace() -> pathlib.Path:
    """The workspace's top folder (for examples/bodies)."""
    return WORKSPACE
