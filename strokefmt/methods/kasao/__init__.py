"""Kasao and Miyata 2006, the Algorithmic Painter: segmentation by divided K-means, Table 1 vectorization,
classification by merging (3.4), connection (3.5), the three units, and the styles of 4.4."""
