"""examples/python/dask_batch.py over a local Dask cluster writes what `synvis batch --no-timing` writes."""
import pytest

from conftest import CONTEXT, SOURCE_DIR, run_cli, run_python

pytest.importorskip("distributed", reason="Dask's distributed is not installed (Debian: python3-distributed)")

SCENES = SOURCE_DIR / "docs" / "scenes"
DASK_BATCH = SOURCE_DIR / "examples" / "python" / "dask_batch.py"


@pytest.mark.parametrize("extra", [[], ["--algorithm", "false-color", "--seed", "7", "--dt", "0.25"]],
                         ids=["defaults", "false-color-seed-dt"])
def test_dask_batch_equals_synvis_batch(session, cli, work_dir, extra):
    scene = SCENES / "patrol.json"
    frames = SCENES / "patrol-frames.jsonl"
    want = run_cli(cli, "batch", str(scene), "--frames", str(frames), "--no-timing", "--context", CONTEXT, *extra).stdout
    assert want.count("\n") == 4 * 3  # four steps, three observers
    out = work_dir / f"dask-{len(extra)}.jsonl"
    done = run_python(str(DASK_BATCH), str(scene), str(frames), str(out), "--workers", "2", "--context", CONTEXT,
                      *extra, timeout=240)
    assert done.returncode == 0, done.stderr
    assert out.read_text() == want


def test_more_shards_than_workers(session, cli, work_dir):
    scene = SCENES / "patrol.json"
    frames = SCENES / "patrol-frames.jsonl"
    want = run_cli(cli, "batch", str(scene), "--frames", str(frames), "--no-timing", "--context", CONTEXT).stdout
    out = work_dir / "dask-shards.jsonl"
    done = run_python(str(DASK_BATCH), str(scene), str(frames), str(out), "--workers", "2", "--shards", "3",
                      "--context", CONTEXT, timeout=240)
    assert done.returncode == 0, done.stderr
    assert out.read_text() == want


def test_a_bad_line_stops_where_the_command_line_stops(session, cli, work_dir):
    scene = SCENES / "patrol.json"
    good = (SCENES / "patrol-frames.jsonl").read_text().splitlines()
    frames = work_dir / "bad-frames.jsonl"
    frames.write_text("\n".join(good[:2] + ['{"entities": {"nobody": {"visible": false}}}'] + good[2:]) + "\n")
    want = run_cli(cli, "batch", str(scene), "--frames", str(frames), "--no-timing", "--context", CONTEXT, check=False)
    assert want.returncode == 2
    out = work_dir / "dask-bad.jsonl"
    done = run_python(str(DASK_BATCH), str(scene), str(frames), str(out), "--context", CONTEXT, timeout=240)
    assert done.returncode == 2
    assert out.read_text() == want.stdout
    cli_message = [line for line in want.stderr.splitlines() if "nobody" in line][0]
    assert cli_message in done.stderr.splitlines()


def test_a_running_scheduler(session, cli, work_dir):
    """--scheduler: the script connects to a scheduler and its workers started apart from it, as on a cluster."""
    import json
    import subprocess
    import sys
    import time

    scene = SCENES / "patrol.json"
    frames = SCENES / "patrol-frames.jsonl"
    scheduler_file = work_dir / "scheduler.json"
    if scheduler_file.exists():
        scheduler_file.unlink()
    started = []
    try:
        started.append(subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
             "--no-dashboard", "--scheduler-file", str(scheduler_file)],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert scheduler_file.exists(), "the scheduler did not start"
        time.sleep(0.5)  # written whole
        address = json.loads(scheduler_file.read_text())["address"]
        started.append(subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nworkers", "2", "--nthreads", "1",
             "--no-dashboard"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from distributed import Client

        with Client(address, timeout=60) as client:
            client.wait_for_workers(2, timeout=60)
        want = run_cli(cli, "batch", str(scene), "--frames", str(frames), "--no-timing", "--context", CONTEXT).stdout
        out = work_dir / "dask-scheduler.jsonl"
        done = run_python(str(DASK_BATCH), str(scene), str(frames), str(out), "--scheduler", address,
                          "--context", CONTEXT, timeout=240)
        assert done.returncode == 0, done.stderr
        assert out.read_text() == want
    finally:
        for process in reversed(started):
            process.terminate()
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                process.kill()
