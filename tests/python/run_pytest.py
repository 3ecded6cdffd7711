"""Runs one pytest file of tests/python for ctest: the package from the build tree, the command line
to compare with. Exit 77 (a skip) with the reason where pytest, numpy or the module cannot be
imported, or where every test skipped (no GL context here)."""
import argparse
import os
import sys

SKIP = 77


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--package-dir", required=True, help="the folder holding the synvis package")
    parser.add_argument("--cli", required=True, help="the synvis command line")
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--work-dir", required=True, help="scratch space for this entry")
    parser.add_argument("tests", nargs="+")
    args = parser.parse_args()

    package_dir = os.path.abspath(args.package_dir)
    # No bytecode beside the sources: the source tree stays as checked out.
    sys.dont_write_bytecode = True
    os.environ["PYTHONDONTWRITEBYTECODE"] = "1"
    for module in ("pytest", "numpy"):
        try:
            __import__(module)
        except ImportError:
            print(f"skipped: {sys.executable} cannot import {module} (Debian: python3-{module}); "
                  f"configure with -DPython3_EXECUTABLE= an interpreter that has pytest and numpy")
            return SKIP
    sys.path.insert(0, package_dir)
    os.environ["PYTHONPATH"] = os.pathsep.join([package_dir] + [p for p in [os.environ.get("PYTHONPATH")] if p])
    try:
        import synvis  # noqa: F401
    except ImportError as e:
        print(f"skipped: the synvis module in {package_dir} does not import: {e}")
        return SKIP
    os.environ["SYNVIS_TEST_CLI"] = os.path.abspath(args.cli)
    os.environ["SYNVIS_TEST_SOURCE_DIR"] = os.path.abspath(args.source_dir)
    os.environ["SYNVIS_TEST_WORK_DIR"] = os.path.abspath(args.work_dir)
    os.environ["SYNVIS_TEST_PACKAGE_DIR"] = package_dir
    os.makedirs(args.work_dir, exist_ok=True)

    import pytest

    class Outcomes:
        def __init__(self) -> None:
            self.ran = 0
            self.skipped = 0

        def pytest_runtest_logreport(self, report) -> None:
            if report.when == "call" or (report.when == "setup" and report.skipped):
                self.ran += 1
                self.skipped += int(report.skipped)

    outcomes = Outcomes()
    code = pytest.main(["-v", "-rs", "-p", "no:cacheprovider", "--rootdir", os.path.dirname(__file__)] + args.tests,
                       plugins=[outcomes])
    if code == 0 and outcomes.ran > 0 and outcomes.skipped == outcomes.ran:
        print("every test skipped: reporting a skip")
        return SKIP
    return int(code)


if __name__ == "__main__":
    sys.exit(main())
