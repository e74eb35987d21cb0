"""The continuum verification cases' checks; run by continuum/verification/*/."""
