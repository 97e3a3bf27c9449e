"""Image analysis for the Algorithmic Painter (Kasao and Miyata 2006):
segmentation and segment vectorization (Table 1).  Classification by
merging and the connection of segments are still to come (issue 5)."""
