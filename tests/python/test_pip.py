"""`pip install --no-build-isolation .` into a fresh virtual environment, offline, then import and
run the first query with it. A full Release build of the library: slow."""
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from conftest import SOURCE_DIR, WORK_DIR


def test_pip_install_and_import():
    venv = WORK_DIR / "venv"
    build = WORK_DIR / "pip-build"
    for folder in (venv, build):
        shutil.rmtree(folder, ignore_errors=True)
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)  # the build tree's package must not stand in for the installed one
    env["SYNVIS_BUILD_DIR"] = str(build)
    env["PIP_NO_INDEX"] = "1"  # offline: nothing may be downloaded
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    start = time.monotonic()
    done = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", str(SOURCE_DIR)],
                          env=env, capture_output=True, text=True)
    print(f"pip install took {time.monotonic() - start:.0f} s")
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-4000:]

    probe = subprocess.run([str(python), "-c", "import synvis, sys; print(synvis.__version__); print(synvis.__file__)"],
                           env=env, capture_output=True, text=True, cwd=str(WORK_DIR))
    assert probe.returncode == 0, probe.stderr
    version, location = probe.stdout.split()
    import synvis

    assert version == synvis.__version__
    assert str(venv) in location, location
    package = Path(location).parent
    assert (package / "py.typed").exists() and (package / "_synvis.pyi").exists()

    first = subprocess.run([str(python), str(SOURCE_DIR / "examples" / "python" / "first_query.py")],
                           env=env, capture_output=True, text=True, cwd=str(WORK_DIR))
    assert first.returncode == 0, first.stderr
    assert first.stdout == "figure: 661 of 1322 pixels visible (ok)\n"
