"""Generated Numba kernels (do not edit; run `make generate`)."""
