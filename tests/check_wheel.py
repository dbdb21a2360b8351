"""Check a built wheel and sdist against the source tree: every file of the Python package (stubs, py.typed, data) is in the wheel, with the extension module and the `fcgrasp` command; the sdist holds what a build from source needs.

Run by `make test-wheel` (not collected by pytest): ``python tests/check_wheel.py WHEEL [SDIST]``.
"""

from __future__ import annotations

import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def package_files() -> set[str]:
    """The tracked files of python/fcgrasp, as paths inside the wheel."""
    out = subprocess.run(["git", "ls-files", "python/fcgrasp"], cwd=ROOT, check=True, capture_output=True, text=True)
    return {line.removeprefix("python/") for line in out.stdout.split()}


def check_wheel(wheel: Path) -> list[str]:
    names = set(zipfile.ZipFile(wheel).namelist())
    problems = [f"{wheel.name} lacks {name}" for name in sorted(package_files() - names)]
    if not any(n.startswith("fcgrasp/_core") and n.endswith((".so", ".pyd")) for n in names):
        problems.append(f"{wheel.name} lacks the extension module fcgrasp/_core")
    entry_points = [n for n in names if n.endswith(".dist-info/entry_points.txt")]
    declared = zipfile.ZipFile(wheel).read(entry_points[0]).decode().replace(" ", "") if entry_points else ""
    if "fcgrasp=fcgrasp.cli:main" not in declared:
        problems.append(f"{wheel.name} does not declare the `fcgrasp` command")
    return problems


def check_sdist(sdist: Path) -> list[str]:
    with tarfile.open(sdist) as tar:
        names = {name.split("/", 1)[1] for name in tar.getnames() if "/" in name}
    needed = {"pyproject.toml", "Cargo.toml", "Cargo.lock", "README.md", "crates/fcgrasp/Cargo.toml",
              "crates/fcgrasp-py/Cargo.toml", "crates/fcgrasp/src/lib.rs", "crates/fcgrasp-py/src/lib.rs"}
    needed |= {f"python/{name}" for name in package_files()}
    return [f"{sdist.name} lacks {name}" for name in sorted(needed - names)]


def main(argv: list[str]) -> int:
    problems = check_wheel(Path(argv[0]))
    if len(argv) > 1:
        problems += check_sdist(Path(argv[1]))
    for problem in problems:
        print(f"check_wheel: {problem}", file=sys.stderr)
    if not problems:
        print(f"check_wheel: {', '.join(Path(a).name for a in argv)}: every package file present")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
