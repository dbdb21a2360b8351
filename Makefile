# fcgrasp developer commands. `make help` lists them.
PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python

.PHONY: help venv develop test test-rust test-python fuzz bench lint clean

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/'

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install --quiet --upgrade pip
	$(VPY) -m pip install --quiet "maturin>=1.9,<2" numpy scipy hypothesis pytest shapely mypy matplotlib "distributed>=2024.1" "pyarrow>=14" pandas "ruff==0.17.5" scikit-image "svgelements>=1.9" "ezdxf>=1.1"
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

test: lint test-rust test-python  ## every test, with clippy, rustfmt and ruff (what CI runs)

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
	rm -rf $(VENV) target
