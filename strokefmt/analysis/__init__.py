"""Image analysis for the Algorithmic Painter (Kasao and Miyata 2006):
segmentation, segment vectorization (Table 1) and classification by merging
(section 3.4).  The connection of segments (3.5) is still to come (issue 5)."""
