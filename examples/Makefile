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

# Each style is one command (strokefmt/methods/painters.py; docs/STYLES.md shows them on three photos):
#
# Van Gogh (4.4.1): the segments' directions carried from the most conspicuous ones through the homogeneous
# areas (the flow: 100 iterations, F > 0.9 dropped), spread into a field that also follows the contours,
# painted as long curved strokes along it, from a large brush to a fine one.
$(OUT)/vangogh.strokes: $(PHOTO) | $(OUT)
	$(BIN)img2strokes $< --method kasao --painter vangogh -o $@

# Renoir (4.4.2): rough areas as connected segments duplicated along their secondary axis, drawn as dabs;
# the first-level homogeneous areas (the earliest fixed: sky, shirt) as round strokes; edges, contrast and
# faces as fine single segments; colours faded toward white the longer the stroke.
$(OUT)/renoir.strokes: $(PHOTO) | $(OUT)
	$(BIN)img2strokes $< --method kasao --painter renoir -o $@

# Dufy (4.4.3): the merged segments (Ta = 160, no adaptive condition) as light washes laid a little off the
# drawing, and the contours of the merged areas over them in deep curved lines.
$(OUT)/dufy.strokes: $(PHOTO) | $(OUT)
	$(BIN)img2strokes $< --method kasao --painter dufy -o $@

$(OUT)/vangogh.png $(OUT)/renoir.png $(OUT)/dufy.png: $(OUT)/%.png: $(OUT)/%.strokes
	$(BIN)strokes-render $< -o $@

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
