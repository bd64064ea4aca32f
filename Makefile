# One entry point for people and CI. Every target installs what it needs itself.
VENV    ?= .venv
PY      := $(VENV)/bin/python
export PYO3_PYTHON := $(abspath $(PY))
# Tests, benches and the wheel share one release build of wgpu.
CARGO_FLAGS := --release

SYSTEM_PACKAGES := mesa-vulkan-drivers libvulkan1 vulkan-tools xvfb xauth libx11-6 libxcursor1 libxrandr2 libxi6 libxtst6 libxkbcommon-x11-0

.PHONY: demo test system venv build check-rust test-rust test-python bench wheel wheel-check docs release-check clean-venv

demo: build
	$(VENV)/bin/ukiyoe demo -o ukiyoe-demo.png
	@echo "wrote ukiyoe-demo.png"

test: build check-rust test-rust test-python

# Mesa's lavapipe (software Vulkan) and Xvfb for the window tests, when missing.
system:
	@missing=$$(for p in $(SYSTEM_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
		echo "installing: $$missing"; \
		SUDO=$$( [ "$$(id -u)" -eq 0 ] || echo sudo ); \
		$$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

$(PY):
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip

venv: $(PY)
	$(VENV)/bin/pip install -q "maturin>=1.9,<2" numpy trimesh pillow imageio imageio-ffmpeg tqdm pytest ruff mypy matplotlib scipy
	$(VENV)/bin/pip install -q "ray>=2.9" "pyarrow>=10"

build: system venv
	$(VENV)/bin/maturin develop -q --release

check-rust:
	cargo fmt --all --check
	cargo clippy $(CARGO_FLAGS) --workspace --all-targets -- -D warnings

test-rust:
	cargo test $(CARGO_FLAGS) --workspace

test-python:
	$(VENV)/bin/ruff check python tests examples docs
	$(VENV)/bin/ruff format --check python tests examples docs/*.py docs/snippets/*.py
	$(VENV)/bin/python -m mypy.stubtest ukiyoe._ukiyoe --allowlist tests/stubtest-allowlist.txt
	$(VENV)/bin/python -m pytest -q

bench: build
	cargo bench -p ukiyoe-core --bench analysis
	cargo bench -p ukiyoe-core --bench coherence
	cargo run $(CARGO_FLAGS) -p ukiyoe-core --example bench_frame
	$(VENV)/bin/ukiyoe bench
	$(VENV)/bin/ukiyoe bench --coherence
	$(VENV)/bin/ukiyoe bench --tessellation
	$(VENV)/bin/ukiyoe bench --scaling --plots docs/benchmarks
	$(VENV)/bin/ukiyoe bench --overhead
	$(VENV)/bin/ukiyoe bench --batch

# Release artefacts in dist/: an abi3 wheel for CPython >= 3.9 tagged manylinux2014
# (manylinux_2_17: glibc 2.17 and later), linked with zig so that it needs no newer glibc
# than that, and the sdist. auditwheel and twine check both.
wheel: venv
	$(VENV)/bin/pip install -q "ziglang>=0.13" "auditwheel>=6" "twine>=5"
	rm -rf dist
	PATH="$(abspath $(VENV))/bin:$$PATH" maturin build --release --zig --compatibility manylinux2014 --out dist
	$(VENV)/bin/maturin sdist --out dist
	$(VENV)/bin/auditwheel show dist/*.whl
	$(VENV)/bin/twine check --strict dist/*

# The wheel in a fresh environment runs the README's example and `ukiyoe demo`; the sdist
# builds a working wheel from scratch. Fails when any step does.
wheel-check: system wheel
	bash .ci/wheel-check dist

docs: build
	$(VENV)/bin/pip install -q -r requirements-docs.txt
	NO_MKDOCS_2_WARNING=1 XDG_RUNTIME_DIR=$${XDG_RUNTIME_DIR:-/tmp} $(VENV)/bin/mkdocs build --strict -d site

release-check: wheel-check docs

clean-venv:
	rm -rf $(VENV)
