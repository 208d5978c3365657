# The two commands: `make reproduce` (the paper's comparison into results/paper)
# and `make test` (every test). Both set up .venv on first use.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
EXT_STAMP := $(VENV)/.ext-built
# `make ext MATURIN_PROFILE=fastdev` for quick iteration builds (no LTO).
MATURIN_PROFILE ?= release
# (The in-step offsets are compiled from the vendored headers, src/mujoco/vendor/:
# the extension does not depend on the venv's mujoco.)
RUST_SRC := $(shell find src -name '*.rs' -o -name '*.h') src/mujoco/offsets.c build.rs Cargo.toml Cargo.lock
# CI scratch space: the release wheel, the fresh venvs it is installed into.
CI_DIR := target/ci
WHEEL_DIR := $(CI_DIR)/wheel
# The wheel's cargo profile (`WHEEL_PROFILE=fastdev` for a quick local check of the CI targets).
WHEEL_PROFILE ?= release
# The oldest and the newest MuJoCo 4.x the in-step tests run on with the same
# release wheel (`make test-mujoco-range`): the newest vendored release.
MUJOCO_OLDEST ?= 4.0.0
MUJOCO_NEWEST ?= $(shell ls src/mujoco/vendor | grep -E '^[0-9]+\.[0-9]+\.[0-9]+$$' | sort -V | tail -n 1)

.PHONY: reproduce test test-rust test-python stubcheck lint bench long-tests venv ext clean wheel wheel-test test-mujoco-range test-min-deps

$(STAMP): pyproject.toml requirements-dev.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements-dev.txt
	# robosuite's full robot files, the oracle of tests/python/test_robots.py for
	# the shipped copies in models/ (without robosuite's learning stack, which
	# pins numpy<2: a requirements file cannot say --no-deps for one package).
	$(PY) -m pip install --quiet --no-deps robosuite==1.5.2
	touch $(STAMP)

venv: $(STAMP)

$(EXT_STAMP): $(STAMP) $(RUST_SRC) pyproject.toml
	VIRTUAL_ENV=$(abspath $(VENV)) PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/maturin develop --profile $(MATURIN_PROFILE) --quiet
	touch $(EXT_STAMP)

ext: $(EXT_STAMP)

reproduce: $(EXT_STAMP)
	$(PY) -m prescribed reproduce --overwrite $(ARGS)

test: test-rust test-python

test-rust: $(STAMP)
	cargo fmt --all -- --check
	cargo clippy --all-targets -- -D warnings
	cargo clippy --all-targets --features python -- -D warnings
	cargo clippy --all-targets --features python,instep-floor -- -D warnings
	cargo test --quiet

# The hand-written stub py/prescribed/_core.pyi against the built extension,
# then the package's own code against it (mypy settings in pyproject.toml).
stubcheck: $(EXT_STAMP)
	$(PY) -m mypy.stubtest prescribed._core
	$(PY) -m mypy

# On every core (pytest-xdist): each test is independent of the others' order
# and writes only into its own temporary folders.
test-python: $(EXT_STAMP) stubcheck
	$(PY) -m pytest -q -n auto

bench: $(EXT_STAMP)
	cargo bench --bench controller_step -- --warm-up-time 1 --measurement-time 3
	$(PY) -m prescribed bench --sweep --out results

long-tests: $(EXT_STAMP)
	PRESCRIBED_LONG=1 $(PY) -m pytest -q -m long

clean:
	rm -rf $(VENV) target

# The release wheel (checked: models and configs inside). It runs the in-step
# path on every vendored MuJoCo release, whichever mujoco .venv holds.
wheel: $(STAMP)
	rm -rf $(WHEEL_DIR)
	# The venv's interpreter found as `ext` finds it (not --interpreter, whose
	# other PyO3 configuration would compile the crate a second time).
	VIRTUAL_ENV=$(abspath $(VENV)) PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/maturin build --profile $(WHEEL_PROFILE) --out $(WHEEL_DIR) --quiet
	$(PY) .ci/wheel_test.py check-wheel $(WHEEL_DIR)/prescribed-*.whl

# The wheel alone in a fresh venv (its dependencies from PyPI), every command
# run from a temporary folder outside the checkout.
wheel-test: wheel
	rm -rf $(CI_DIR)/wheel-venv
	$(PYTHON) -m venv $(CI_DIR)/wheel-venv
	$(CI_DIR)/wheel-venv/bin/python -m pip install --quiet $(WHEEL_DIR)/prescribed-*.whl
	cd /tmp && env -u PYTHONPATH $(abspath $(CI_DIR))/wheel-venv/bin/python $(abspath .ci/wheel_test.py) commands
	# every extra the README offers, installed by pip as written, and the commands it enables
	$(CI_DIR)/wheel-venv/bin/python -m pip install --quiet "$$(ls $(abspath $(WHEEL_DIR))/prescribed-*.whl)[video,cluster]"
	cd /tmp && env -u PYTHONPATH $(abspath $(CI_DIR))/wheel-venv/bin/python $(abspath .ci/wheel_test.py) extras
	# the test extra: pytest, hypothesis and Pinocchio, the oracle the dynamics tests use, against the installed wheel
	$(CI_DIR)/wheel-venv/bin/python -m pip install --quiet "$$(ls $(abspath $(WHEEL_DIR))/prescribed-*.whl)[test]"
	$(CI_DIR)/wheel-venv/bin/python -c "import pinocchio, hypothesis, pytest"
	cd /tmp && env -u PYTHONPATH $(abspath $(CI_DIR))/wheel-venv/bin/python -m pytest -q -p no:cacheprovider \
		--rootdir $(abspath .) $(abspath tests/python/test_oracle.py) $(abspath tests/python/test_menagerie.py)
	du -sh $(CI_DIR)/wheel-venv/lib/python3*/site-packages/prescribed

# The in-step tests with the same release wheel on the oldest and the newest
# supported MuJoCo, each in a fresh venv: installing the wheel keeps that
# mujoco, the in-step path runs natively on it (a fallback warning is an
# error), and test_instep.py and test_mujoco_build.py pass. (--no-compile:
# only what is imported gets byte-compiled, about 40 s less per venv here.)
RANGE_DIR := $(CI_DIR)/mujoco-range
TEST_INSTEP := $(abspath tests/python/test_instep.py) $(abspath tests/python/test_mujoco_build.py)
test-mujoco-range: wheel
	set -e; for v in $(MUJOCO_OLDEST) $(MUJOCO_NEWEST); do \
		start=$$(date +%s); venv=$(abspath $(RANGE_DIR))/$$v; \
		rm -rf $$venv; $(PYTHON) -m venv $$venv; \
		$$venv/bin/python -m pip install --quiet --no-compile "mujoco==$$v" "pytest>=8" "hypothesis>=6.100"; \
		$$venv/bin/python -m pip install --quiet --no-compile $(WHEEL_DIR)/prescribed-*.whl; \
		(cd /tmp && env -u PYTHONPATH $$venv/bin/python $(abspath .ci/wheel_test.py) native $$v); \
		(cd /tmp && env -u PYTHONPATH $$venv/bin/python -m pytest -q -p no:cacheprovider \
			-W error::prescribed.instep.InStepFallbackWarning --rootdir $(abspath .) $(TEST_INSTEP)); \
		echo "test-mujoco-range: MuJoCo $$v passed in $$(( $$(date +%s) - start )) s"; \
	done

# Every lower bound of pyproject.toml's [project] dependencies pinned exactly
# (`.ci/wheel_test.py floors`) in a fresh venv, the wheel installed with
# --no-deps, then every command from a temporary folder.
MIN_DIR := $(CI_DIR)/min-deps
test-min-deps: wheel
	rm -rf $(MIN_DIR)
	$(PYTHON) -m venv $(MIN_DIR)/venv
	$(MIN_DIR)/venv/bin/python .ci/wheel_test.py floors pyproject.toml > $(MIN_DIR)/floors.txt
	cat $(MIN_DIR)/floors.txt
	$(MIN_DIR)/venv/bin/python -m pip install --quiet --no-compile -r $(MIN_DIR)/floors.txt
	$(MIN_DIR)/venv/bin/python -m pip install --quiet --no-compile --no-deps $(WHEEL_DIR)/prescribed-*.whl
	$(MIN_DIR)/venv/bin/python -m pip check
	cd /tmp && env -u PYTHONPATH $(abspath $(MIN_DIR))/venv/bin/python $(abspath .ci/wheel_test.py) floors-installed $(abspath $(MIN_DIR))/floors.txt
	cd /tmp && env -u PYTHONPATH $(abspath $(MIN_DIR))/venv/bin/python $(abspath .ci/wheel_test.py) commands
