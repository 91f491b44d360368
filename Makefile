# Two commands do everything on a fresh machine:
#   make demo   the main job: builds the FMU, runs the paper scenarios through it and
#               writes the reproduction report (dist/report/)
#   make test   all checks and tests
# The parts: fmu, venv, report, bench, check; web (the browser page in
# dist/web/), web-test, web-bench, serve.

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
PYTHON ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
DIST := dist
FMU := $(DIST)/AuvTracking.fmu
# The same model and library as FMI 3.0 (docs/fmi3.md).
FMU3 := $(DIST)/AuvTracking-fmi3.fmu
# The mission FMU (fmu/mission/, docs/mission-fmu.md), packaged beside it,
# and its FMI 3.0 twin.
MISSION := $(DIST)/AuvMission.fmu
MISSION3 := $(DIST)/AuvMission-fmi3.fmu
WASM_TARGET := wasm32-unknown-unknown

.PHONY: demo test check fmu venv report bench wasm-core rust-test pytest apt-deps clean \
	wasm-target web wasm-bindgen-cli node-deps web-deps web-test web-bench serve
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)

# Installs those of the Debian packages $(1) that are missing. Quietly:
# dpkg's progress (stdout) is dropped, and so is debconf's note that
# apt-utils is not installed; every other message on stderr and the exit
# status are kept. DEBIAN_FRONTEND goes through env because sudo drops it
# from the environment.
define apt_install
{ missing=$$(for p in $(1); do \
    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -qx 'install ok installed' || echo $$p; done); \
  if [ -n "$$missing" ]; then \
    echo "installing Debian packages:" $$missing; \
    $(SUDO) apt-get update -qq && \
    $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing 2>&1 >/dev/null | \
      { grep -v '^debconf: delaying package configuration, since apt-utils is not installed' >&2 || true; }; \
  fi; }
endef

demo: venv web node-deps
	$(MAKE) --no-print-directory fmu report FMU_PLATFORMS=linux64
	cargo run --release -q -p auv-core --example paper_scenarios
	$(VPY) -m auvtools.demo $(FMU)
	@if [ "$(SERVE_SECONDS)" -gt 0 ]; then \
	  echo "Browser demo: serving $(WEB_DIST)/ for $(SERVE_SECONDS) s (make serve: until Ctrl-C)"; \
	  node web/serve.mjs $(WEB_DIST) --port $(PORT) --seconds $(SERVE_SECONDS); \
	else echo "Browser demo built in $(WEB_DIST)/; run 'make serve' and open http://127.0.0.1:$(PORT)/"; fi

test: apt-deps check fmu rust-test wasm-core venv pytest web-test

# Debian packages: libclang-dev for the `fmi` crate (FMU importer) in the
# tests, valgrind for the leak check, libtbb12 for Ecos (ecospy's library).
APT_PACKAGES := libclang-dev valgrind libtbb12
apt-deps:
	@$(call apt_install,$(APT_PACKAGES))

# The page's JavaScript is linted and its format checked by Biome
# (web/biome.json), installed from web/package-lock.json as web-deps does;
# the Python of tools/ and tests/ by ruff (tools/pyproject.toml).
check: apt-deps web/node_modules/.installed venv
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps -q
	cd web && node_modules/.bin/biome ci --colors=off js tests *.mjs
	$(VENV)/bin/ruff check tools tests
	$(VENV)/bin/ruff format --check tools tests
	$(VPY) -m auvtools.guard .

# Needs the FMUs in dist/ for fmu/vehicle/tests/fmi_import.rs and fmu/mission/tests/fmi_import.rs.
rust-test: fmu
	cargo test --workspace --release

wasm-target:
	@rustup target list --installed | grep -qx $(WASM_TARGET) || rustup -q target add $(WASM_TARGET)

# The core builds for the web without std.
wasm-core: wasm-target
	cargo build -q -p auv-core --no-default-features --target $(WASM_TARGET) --release

# dist/AuvTracking.fmu: modelDescription.xml, documentation/index.html and
# the library for the platforms in FMU_PLATFORMS (default both):
#   binaries/linux64/AuvTracking.so   linked by cargo-zigbuild against glibc
#                                     $(LINUX_GLIBC) (the manylinux2014 baseline),
#                                     so it loads on glibc 2.17 and later
#   binaries/win64/AuvTracking.dll    target $(WIN_TARGET), linked by Debian's
#                                     mingw-w64; imports only system DLLs
# dist/AuvMission.fmu, the mission FMU, is built beside it the same way
# (AuvMission.so, AuvMission.dll). Each library exports both standards'
# symbols, so dist/AuvTracking-fmi3.fmu and dist/AuvMission-fmi3.fmu ship
# the same binaries under FMI 3.0 (binaries/x86_64-linux,
# binaries/x86_64-windows; docs/fmi3.md). Every FMU is packaged by the one
# rule package_fmu; each generated model description (and FMI 3.0
# terminalsAndIcons.xml) is compared with its committed copy under
# modelDescription/.
# `make demo` packages linux64 alone (FMU_PLATFORMS=linux64), which spares a
# first run the Windows toolchain; `make fmu` and `make test` package both.
# The host build (target/release) runs the files programs and the Rust tests.
LINUX_TARGET := x86_64-unknown-linux-gnu
LINUX_GLIBC := 2.17
WIN_TARGET := x86_64-pc-windows-gnu
FMU_PLATFORMS ?= linux64 win64
FMU_CRATES := -p auv-fmu -p auv-mission
# The binaries folder of a platform under each standard, and the library a
# crate (its name with _) builds for it.
PLATFORM_DIR_2_linux64 := linux64
PLATFORM_DIR_2_win64 := win64
PLATFORM_DIR_3_linux64 := x86_64-linux
PLATFORM_DIR_3_win64 := x86_64-windows
LIBRARY_linux64 = target/$(LINUX_TARGET)/release/lib$(1).so
LIBRARY_win64 = target/$(WIN_TARGET)/release/$(1).dll
LIBRARY_EXT_linux64 := so
LIBRARY_EXT_win64 := dll

# package_fmu: one FMU, $(DIST)/$(2).fmu, staged in $(DIST)/$(1): its
# crate $(3) (library $(4), files program $(5)), under FMI $(6) (2 or 3),
# its committed files in modelDescription/$(7), and $(8) "terminals" for a
# terminalsAndIcons.xml.
define package_fmu
rm -rf $(DIST)/$(1) && mkdir -p $(DIST)/$(1)/documentation
cargo run -q --release -p $(3) --bin $(5) model-description$(if $(filter 3,$(6)),-fmi3) $(DIST)/$(1)/modelDescription.xml
cmp $(DIST)/$(1)/modelDescription.xml modelDescription/$(7)modelDescription.xml
cargo run -q --release -p $(3) --bin $(5) documentation $(DIST)/$(1)/documentation/index.html
$(if $(8),mkdir -p $(DIST)/$(1)/terminalsAndIcons && \
  cargo run -q --release -p $(3) --bin $(5) terminals-fmi3 $(DIST)/$(1)/terminalsAndIcons/terminalsAndIcons.xml && \
  cmp $(DIST)/$(1)/terminalsAndIcons/terminalsAndIcons.xml modelDescription/$(7)terminalsAndIcons.xml)
$(foreach p,$(FMU_PLATFORMS),mkdir -p $(DIST)/$(1)/binaries/$(PLATFORM_DIR_$(6)_$(p)) && \
  cp $(call LIBRARY_$(p),$(4)) $(DIST)/$(1)/binaries/$(PLATFORM_DIR_$(6)_$(p))/$(2:-fmi3=).$(LIBRARY_EXT_$(p)) &&) true
rm -f $(DIST)/$(2).fmu
cd $(DIST)/$(1) && $(PYTHON) -m zipfile -c ../$(2).fmu modelDescription.xml $(if $(8),terminalsAndIcons) binaries documentation
@echo "wrote $(DIST)/$(2).fmu (FMI $(6).0, $(FMU_PLATFORMS))"
endef

fmu: fmu-deps
	cargo build -q --release $(FMU_CRATES)
ifneq ($(filter linux64,$(FMU_PLATFORMS)),)
	CARGO_ZIGBUILD_PYTHON_PATH=$(CURDIR)/$(VPY) $(VENV)/bin/cargo-zigbuild zigbuild -q --release $(FMU_CRATES) --lib \
	  --target $(LINUX_TARGET).$(LINUX_GLIBC)
endif
ifneq ($(filter win64,$(FMU_PLATFORMS)),)
	cargo build -q --release $(FMU_CRATES) --lib --target $(WIN_TARGET)
endif
	$(call package_fmu,fmu,AuvTracking,auv-fmu,auv_fmu,auv-fmu-files,2,)
	$(call package_fmu,mission,AuvMission,auv-mission,auv_mission,auv-mission-files,2,AuvMission/)
	$(call package_fmu,fmu3,AuvTracking-fmi3,auv-fmu,auv_fmu,auv-fmu-files,3,fmi3/,terminals)
	$(call package_fmu,mission3,AuvMission-fmi3,auv-mission,auv_mission,auv-mission-files,3,AuvMission/fmi3/)

# What the builds need, each installed only when missing: zig and
# cargo-zigbuild (the ziglang and cargo-zigbuild wheels at the versions
# tools/build-requirements.txt pins, in $(VENV): seconds, where a cargo
# install of cargo-zigbuild took a minute and a half); for win64 the rustup
# target $(WIN_TARGET) and Debian's gcc-mingw-w64-x86-64 (its linker).
.PHONY: fmu-deps wine-deps
fmu-deps: $(VENV)/.build-installed
ifneq ($(filter win64,$(FMU_PLATFORMS)),)
	@rustup target list --installed | grep -qx $(WIN_TARGET) || rustup -q target add $(WIN_TARGET)
	@$(call apt_install,gcc-mingw-w64-x86-64)
endif

# The build's Python packages (zig, cargo-zigbuild) in the same virtualenv
# as the tests'.
$(VENV)/.build-installed: tools/build-requirements.txt
	@$(PYTHON) -c 'import ensurepip' 2>/dev/null || $(call apt_install,python3-venv)
	@$(VPY) -m pip --version >/dev/null 2>&1 || { rm -rf $(VENV) && $(PYTHON) -m venv $(VENV); }
	$(VPY) -m pip install -q --disable-pip-version-check -r tools/build-requirements.txt
	touch $@

# Debian's wine (64-bit only, without its recommends: no fonts, sound or
# graphics libraries) for tests/test_platforms.py, which runs the Windows
# build of the FMU headless.
wine-deps:
	@missing=$$(for p in wine wine64; do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -qx 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages (without recommends):" $$missing; \
	  $(SUDO) apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing 2>&1 >/dev/null | \
	    { grep -v '^debconf: delaying package configuration, since apt-utils is not installed' >&2 || true; }; \
	fi

# Python virtualenv with the pinned packages of tests/requirements.txt and
# the project's tools (tools/, the package auvtools) installed editable;
# rebuilt only when the requirements change. Debian's python3 needs
# python3-venv (ensurepip) for it; a .venv without a working pip (left by a
# failed attempt) is made anew.
venv: $(VENV)/.installed
$(VENV)/.installed: tests/requirements.txt tools/pyproject.toml
	@$(PYTHON) -c 'import ensurepip' 2>/dev/null || $(call apt_install,python3-venv)
	@$(VPY) -m pip --version >/dev/null 2>&1 || { rm -rf $(VENV) && $(PYTHON) -m venv $(VENV); }
	$(VPY) -m pip install -q --disable-pip-version-check -r tests/requirements.txt
	$(VPY) -m pip install -q --disable-pip-version-check -e tools
	@# ecospy's wheel ships its ecos and proxyfmu programs without the run bit.
	chmod +x $(VENV)/lib/python3*/site-packages/ecospy/binaries/{ecos,proxyfmu}
	touch $@

# dist/report/: the analogues of the paper's Figs. 4-9, the printed-gain
# stop, results.csv and results.md, simulated through the FMU (500 s); the
# figures are copied to docs/figures/, which docs/reproduction.md embeds.
REPORT := $(DIST)/report
report: fmu venv python-package
	rm -rf $(REPORT)
	$(VPY) -m auvtools.report --fmu $(FMU) --out $(REPORT)
	mkdir -p docs/figures && cp $(REPORT)/*.png docs/figures/

# dist/AuvTracking.ssp: the SSP example of ssp/ packaged with the FMU, for
# libcosim and Ecos (auvtools.osp.make_ssp; README, "The FMU in OSP engines").
.PHONY: ssp
ssp: fmu venv
	$(VPY) -m auvtools.osp.make_ssp --fmu $(FMU) --out $(DIST)/AuvTracking.ssp

# dist/osp/, dist/AuvSystem.ssp and dist/AuvSystem.fmu: the two-FMU system
# of osp/ (the mission FMU's survey reference into the vehicle FMU) as
# libcosim runs it (the OspSystemStructure.xml beside the FMUs and their
# <modelName>_OspModelDescription.xml), as an SSP for Ecos, and joined
# into one FMU by fmucontainer (auvtools.osp.make_osp; docs/system.md).
.PHONY: osp
osp: fmu venv
	$(VPY) -m auvtools.osp.make_osp --fmus $(DIST)/AuvMission.fmu $(FMU) --out $(DIST)/osp --ssp $(DIST)/AuvSystem.ssp \
	  --container $(DIST)/AuvSystem.fmu

pytest: apt-deps wine-deps fmu venv python-package
	$(VPY) -m pytest -q tests

# The Python package auvtrack (python/, docs/python.md): its wheel built by
# maturin into target/wheels/ (an abi3 wheel, for CPython 3.9 and later)
# and installed into $(VENV).
.PHONY: python-package
python-package: $(VENV)/.build-installed venv
	rm -f target/wheels/auvtrack-*.whl
	cd python && $(CURDIR)/$(VPY) -m maturin build --release -q -i $(CURDIR)/$(VPY)
	$(VPY) -m pip install -q --disable-pip-version-check --force-reinstall --no-deps target/wheels/auvtrack-*.whl

bench: fmu venv python-package web-bench
	cargo bench -p auv-core --bench closed_loop
	$(VPY) -m auvtools.bench.fmu $(FMU)
	$(VPY) -m auvtools.bench.sweep $(FMU)
	$(VPY) -m auvtools.bench.batch --fmu $(FMU)

# dist/sweep/: the gain maps and the Monte Carlo study of auvtools.sweeps,
# tables and figures, on a LocalCluster of one worker per core with a
# progress bar (docs/sweeps.md).
.PHONY: sweep
sweep: fmu venv python-package
	rm -rf $(DIST)/sweep
	$(VPY) -m auvtools.sweeps --fmu $(FMU) --out $(DIST)/sweep

# ---- The browser page (web/) -------------------------------------------
# dist/web/: index.html, style.css, js/ and pkg/ (the wasm-bindgen
# `--target web` output). The wasm-bindgen CLI is installed at exactly the
# version Cargo.toml pins with `=`, without --locked: the lock file published
# with wasm-bindgen-cli pins a webpki-roots release that the registry does
# not offer, so its dependencies are resolved at install time. It is built
# with --debug: on a module this size the debug build runs in 0.3 s (0.1 s
# released) and writes the same files, and it compiles in a fraction of the
# time (docs/development.md).
WEB_DIST := $(DIST)/web
WEB_WASM := target/$(WASM_TARGET)/wasm-release/auv_web.wasm
WASM_BINDGEN_VERSION := $(shell sed -n 's/^wasm-bindgen = "=\([0-9.]*\)".*/\1/p' Cargo.toml)
CHROMIUM := /usr/bin/chromium
PORT ?= 8000
SERVE_SECONDS ?= 120

# The module is shrunk by binaryen's wasm-opt (-Oz, from web/package-lock.json;
# the features are those the Rust target emits): 471 799 to 233 770 bytes raw,
# 112 466 to 98 345 gzipped (node's zlib, level 9), the page's numbers bit for
# bit those of the native build (web/tests/wasm_native.test.mjs, which also
# checks the size).
WASM_OPT_FEATURES := --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
	--enable-mutable-globals --enable-reference-types --enable-multivalue
web: wasm-bindgen-cli wasm-target web/node_modules/.installed
	cargo build -q -p auv-web --profile wasm-release --target $(WASM_TARGET)
	rm -rf $(WEB_DIST) && mkdir -p $(WEB_DIST)/js
	wasm-bindgen --target web --no-typescript --out-dir $(WEB_DIST)/pkg $(WEB_WASM)
	web/node_modules/.bin/wasm-opt -Oz $(WASM_OPT_FEATURES) $(WEB_DIST)/pkg/auv_web_bg.wasm -o $(WEB_DIST)/pkg/auv_web_bg.wasm
	cp web/index.html web/style.css $(WEB_DIST)/
	cp web/js/*.js $(WEB_DIST)/js/
	@echo "wrote $(WEB_DIST)/ (wasm $$(stat -c %s $(WEB_DIST)/pkg/auv_web_bg.wasm) bytes; make web-bench reports the gzipped size)"

wasm-bindgen-cli:
	@test -n "$(WASM_BINDGEN_VERSION)" || { echo "no wasm-bindgen = \"=X.Y.Z\" pin in Cargo.toml"; exit 1; }
	@wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $(WASM_BINDGEN_VERSION)" || { \
	  echo "installing wasm-bindgen-cli $(WASM_BINDGEN_VERSION) with cargo install (takes minutes)"; \
	  cargo install -q --debug wasm-bindgen-cli --version $(WASM_BINDGEN_VERSION); }

# node, for serving the page (Debian's nodejs if there is none).
node-deps:
	@command -v node >/dev/null || $(call apt_install,nodejs)

# Debian's chromium and node (>= 20, as web/package.json requires; Debian
# 12's own nodejs is older) with npm; playwright-core (it downloads no
# browser) and Biome (its binary is an npm package) from
# web/package-lock.json.
web-deps: web/node_modules/.installed
	@test -x $(CHROMIUM) || $(call apt_install,chromium)
web/node_modules/.installed: web/package-lock.json | node-deps
	@command -v npm >/dev/null || $(call apt_install,npm)
	@node -e 'process.exit(+process.versions.node.split(".")[0] >= 20 ? 0 : 1)' || \
	  { echo "error: the browser tests and the lint of web/ need node >= 20 (web/package.json); this is node $$(node --version)"; exit 1; }
	cd web && npm ci --no-audit --no-fund --loglevel=error
	touch $@

# The browser test (headless chromium against the page served on
# 127.0.0.1) and the wasm-against-native test.
web-test: web web-deps
	cargo build -q --release -p auv-web --example native_run
	cd web && node --test --test-concurrency=1 tests/browser.test.mjs tests/wasm_native.test.mjs

# Wall time of the 500 s circle at "as fast as possible" in the page; wasm size.
web-bench: web web-deps
	cargo build -q --release -p auv-web --example native_rate
	node web/bench.mjs $(WEB_DIST)

# Serves dist/web/ on 127.0.0.1 until Ctrl-C.
serve: web node-deps
	node web/serve.mjs $(WEB_DIST) --port $(PORT) --seconds 0

clean:
	cargo clean
	rm -rf $(DIST) $(VENV) web/node_modules
