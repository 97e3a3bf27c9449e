"""The painting methods, one folder per paper, named as their ``img2strokes --method`` values:

- ``haeberli``: Paul Haeberli, "Paint By Numbers", SIGGRAPH 1990 (sampling, spice, recolouring, relaxation);
- ``litwinowicz``: Peter Litwinowicz, "Processing Images and Video for an Impressionist Effect", SIGGRAPH 1997
  (strokes carried along the optical flow: video2strokes);
- ``kasao``: Atsushi Kasao and Kazunori Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006;
- ``guo``: Guo Yan-wen et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006.

A method uses strokefmt.format, .ops, .imaging and .render, never another method.
"""
