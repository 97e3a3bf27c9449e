# Rotoscoping, as Haeberli describes it: "we generate a rectangular array of brush
# locations, then add noise to their positions.  Finally, RGB colors are assigned to
# each brush stroke in the painting by sampling one frame of live action."
#
# One grid of strokes serves every frame (so the painting does not flicker); each frame
# recolours it and strokes-render paints it:
#
#   make -C examples/rotoscope FRAMES=/path/to/frames OUT=/path/to/out -j2
#
# FRAMES holds PNG frames, all of one size; OUT gets FRAME.strokes and FRAME.png for
# each.  Every output is written to a temporary file and renamed, so a failed or
# interrupted step leaves no target behind, and `make` redoes only what changed.

FRAMES   ?= frames
OUT      ?= out
SPACING  ?= 5
SIZE     ?= 14
NOISE    ?= 2
SHAPE    ?= rect
SEED     ?= 1
# the tools: from the project's venv if there is one, else from PATH
VENV     := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../../.venv/bin)
BIN      := $(if $(wildcard $(VENV)/strokes-render),$(VENV)/,)
PYTHON   := $(if $(BIN),$(BIN)python,python3)

frames    := $(sort $(wildcard $(FRAMES)/*.png))
paintings := $(patsubst $(FRAMES)/%.png,$(OUT)/%.png,$(frames))
canvas     = $(shell $(PYTHON) -c 'import OpenImageIO as o, sys; s = o.ImageInput.open(sys.argv[1]).spec(); print(f"{s.width}x{s.height}")' $(firstword $(frames)))

.PHONY: all clean
.DELETE_ON_ERROR:
.SECONDARY:

all: $(paintings)

$(OUT)/grid.strokes: $(firstword $(frames)) | $(OUT)
	$(BIN)strokes-grid --canvas $(canvas) --spacing $(SPACING) --size $(SIZE) --shape $(SHAPE) --ids \
	  | $(BIN)strokes-noise --position $(NOISE) --seed $(SEED) -o $@

$(OUT)/%.strokes: $(FRAMES)/%.png $(OUT)/grid.strokes
	$(BIN)strokes-recolor $< $(OUT)/grid.strokes --direction gradient --background image -o $@

$(OUT)/%.png: $(OUT)/%.strokes
	$(BIN)strokes-render $< -o $@

$(OUT):
	mkdir -p $@

clean:
	rm -f $(OUT)/*.strokes $(paintings)
