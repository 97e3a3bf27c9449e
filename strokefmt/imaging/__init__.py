"""What several painting methods and the renderer share about images: image files, sampling grids and
direction fields, region adjacency and moments.  Uses only strokefmt.format."""
