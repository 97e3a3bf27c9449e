"""The stroke format itself (spec/FORMAT.md): the data model, both encodings, streaming, atomic output.

Everything else in strokefmt stands on this layer, and it stands on nothing
else of strokefmt.  Its modules import no image library, so the plumbing
tools that use only it start fast.
"""
