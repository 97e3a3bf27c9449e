"""Where expressions of strokefmt.ops.expr are evaluated: the columns of a chunk of strokes, the canvas
constants, and the random generators that make ``rand()`` the same for the same stroke and seed.
"""

from __future__ import annotations

import math

import numpy as np

from strokefmt.format.errors import StrokeError

#: Named constants of the language (the canvas's width and height come from the header).
CONSTANTS = {"pi": math.pi, "e": math.e}


class Environment:
    """Columns of one chunk as float64, plus the stream's special names."""

    def __init__(self, header, records, offset: int, rngs=None):
        self.header = header
        self.records = records
        self.offset = offset
        self.n = len(records)
        self.rngs = rngs
        self.cache = {}

    def lookup(self, name):
        if name in CONSTANTS:
            return CONSTANTS[name]
        if name in self.cache:
            return self.cache[name]
        if name == "width":
            return float(self.header.width)
        if name == "height":
            return float(self.header.height)
        if name == "index":
            value = np.arange(self.offset, self.offset + self.n, dtype=np.float64)
        else:
            value = self.records[name].astype(np.float64)
        self.cache[name] = value
        return value

    def set(self, name, value):
        self.cache[name] = value

    def random(self, kind, site):
        """Random values for one call site; each site has its own generator,
        so the values a stroke gets do not depend on how the stream is chunked."""
        if self.rngs is None:
            raise StrokeError("expression", f"{kind}() needs a random generator")
        rng = self.rngs.get(site)
        return rng.random(self.n) if kind == "rand" else rng.standard_normal(self.n)


class Generators:
    """One random generator per ``rand()`` call site, all from one seed."""

    def __init__(self, seed: int):
        self.seed = seed
        self.generators = {}

    def get(self, site):
        if site not in self.generators:
            seq = np.random.SeedSequence(self.seed, spawn_key=(site[0], site[1]))
            self.generators[site] = np.random.default_rng(seq)
        return self.generators[site]
