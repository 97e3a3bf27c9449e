"""The strokes-* command-line tools (installed as the package strokefmt_tools).

One module per executable; each parses options, calls the strokefmt library
and turns its errors into one-line messages (strokefmt.cli).
"""
