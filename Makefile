# strokefmt: `make demo` and `make test` are all a new machine needs.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
OUT    ?= out

.PHONY: all test demo bench fuzz sanitize mutate conformance clean

all: test

$(STAMP): pyproject.toml setup.py $(wildcard strokefmt/kernels/csrc/*.c strokefmt/kernels/csrc/*.h)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $@

# The browser tests of strokes-paint drive Debian's Chromium (installed here when missing; CI runs as root).
BROWSER ?= /usr/bin/chromium
$(BROWSER):
	command -v apt-get >/dev/null && (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null) \
	  || (echo "strokes-paint's browser tests need Chromium at $(BROWSER): install it (Debian: apt-get install chromium)" && false)

# strokes-export --to lottie is tested by lottie-web (the npm registry's) playing the file in Chromium.
LOTTIE_WEB := $(OUT)/npm/node_modules/lottie-web/build/player/lottie_canvas.min.js
$(LOTTIE_WEB):
	mkdir -p $(OUT)/npm
	cd $(OUT)/npm && npm install --no-audit --no-fund --silent lottie-web@5.13.0

# Layered PSD output is read back by Debian's GIMP in batch mode (installed here when missing).
GIMP ?= /usr/bin/gimp-console
$(GIMP):
	command -v apt-get >/dev/null && (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq gimp >/dev/null) \
	  || (echo "the layered-file tests need GIMP's gimp-console at $(GIMP): install it (Debian: apt-get install gimp)" && false)

test: $(STAMP) $(BROWSER) $(LOTTIE_WEB) $(GIMP)
	$(VENV)/bin/ruff check .
	$(PY) tests/sanitize/run.py --short
	node --test strokefmt/web/test/
	STROKEFMT_BROWSER=$(BROWSER) STROKEFMT_LOTTIE_WEB=$(abspath $(LOTTIE_WEB)) STROKEFMT_GIMP=$(GIMP) \
	  $(PY) -m pytest -q -n 2 tests

# Paints the built-in sample (scikit-image's astronaut) to out/demo.png, and shows the
# same painting as Dirichlet domains (cones) and at twice the size.
demo: $(STAMP)
	mkdir -p $(OUT)
	$(VENV)/bin/img2strokes -o $(OUT)/demo.strokes
	$(VENV)/bin/strokes-render $(OUT)/demo.strokes -o $(OUT)/demo.png
	$(VENV)/bin/strokes-render $(OUT)/demo.strokes -o $(OUT)/demo-cones.png --brush cone
	$(VENV)/bin/strokes-render $(OUT)/demo.strokes -o $(OUT)/demo-2x.png --scale 2
	$(VENV)/bin/strokes-info $(OUT)/demo.strokes | head -3
	@echo "wrote $(OUT)/demo.png, $(OUT)/demo-cones.png and $(OUT)/demo-2x.png"

bench: $(STAMP)
	$(PY) bench/run.py
	$(PY) bench/render.py
	$(PY) bench/compress.py
	$(PY) bench/img2strokes.py
	$(PY) bench/relax.py
	$(PY) bench/algorithmic.py
	$(PY) bench/animation.py
	$(PY) bench/example.py
	$(PY) bench/guo.py
	$(PY) bench/hertzmann.py
	$(PY) bench/tong.py --quick
	$(PY) bench/startup.py
	$(PY) bench/video_clips.py
	$(PY) bench/process_video.py
	$(PY) bench/image_painter.py
	$(PY) bench/web.py
	$(PY) bench/marks.py

# Mutation testing of format/, the media, ops/ and the interop readers (mutmut, installed here, not a test
# extra; slow, so not part of `make test`): scores per package and the surviving mutants (tests/mutate/run.py).
# MUTATE_ARGS="--group format" runs one group; a run resumes where the last stopped.
MUTATE_ARGS ?=
mutate: $(STAMP)
	$(PY) -m pip install --quiet mutmut==3.8.1
	$(PY) tests/mutate/run.py $(MUTATE_ARGS)

# Fuzz the readers for FUZZ_SECONDS (atheris is installed here, not as a test extra).
FUZZ_SECONDS ?= 60
fuzz: $(STAMP)
	$(PY) -m pip install --quiet atheris
	mkdir -p $(OUT)/fuzz-corpus
	$(PY) tests/fuzz/fuzz_reader.py $(OUT)/fuzz-corpus -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=1024
	mkdir -p $(OUT)/fuzz-render $(OUT)/fuzz-options
	$(PY) tests/fuzz/fuzz_render.py $(OUT)/fuzz-render -max_total_time=$(FUZZ_SECONDS) -timeout=20 -rss_limit_mb=2048
	$(PY) tests/fuzz/fuzz_options.py $(OUT)/fuzz-options -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=1024

# The compiled kernels under AddressSanitizer and UndefinedBehaviorSanitizer (gcc's, preloaded into Python):
# the fuzzers grow their corpora for SANITIZE_SECONDS each (without the sanitizers, which would take over
# libFuzzer's coverage hooks), then the kernel tests, the conformance suite and every corpus file run through the
# sanitized kernels.  Any report fails it (tests/sanitize/run.py).
SANITIZE_SECONDS ?= 30
sanitize: $(STAMP)
	$(PY) -m pip install --quiet atheris
	mkdir -p $(OUT)/fuzz-corpus $(OUT)/fuzz-render
	$(PY) tests/fuzz/fuzz_reader.py $(OUT)/fuzz-corpus -max_total_time=$(SANITIZE_SECONDS) -timeout=10 -rss_limit_mb=1024
	$(PY) tests/fuzz/fuzz_render.py $(OUT)/fuzz-render -max_total_time=$(SANITIZE_SECONDS) -timeout=20 -rss_limit_mb=2048
	$(PY) tests/sanitize/run.py $(OUT)/fuzz-corpus $(OUT)/fuzz-render

# Regenerate the conformance files that are not gold (gold/ is never regenerated).
conformance: $(STAMP)
	$(PY) spec/conformance/make_suite.py

clean:
	rm -rf $(OUT) .pytest_cache
