# Grove: every target is idempotent and safe to run again.
#   make setup   Debian packages, .venv, Python packages, plugin staging folder
#   make test    setup, lint (ruff, scripts/check_imports.py), then the test suite
#   make test-fast  the tests not marked slow, for editing (under 2 minutes)
#   make demo    setup, then the main jobs on built-in synthetic data (demo-output/)
#   make docs-figures  the PNGs of docs/figures/ from the demo outputs (runs the demo if needed)

SHELL := /bin/bash
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
SYSPY := /usr/bin/python3
VENV := $(ROOT)/.venv
PY := $(VENV)/bin/python
STAGE := $(ROOT)/.build/plugins
# pyproj (through rasterio) warns without them on Debian
export PROJ_DATA ?= /usr/share/proj
export PROJ_LIB ?= $(PROJ_DATA)
APT_PACKAGES := qgis python3-qgis qgis-providers python3-numpy python3-scipy \
	python3-sklearn python3-rasterio python3-matplotlib python3-venv python3-pip \
	qttools5-dev-tools pyqt5-dev-tools
PIP_PACKAGES := "laspy>=2.4,<3" lazrs numba pytest pytest-qgis pytest-xdist cloth-simulation-filter ruff dask distributed

.PHONY: setup apt venv stage test test-fast demo bench bench-accuracy lint package i18n docs docs-figures clean

setup: apt venv stage

apt:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	fi

venv: $(VENV)/.grove-deps

$(VENV)/.grove-deps: Makefile
	@test -x $(PY) || $(SYSPY) -m venv --system-site-packages $(VENV)
	@echo "numpy<2" > $(VENV)/constraints.txt
	@$(PY) -m pip install -q --disable-pip-version-check -c $(VENV)/constraints.txt $(PIP_PACKAGES)
	@touch $@

stage: venv
	@mkdir -p $(STAGE)
	@ln -sfn $(ROOT) $(STAGE)/grove
	@site=$$($(PY) -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])'); \
	  echo "$(STAGE)" > $$site/grove-dev.pth

# two processes (one per core of the reference machine); a test file stays in one process
test: setup lint
	@cd $(ROOT) && $(PY) -m pytest -n 2 --dist loadfile

test-fast: setup
	@cd $(ROOT) && $(PY) -m pytest -m "not slow" -q -n 2 --dist loadfile

demo: setup
	@cd $(ROOT) && $(PY) scripts/demo.py

docs-figures: setup
	@cd $(ROOT) && QT_QPA_PLATFORM=offscreen $(PY) scripts/docs_figures.py --run-demo

bench: setup
	@cd $(ROOT) && for b in benchmarks/*.py; do $(PY) $$b || exit 1; done

# the accuracy protocol of docs/accuracy.md (validation seeds and real plots; about an hour)
bench-accuracy: setup
	@cd $(ROOT) && $(PY) benchmarks/accuracy_matrix.py > benchmarks/out/accuracy_trees.md \
		&& $(PY) benchmarks/orchard_accuracy.py > benchmarks/out/accuracy_orchard.md \
		&& $(PY) benchmarks/ground_accuracy.py > benchmarks/out/accuracy_ground.md \
		&& $(PY) benchmarks/forest_family.py > benchmarks/out/accuracy_forests.md \
		&& $(PY) benchmarks/independent_palms.py > benchmarks/out/accuracy_independent_palms.md \
		&& $(PY) benchmarks/independent_orchards.py > benchmarks/out/accuracy_independent_orchards.md \
		&& $(PY) benchmarks/independent_orchards.py --validation > benchmarks/out/accuracy_independent_orchards_val.md \
		&& echo "benchmarks/out/accuracy_{trees,orchard,ground,forests,independent_palms,independent_orchards{,_val}}.md written"

lint: setup
	@cd $(ROOT) && $(PY) -m ruff check . && $(PY) scripts/check_imports.py

package:
	@cd $(ROOT) && ( [ ! -f i18n/grove_de.ts ] || lrelease -silent i18n/grove_de.ts -qm i18n/grove_de.qm ) && $(SYSPY) scripts/package.py

i18n: apt
	@cd $(ROOT) && $(SYSPY) scripts/i18n.py

docs: setup
	@cd $(ROOT) && QT_QPA_PLATFORM=offscreen $(PY) scripts/build_docs.py

clean:
	rm -rf $(ROOT)/.build $(ROOT)/demo-output $(ROOT)/dist

# the real QGIS desktop under Xvfb: the zip installed by QGIS's plugin installer into a fresh
# profile, every dialog opened (screenshots in gui-check/), a workflow run, legends and groups
# checked (scripts/gui_check.py); installs xvfb when it is missing, needs the .venv of make setup
.PHONY: gui-check
gui-check:
	@command -v Xvfb >/dev/null || { SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends xvfb >/dev/null; }
	@cd $(ROOT) && $(PY) scripts/gui_check.py
