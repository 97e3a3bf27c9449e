"""Tong et al. 2022, Im2Oil: oil painting by adaptive sampling with linearly controllable fineness.

``sampling.py`` places the anchors (a probability map of detail, relaxed by weighted Lloyd iterations),
``search.py`` grows each anchor's stroke along the edge tangent flow while the colour stays within the
paper's thresholds, and ``painter.py`` makes the painting (strokes large to small, holes filled, rendered
in the oil medium by default).

References
----------
Tong, Wang, Yuan, Chen, Wang and Fang, "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly
Controllable Fineness Via Adaptive Sampling", ACM Multimedia 2022 (and its code, github TZYSJTU/Im2Oil).
"""
