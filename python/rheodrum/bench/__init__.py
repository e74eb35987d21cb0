"""The benchmarks' drivers; run by bench/* (measurements: bench/README.md)."""
