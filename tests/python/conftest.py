"""Fixtures of the Python module's tests: the command line to compare with, the docs scenes, and a
session on the EGL surfaceless context (the one the comparisons name on the command line too)."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import synvis

SOURCE_DIR = Path(os.environ.get("SYNVIS_TEST_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SYNVIS_TEST_CLI", "")
WORK_DIR = Path(os.environ.get("SYNVIS_TEST_WORK_DIR", SOURCE_DIR / "build-py" / "python-work"))
DOCS_SCENES = sorted((SOURCE_DIR / "docs" / "scenes").glob("*.json"))
CONTEXT = "egl"


@pytest.fixture(scope="session")
def source_dir() -> Path:
    return SOURCE_DIR


@pytest.fixture(scope="session")
def work_dir() -> Path:
    WORK_DIR.mkdir(parents=True, exist_ok=True)
    return WORK_DIR


@pytest.fixture(scope="session")
def cli() -> str:
    if not CLI or not os.access(CLI, os.X_OK):
        pytest.skip("the synvis command line is not given (SYNVIS_TEST_CLI)")
    return CLI


def run_cli(cli_path: str, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    return subprocess.run([cli_path, *args], capture_output=True, text=True, check=check)


def cli_json(cli_path: str, *args: str):
    done = run_cli(cli_path, *args)
    return json.loads(done.stdout)


def run_python(*args: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, **kwargs)


@pytest.fixture(scope="module")
def session():
    try:
        s = synvis.Session(context=CONTEXT)
    except synvis.UnavailableError as e:
        pytest.skip(f"no {CONTEXT} context here: {e}")
    yield s
    s.close()


def without_timing(document):
    """The JSON with timing_ms left out: the one part two runs never share."""
    if isinstance(document, dict):
        return {k: without_timing(v) for k, v in document.items() if k != "timing_ms"}
    if isinstance(document, list):
        return [without_timing(v) for v in document]
    return document
