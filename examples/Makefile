# The three painters' styles of the Algorithmic Painter (Kasao and Miyata 2006, section 4.4),
# each a pipeline of the suite's tools, from any photo:
#
#   make -C examples vangogh renoir dufy PHOTO=path/to/photo.jpg OUT=dir
#
# makes OUT/vangogh.png, OUT/renoir.png and OUT/dufy.png (and the .strokes they are rendered
# from).  Production, for a folder of photos:
#
#   make -C examples -j2 batch PHOTOS=dir OUT=dir           # every photo in every style of STYLES
#   make -C examples print PAINTING=dir/x-sample.strokes     # that painting at 300 dpi on A2
#   make -C examples animation A=a.strokes B=b.strokes OUT=dir   # OUT/animation.mp4, A to B
#
# Every output is written to a temporary file and renamed: a failed step leaves no target,
# and `make` redoes only what changed.  Rotoscoping is in rotoscope/.

PHOTO ?= photo.jpg
OUT   ?= out
VENV  := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../.venv/bin)
BIN   := $(if $(wildcard $(VENV)/strokes-render),$(VENV)/,)

.PHONY: all vangogh renoir dufy batch print animation clean
.DELETE_ON_ERROR:
all: vangogh renoir dufy
vangogh: $(OUT)/vangogh.png
renoir: $(OUT)/renoir.png
dufy: $(OUT)/dufy.png

$(OUT):
	mkdir -p $@

# The analysis every style starts from: segments, Table 1, classes, all three units.
$(OUT)/analysis.strokes: $(PHOTO) | $(OUT)
	$(BIN)img2strokes $< --method kasao --ta 150 --units all -o $@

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
	$(BIN)img2strokes $< --method kasao --ta 160 --no-adaptive --units figure10 \
	  | $(BIN)strokes-map 'shade = 4' -o $@

$(OUT)/vangogh.png $(OUT)/dufy.png: $(OUT)/%.png: $(OUT)/%.strokes
	$(BIN)strokes-render $< -o $@ --brush curved

$(OUT)/renoir.png: $(OUT)/renoir.strokes
	$(BIN)strokes-render $< -o $@ --brush legacy

# -- production ------------------------------------------------------------------------------
# STYLES: sample (Haeberli's strokes), ellipses (the same, as ellipses), segments (the
# Algorithmic Painter, Figure 11's units, curved strokes).
PHOTOS  ?= photos
STYLES  ?= sample ellipses segments
PAPER   ?= A2
DPI     ?= 300
FRAMES  ?= 50
FPS     ?= 25
photos  := $(sort $(wildcard $(PHOTOS)/*.jpg $(PHOTOS)/*.jpeg $(PHOTOS)/*.png $(PHOTOS)/*.tif $(PHOTOS)/*.tiff))
name     = $(basename $(notdir $(1)))

batch: $(foreach p,$(photos),$(foreach s,$(STYLES),$(OUT)/$(call name,$(p))-$(s).png))

define photo_rules
$(OUT)/$(call name,$(1))-sample.strokes: $(1) | $(OUT)
	$$(BIN)img2strokes $$< -o $$@
$(OUT)/$(call name,$(1))-ellipses.strokes: $(1) | $(OUT)
	$$(BIN)img2strokes $$< --shape ellipse --detail 1 -o $$@
$(OUT)/$(call name,$(1))-segments.strokes: $(1) | $(OUT)
	$$(BIN)img2strokes $$< --method kasao --ta 150 -o $$@
endef
$(foreach p,$(photos),$(eval $(call photo_rules,$(p))))

$(OUT)/%-segments.png: $(OUT)/%-segments.strokes
	$(BIN)strokes-render $< -o $@ --brush curved

$(OUT)/%.png: $(OUT)/%.strokes
	$(BIN)strokes-render $< -o $@

# Any painting again, at print resolution: PAINTING=dir/x.strokes makes dir/x-A2.tif.
PAINTING ?=
print: $(PAINTING:.strokes=-$(PAPER).tif)
%-$(PAPER).tif: %.strokes
	$(BIN)strokes-render $< -o $@ --paper $(PAPER) --dpi $(DPI)

# An animation from painting A to painting B: matched strokes move, the others fade.
A ?=
B ?=
animation: $(OUT)/animation.mp4
$(OUT)/frames/.done: $(A) $(B) | $(OUT)
	rm -rf $(OUT)/frames && mkdir -p $(OUT)/frames
	$(BIN)strokes-lerp $(A) $(B) --frames $(FRAMES) --ease smooth -o '$(OUT)/frames/f-%04d.strokes'
	touch $@
$(OUT)/animation.mp4: $(OUT)/frames/.done
	$(BIN)strokes-render '$(OUT)/frames/f-%04d.strokes' -o $@ --fps $(FPS)

clean:
	rm -f $(OUT)/analysis.strokes $(OUT)/vangogh.* $(OUT)/renoir.* $(OUT)/dufy.*
	rm -f $(OUT)/*-sample.* $(OUT)/*-ellipses.* $(OUT)/*-segments.* $(OUT)/animation.mp4
	rm -rf $(OUT)/frames
