# fcgrasp developer commands. `make help` lists them.
PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python

.PHONY: help venv develop test test-rust test-python fuzz bench lint clean wheel test-wheel docs

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/'

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install --quiet --upgrade pip
	$(VPY) -m pip install --quiet "maturin>=1.9,<2" numpy scipy hypothesis pytest shapely mypy matplotlib "distributed>=2024.1" "pyarrow>=14" pandas "ruff==0.17.5" scikit-image "svgelements>=1.9" "ezdxf>=1.1" nbclient nbformat ipykernel mkdocs-material mkdocstrings-python playwright
	touch $@

venv: $(VENV)/.installed  ## create .venv with the build and test tools

develop: venv  ## build the extension (release) into .venv
	$(VENV)/bin/maturin develop --release --quiet

test-rust:  ## Rust unit tests and doctests of the core
	cargo test -p fcgrasp --all-features

test-python: develop  ## pytest, the package doctests and the stub check
	$(VPY) -m pytest -q
	$(VPY) -m pytest -q --doctest-modules python/fcgrasp
	$(VPY) -m mypy.stubtest fcgrasp._core

# The release wheel links against glibc 2.17 through zig (pip's ziglang), so its tag is
# manylinux_2_17 (manylinux2014): it installs on any x86-64 Linux with glibc >= 2.17.
# zig comes from PyPI's ziglang, installed here only: CI never builds this wheel.
wheel: venv  ## the release wheel (abi3, Python >= 3.9, manylinux_2_17) and the sdist, into dist/
	$(VPY) -m pip install --quiet ziglang
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" $(VENV)/bin/maturin build --release --zig --compatibility manylinux_2_17 --out dist
	$(VENV)/bin/maturin sdist --out dist

# CI's check of the package as installed: a wheel made from `make develop`'s release build
# (no second compile; linked by the host, so tagged manylinux_2_35 on Debian 12), installed
# in a fresh venv and tested from a temporary folder, with no source tree on sys.path.
WHEEL_CI   := target/wheel-ci
WHEEL_VENV := target/wheel-venv
WHEEL_TESTS := test_bad_input.py test_cli.py test_record.py test_io.py test_analysis.py test_plot.py test_svg.py test_explore.py
test-wheel: develop  ## build a wheel and sdist, install the wheel in a fresh venv, run the API, CLI, doctest and stub tests there
	rm -rf $(WHEEL_CI) $(WHEEL_VENV)
	$(VENV)/bin/maturin build --release --quiet --out $(WHEEL_CI)
	$(VENV)/bin/maturin sdist --out $(WHEEL_CI)
	$(VPY) tests/check_wheel.py $(WHEEL_CI)/*.whl $(WHEEL_CI)/*.tar.gz
	$(PYTHON) -m venv $(WHEEL_VENV)
	$(WHEEL_VENV)/bin/python -m pip install --quiet "$$(ls $(WHEEL_CI)/*.whl)[test]" mypy playwright
	set -e; dir=$$(mktemp -d); trap 'rm -rf "$$dir"' EXIT; \
	cp -r tests pyproject.toml "$$dir"; cd "$$dir"; \
	$(CURDIR)/$(WHEEL_VENV)/bin/python -c "import fcgrasp, sys; f = fcgrasp.__file__; print('testing', f); sys.exit('site-packages' not in f)"; \
	$(CURDIR)/$(WHEEL_VENV)/bin/fcgrasp solve square --seed 1 > /dev/null; \
	$(CURDIR)/$(WHEEL_VENV)/bin/python -m pytest -q -p no:cacheprovider $(addprefix tests/,$(WHEEL_TESTS)); \
	$(CURDIR)/$(WHEEL_VENV)/bin/python -m pytest -q -p no:cacheprovider --doctest-modules --pyargs fcgrasp; \
	$(CURDIR)/$(WHEEL_VENV)/bin/python -m mypy.stubtest fcgrasp._core

docs: develop  ## the documentation site (mkdocs-material + mkdocstrings) into site/; any warning fails
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --quiet

test: lint test-rust test-python test-wheel docs  ## every test, with clippy, rustfmt and ruff (what CI runs)

fuzz: develop  ## longer fuzzing: 100k proptest cases, 5000 Hypothesis examples per test
	PROPTEST_CASES=100000 cargo test --release -p fcgrasp --test fuzz
	$(VPY) -m pytest -q tests/test_fuzz.py --hypothesis-profile=fuzz

bench: develop  ## criterion benches and the Python comparison
	cargo bench -p fcgrasp
	$(VPY) benches/compare_scipy.py

lint: venv  ## clippy, rustfmt and ruff
	cargo clippy -p fcgrasp -p fcgrasp-py --all-targets --all-features -- -D warnings
	cargo fmt --all --check
	$(VENV)/bin/ruff check python tests benches

clean:
	rm -rf $(VENV) target site dist
