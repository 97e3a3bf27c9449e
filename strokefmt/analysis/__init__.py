"""Image analysis for the Algorithmic Painter (Kasao and Miyata 2006):
segmentation, segment vectorization (Table 1), classification by merging
(section 3.4), connection of segments (3.5) and the three units."""
