# The three painters' styles of the Algorithmic Painter (Kasao and Miyata 2006, section 4.4),
# each a pipeline of the suite's tools, from any photo:
#
#   make -C examples vangogh renoir dufy PHOTO=path/to/photo.jpg OUT=dir
#
# makes OUT/vangogh.png, OUT/renoir.png and OUT/dufy.png (and the .strokes they are rendered
# from).  Every output is written to a temporary file and renamed: a failed step leaves no
# target, and `make` redoes only what changed.  Rotoscoping is in rotoscope/.

PHOTO ?= photo.jpg
OUT   ?= out
VENV  := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../.venv/bin)
BIN   := $(if $(wildcard $(VENV)/strokes-render),$(VENV)/,)

.PHONY: all vangogh renoir dufy clean
.DELETE_ON_ERROR:
all: vangogh renoir dufy
vangogh: $(OUT)/vangogh.png
renoir: $(OUT)/renoir.png
dufy: $(OUT)/dufy.png

$(OUT):
	mkdir -p $@

# The analysis every style starts from: segments, Table 1, classes, all three units.
$(OUT)/analysis.strokes: $(PHOTO) | $(OUT)
	$(BIN)img2strokes $< --method algorithmic --ta 150 --units all -o $@

# Van Gogh (4.4.1): the fine segments for edges and contrast, connected segments elsewhere; their
# directions carried from the most conspicuous strokes (100 iterations, dropping F > 0.9);
# A_user = 1.6 on the homogeneous areas; brighter toward the boundary where F > 0.93, lit above
# and shaded below where 0.85 < F < 0.93.
$(OUT)/vangogh.strokes: $(OUT)/analysis.strokes
	$(BIN)strokes-select '(unit == 0 and class != 2) or unit == 2' $< \
	  | $(BIN)strokes-flow --where 'class == 2' --iterations 100 --neighbours 4 --max-thinness 0.9 \
	  | $(BIN)strokes-map --where 'class == 2' 'bend = 1.6' \
	  | $(BIN)strokes-map 'shade = where(thinness > 0.93, 1, where(thinness > 0.85, 2, 0))' -o $@

# Renoir (4.4.2): rough areas as connected segments duplicated along their secondary axis;
# the first-level homogeneous areas (sky, shirt) as round single segments; edges and contrast
# as single segments; colours faded toward white the longer the stroke.
$(OUT)/renoir.strokes: $(OUT)/analysis.strokes
	$(BIN)strokes-select '(unit == 0 and (class != 2 or level == 1)) or (unit == 2 and level > 1)' $< \
	  | $(BIN)strokes-map --where 'unit == 0 and class == 2' 'thinness = 0' \
	  | $(BIN)strokes-duplicate --where 'unit == 2' --copies 2 \
	  | $(BIN)strokes-map 'r = r + (100 - r) * clip(size / 400, 0, 0.4)' \
	      'g = g * (1 - clip(size / 400, 0, 0.4))' 'b = b * (1 - clip(size / 400, 0, 0.4))' -o $@

# Dufy (4.4.3): single large strokes from merged segments, merged without the adaptive
# condition at Ta = 160; centre lines in deep colours, their neighbours light.
$(OUT)/dufy.strokes: $(PHOTO) | $(OUT)
	$(BIN)img2strokes $< --method algorithmic --ta 160 --no-adaptive --units figure10 \
	  | $(BIN)strokes-map 'shade = 4' -o $@

$(OUT)/vangogh.png $(OUT)/dufy.png: $(OUT)/%.png: $(OUT)/%.strokes
	$(BIN)strokes-render $< -o $@ --brush curved

$(OUT)/renoir.png: $(OUT)/renoir.strokes
	$(BIN)strokes-render $< -o $@ --brush legacy

clean:
	rm -f $(OUT)/analysis.strokes $(OUT)/vangogh.* $(OUT)/renoir.* $(OUT)/dufy.*
