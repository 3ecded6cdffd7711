"""`pip install .`: the Python module synvis, built by this project's CMake (python/CMakeLists.txt).

    python3 -m venv --system-site-packages .venv
    .venv/bin/pip install --no-build-isolation .

The extension is CMake's target _synvis (the library is linked into it statically); the package's
Python files are python/synvis/. Nothing is downloaded: CMake, a C++17 compiler, pybind11-dev and
the library's own dependencies come from the system (scripts/install_deps.sh), numpy from the
environment. docs/guide/python.md says more.

Environment:
  SYNVIS_CMAKE_ARGS       extra CMake arguments, split like a shell line ("-DSYNVIS_WITH_EMBREE=OFF"
                          where there is no libembree-dev)
  SYNVIS_BUILD_DIR        the build folder, setuptools' and CMake's (in cmake/) (default: build-pip/ in the source tree)
  CMAKE_BUILD_PARALLEL_LEVEL  compile jobs (default: the number of CPUs)
"""

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
# setuptools' own build folder would be build/, which is where a developer's CMake build lives.
BUILD_BASE = Path(os.environ.get("SYNVIS_BUILD_DIR", ROOT / "build-pip"))


def project_version() -> str:
    """The library's version: project(synvis VERSION x.y.z) in CMakeLists.txt."""
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    found = re.search(r"project\(\s*synvis\s+VERSION\s+([0-9][0-9.]*)", text)
    if not found:
        raise RuntimeError("CMakeLists.txt: no project(synvis VERSION ...) to take the version from")
    return found.group(1)


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Configures the project with only the library and the module, builds _synvis, copies it in."""

    def build_extension(self, ext: Extension) -> None:
        cmake = shutil.which("cmake")
        if cmake is None:
            raise RuntimeError("synvis: cmake not found (Debian: apt-get install cmake); it builds the module")
        build_dir = BUILD_BASE / "cmake"
        build_dir.mkdir(parents=True, exist_ok=True)
        configure = [
            cmake,
            "-S", str(ROOT),
            "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DSYNVIS_BUILD_PYTHON=ON",
            "-DSYNVIS_PYTHON_REQUIRED=ON",
            f"-DPython3_EXECUTABLE={sys.executable}",
            "-DSYNVIS_BUILD_TESTS=OFF",
            "-DSYNVIS_BUILD_CLI=OFF",
            "-DSYNVIS_BUILD_EXAMPLES=OFF",
            "-DSYNVIS_BUILD_DEMO=OFF",
            "-DSYNVIS_BUILD_FUZZERS=OFF",
            "-DSYNVIS_INSTALL=OFF",
        ]
        configure += shlex.split(os.environ.get("SYNVIS_CMAKE_ARGS", ""))
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        build = [cmake, "--build", str(build_dir), "--target", "_synvis", "--parallel", jobs]
        for command in (configure, build):
            print(" ".join(shlex.quote(c) for c in command), flush=True)
            subprocess.run(command, check=True)

        built = sorted((build_dir / "python" / "synvis").glob("_synvis*.so")) + sorted(
            (build_dir / "python" / "synvis").glob("_synvis*.pyd")
        )
        if not built:
            raise RuntimeError(f"synvis: CMake built no _synvis module in {build_dir / 'python' / 'synvis'}")
        destination = Path(self.get_ext_fullpath(ext.name))
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], destination)


BUILD_BASE.mkdir(parents=True, exist_ok=True)

setup(
    name="synvis",
    version=project_version(),
    description="Synthetic vision: which targets an observer sees, from rendered images",
    long_description=(ROOT / "docs" / "guide" / "python.md").read_text(encoding="utf-8"),
    long_description_content_type="text/markdown",
    license="See the repository",
    python_requires=">=3.8",
    install_requires=["numpy"],
    package_dir={"": "python"},
    packages=["synvis"],
    package_data={"synvis": ["py.typed", "*.pyi"]},
    ext_modules=[CMakeExtension("synvis._synvis")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
    options={
        "build": {"build_base": str(BUILD_BASE)},
        "egg_info": {"egg_base": str(BUILD_BASE)},
    },
)
