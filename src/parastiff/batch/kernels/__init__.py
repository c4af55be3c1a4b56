"""The per-pose kernels of the batched paths: the numpy reference, the numba kernels, status codes."""
