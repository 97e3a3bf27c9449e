"""Strokes from and to other painting programs: primitive's and Geometrize's SVG, Geometrize's JSON
(docs/INTEROP.md gives every mapping).  Only the format layer and the standard library are used, so the tools
start as fast as the plumbing."""
