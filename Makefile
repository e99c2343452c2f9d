# physcan: `make demo` installs everything and scans the demo objects; `make test` runs every test.
PY      ?= python3
VENV    := .venv
VPY     := $(VENV)/bin/python
STAMP   := $(VENV)/.installed
NODEDIR := tools/gltf-validator
GLTFT   := tools/gltf-transform-physcan
VIEWER  := viewer
CHROMIUM := /usr/bin/chromium
SEED    ?= 1

.PHONY: all install demo test bench clean node viewer browser gltf-transform sound-bench-deps postgresql

all: demo

$(VPY):
	$(PY) -m venv $(VENV)
	$(VPY) -m pip install --quiet --upgrade pip

$(STAMP): $(VPY) pyproject.toml constraints.txt
	$(VPY) -m pip install --quiet -c constraints.txt -e '.[test]'
	touch $(STAMP)

$(NODEDIR)/node_modules/.installed: $(NODEDIR)/package.json $(NODEDIR)/package-lock.json
	cd $(NODEDIR) && npm ci --no-audit --no-fund --loglevel=error
	touch $@

node: $(NODEDIR)/node_modules/.installed

# The glTF-Transform extension for PHYSCAN_behavior and the gltf-transform CLI (npm), built
# to $(GLTFT)/dist; tests/modelfile/test_modelfile_gltf_transform.py runs pipelines with it.
$(GLTFT)/dist/index.js: $(GLTFT)/package.json $(GLTFT)/package-lock.json $(GLTFT)/src/index.ts
	cd $(GLTFT) && npm ci --no-audit --no-fund --loglevel=error && npm run build

gltf-transform: $(GLTFT)/dist/index.js

$(VIEWER)/node_modules/.installed: $(VIEWER)/package.json $(VIEWER)/package-lock.json
	cd $(VIEWER) && npm ci --no-audit --no-fund --loglevel=error
	touch $@

# The built viewer is committed under physcan/viewer/static/ (an installed physcan needs no
# Node); this rebuilds it from viewer/src and type-checks it.
viewer: $(VIEWER)/node_modules/.installed
	cd $(VIEWER) && npm run typecheck && npm run build

# Debian's Chromium for the browser tests (Playwright drives it; no browser download).
$(CHROMIUM):
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium

browser: $(CHROMIUM)

# Debian's PostgreSQL server binaries for the foundry tests (tests/foundry start a server of
# their own in a temporary directory; the Debian package's cluster is not used).
postgresql:
	@ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1 || \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq postgresql)

# Debian packages of the sound benchmarks: harminv (the peer) and hydrogen's drum kits (the
# real recordings of benchmarks/sound_real).
sound-bench-deps:
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq harminv libharminv3 hydrogen-drumkits

install: $(STAMP) node viewer gltf-transform

demo: install
	$(VENV)/bin/physcan scan tiger --out models --seed $(SEED)
	$(VENV)/bin/physcan scan pot --out models --seed $(SEED)
	$(VENV)/bin/physcan info models/tiger.glb
	$(VENV)/bin/physcan info models/pot.glb
	@echo
	@echo "Made models/tiger.glb and models/pot.glb (and their scan bundles in models/)."
	@echo "Inspect:  $(VENV)/bin/physcan info models/pot.glb --json"
	@echo "Report:   $(VENV)/bin/physcan report models/pot.glb models/pot.bundle --out models/pot-report  (open models/pot-report/index.html)"
	@echo "View:     $(VENV)/bin/physcan view models/tiger.glb   (tap, poke, rub in the browser)"

# One BLAS thread per test process: on a 2-core machine shared with other work, two
# OpenBLAS threads contending for one core made some fits 50-100x slower.
test: install browser postgresql
	PHYSCAN_REQUIRE_BROWSER=1 PHYSCAN_REQUIRE_POSTGRES=1 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(VENV)/bin/python -m pytest -q

bench: install sound-bench-deps
	@for b in benchmarks/*/run.py; do echo "== $$b"; $(VPY) $$b || exit 1; done

clean:
	rm -rf $(VENV) $(NODEDIR)/node_modules $(VIEWER)/node_modules $(GLTFT)/node_modules $(GLTFT)/dist models build *.egg-info
