"""Shared fixtures: the ``brdfx`` command-line binary the Python results are compared with."""

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]


def _find_cli() -> pathlib.Path:
    """``$BRDFX_CLI``, else the workspace's debug or release build of ``brdfx``."""
    if "BRDFX_CLI" in os.environ:
        return pathlib.Path(os.environ["BRDFX_CLI"])
    for profile in ("debug", "release"):
        candidate = REPO / "target" / profile / "brdfx"
        if candidate.is_file():
            return candidate
    raise RuntimeError(
        "no brdfx binary: build it (cargo build -p brdfx-cli) or set BRDFX_CLI"
    )


class Cli:
    """Runs the ``brdfx`` binary."""

    def __init__(self, path: pathlib.Path):
        self.path = path

    def run(self, *args: str) -> subprocess.CompletedProcess:
        """Runs ``brdfx ARGS…`` and returns the finished process (output as text)."""
        return subprocess.run(
            [str(self.path), *args], capture_output=True, text=True, timeout=300
        )

    def eval_json(self, model: str, sets: list, light: str, view: str) -> dict:
        """``brdfx eval MODEL --set … --light … --view … --json`` as a dict; raises on failure."""
        args = ["eval", model, "--light", light, "--view", view, "--json"]
        for s in sets:
            args += ["--set", s]
        done = self.run(*args)
        if done.returncode != 0:
            raise CliError(done.stderr.strip())
        return json.loads(done.stdout)


class CliError(Exception):
    """The CLI failed; the message is its stderr line."""


@pytest.fixture(scope="session")
def cli() -> Cli:
    """The ``brdfx`` command line (found once per session)."""
    path = _find_cli()
    assert path.is_file(), f"BRDFX_CLI={path} is not a file"
    return Cli(path)


def small_sphere(tmp_path: pathlib.Path, width: int, height: int) -> pathlib.Path:
    """``examples/sphere.toml`` at ``width × height`` pixels, written into ``tmp_path``."""
    text = (REPO / "examples" / "sphere.toml").read_text()
    text = text.replace("width = 512", f"width = {width}")
    text = text.replace("height = 512", f"height = {height}")
    path = tmp_path / "sphere.toml"
    path.write_text(text)
    return path
