"""The limits that cut across layers: each is one constant here, named for what it bounds.

The format's own limits (spec section 7: columns, brushes, header bytes, line length, JSON depth, path
points) stay beside the rules they bound, in the modules that check them; these are the limits of what the
tools are asked to make, so that an option or file asking for too much is refused up front, in one line,
instead of failing minutes later for lack of memory.
"""

#: Strokes a grid of cells may hold: strokes-grid's, and the sampling grids of the painters (at about 36
#: bytes a stroke written, 7 GB; a painter holds several times that while it works).
MAX_GRID_STROKES = 200_000_000
#: Strokes an operation may make of a painting (strokes-duplicate's copies, a lerp's frames times strokes).
MAX_RESULT_STROKES = 200_000_000

#: Pixels of a render to a file, drawn in bands (spec 7: the reference renderer's default, raised with
#: strokes-render --max-pixels), and of an image read to match one (a ground layer).
MAX_RENDER_PIXELS = 1_000_000_000
#: Pixels of a render held whole in memory (strokefmt.render.compose.render: previews, tests, the painters'
#: own renders); files are drawn in bands up to MAX_RENDER_PIXELS.
MAX_WHOLE_RENDER_PIXELS = 100_000_000
#: Pixels of a photo to be painted (img2strokes --max-pixels, strokes-paint, the fusion's photo and labels):
#: a painter holds several float copies of it.
MAX_PHOTO_PIXELS = 200_000_000
#: Pixels of any other image read whole: relax's target, recolor's and img-spice's images, an example
#: painting for its brushes and fields.
MAX_IMAGE_PIXELS = 400_000_000
