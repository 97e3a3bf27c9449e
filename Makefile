# strokefmt: `make demo` and `make test` are all a new machine needs.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
OUT    ?= out

.PHONY: all test demo bench fuzz conformance clean

all: test

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $@

test: $(STAMP)
	$(PY) -m pytest -q -n 2 tests

# Until strokes-render and img2strokes land (issues 3 and 4) the demo shows the
# plumbing: a painting made, transformed and described, in both encodings.
demo: $(STAMP)
	mkdir -p $(OUT)
	$(VENV)/bin/strokes-grid --canvas 640x400 --spacing 10 --shape rect --direction 45 --seed 1 \
	  | $(VENV)/bin/strokes-noise --position 3 --direction 15 --seed 2 \
	  | $(VENV)/bin/strokes-map 'r = clip(x / width, 0, 1)' 'g = clip(y / height, 0, 1)' 'b = 0.6' \
	  | $(VENV)/bin/strokes-sort --by size -o $(OUT)/demo.strokes
	$(VENV)/bin/strokes-cat --text $(OUT)/demo.strokes -o $(OUT)/demo.txt
	$(VENV)/bin/strokes-info $(OUT)/demo.strokes
	@echo "wrote $(OUT)/demo.strokes and $(OUT)/demo.txt (rendering to PNG arrives with strokes-render)"

bench: $(STAMP)
	$(PY) bench/run.py

# Fuzz the readers for FUZZ_SECONDS (atheris is installed here, not as a test extra).
FUZZ_SECONDS ?= 60
fuzz: $(STAMP)
	$(PY) -m pip install --quiet atheris
	mkdir -p $(OUT)/fuzz-corpus
	$(PY) tests/fuzz/fuzz_reader.py $(OUT)/fuzz-corpus -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=1024

# Regenerate the conformance files that are not gold (gold/ is never regenerated).
conformance: $(STAMP)
	$(PY) spec/conformance/make_suite.py

clean:
	rm -rf $(OUT) .pytest_cache
