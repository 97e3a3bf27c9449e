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
