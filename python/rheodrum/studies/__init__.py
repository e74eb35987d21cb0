"""The continuum studies and the two DEM engines compared; run by continuum/studies/* and dem/studies/*."""
