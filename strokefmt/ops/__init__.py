"""Operations on paintings: what the plumbing tools do (combine, sort, noise, lerp and matching, transform,
grid, select and map with the expression language, statistics).  Uses only strokefmt.format."""
