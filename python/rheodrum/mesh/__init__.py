"""The drum's mesh and derived numbers; run by continuum/mesh/*."""
