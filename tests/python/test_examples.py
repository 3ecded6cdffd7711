"""examples/python and the README's first python block: the first query prints the C++ example's line; the World loop and the
plot run."""
import pytest

from conftest import SOURCE_DIR, run_python

EXAMPLES = SOURCE_DIR / "examples" / "python"


def test_first_query_prints_the_cpp_examples_line(session):
    done = run_python(str(EXAMPLES / "first_query.py"))
    assert done.returncode == 0, done.stderr
    assert done.stdout == "figure: 661 of 1322 pixels visible (ok)\n"
    assert "synvis: " in done.stderr  # the log's info line, as the C++ example prints it


def test_the_readmes_python_block_prints_the_cpp_examples_line(session, tmp_path):
    readme = (SOURCE_DIR / "README.md").read_text(encoding="utf-8")
    start = readme.index("```python\n") + len("```python\n")
    block = readme[start:readme.index("```", start)]
    script = tmp_path / "readme_block.py"
    script.write_text(block, encoding="utf-8")
    done = run_python(str(script))
    assert done.returncode == 0, done.stderr
    assert done.stdout == "figure: 661 of 1322 pixels visible (ok)\n"


def test_first_query_matches_the_cpp_binary(session, cli):
    import os

    cpp = os.path.join(os.path.dirname(cli), "synvis_first_query")
    if not os.access(cpp, os.X_OK):
        pytest.skip("synvis_first_query is not built beside the command line")
    import subprocess

    want = subprocess.run([cpp], capture_output=True, text=True, check=True).stdout
    assert run_python(str(EXAMPLES / "first_query.py")).stdout == want


def test_world_loop(session):
    done = run_python(str(EXAMPLES / "world_loop.py"), "--ticks", "5", "--context", "egl")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert len(lines) == 5 and all("eye sees figure" in line for line in lines)
    assert len({line.split("figure:")[1] for line in lines}) > 1  # the counts change as it walks


def test_plot_path(session, work_dir):
    out = work_dir / "visible_fraction.png"
    if out.exists():
        out.unlink()
    done = run_python(str(EXAMPLES / "plot_path.py"), str(out), "--steps", "11", "--context", "egl")
    assert done.returncode == 0, done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "11 points" in done.stdout
