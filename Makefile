# Two commands do everything on a fresh machine:
#   make demo   the main job: builds the FMU and runs the paper scenarios through it
#   make test   all checks and tests
# The parts: fmu, venv, bench, check.

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
PYTHON ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
DIST := dist
FMU := $(DIST)/AuvTracking.fmu
WASM_TARGET := wasm32-unknown-unknown

.PHONY: demo test check fmu venv bench wasm-core rust-test pytest apt-deps clean
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)

demo: fmu venv
	cargo run --release -q -p auv-core --example paper_scenarios
	$(VPY) tests/demo.py $(FMU)

test: apt-deps check fmu rust-test wasm-core venv pytest

# Debian packages: libclang-dev for the `fmi` crate (FMU importer) in the
# tests, valgrind for the leak check.
APT_PACKAGES := libclang-dev valgrind
apt-deps:
	@missing=$$(for p in $(APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; fi

check: apt-deps
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps -q

# Needs dist/AuvTracking.fmu for fmu/tests/fmi_import.rs.
rust-test: fmu
	cargo test --workspace --release

# The core builds for the web without std.
wasm-core:
	@rustup target list --installed | grep -qx $(WASM_TARGET) || rustup target add $(WASM_TARGET)
	cargo build -q -p auv-core --no-default-features --target $(WASM_TARGET) --release

# dist/AuvTracking.fmu: modelDescription.xml, binaries/linux64/AuvTracking.so,
# documentation/index.html.
fmu:
	cargo build -q --release -p auv-fmu
	rm -rf $(DIST)/fmu && mkdir -p $(DIST)/fmu/binaries/linux64 $(DIST)/fmu/documentation
	cargo run -q --release -p auv-fmu --bin auv-fmu-files model-description $(DIST)/fmu/modelDescription.xml
	cmp $(DIST)/fmu/modelDescription.xml modelDescription/modelDescription.xml
	cargo run -q --release -p auv-fmu --bin auv-fmu-files documentation $(DIST)/fmu/documentation/index.html
	cp target/release/libauv_fmu.so $(DIST)/fmu/binaries/linux64/AuvTracking.so
	rm -f $(FMU)
	cd $(DIST)/fmu && $(PYTHON) -m zipfile -c ../AuvTracking.fmu modelDescription.xml binaries documentation
	@echo "wrote $(FMU)"

# Python virtualenv with the pinned packages of tests/requirements.txt;
# rebuilt only when the requirements change.
venv: $(VENV)/.installed
$(VENV)/.installed: tests/requirements.txt
	test -x $(VPY) || $(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --disable-pip-version-check -r tests/requirements.txt
	touch $@

pytest: apt-deps fmu venv
	$(VPY) -m pytest -q tests

bench: fmu venv
	cargo bench -p auv-core --bench closed_loop
	$(VPY) tests/bench_fmu.py $(FMU)

clean:
	cargo clean
	rm -rf $(DIST) $(VENV)
