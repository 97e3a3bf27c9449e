"""Version of the strokefmt library and tools (not the format version)."""

__version__ = "0.1.0"
