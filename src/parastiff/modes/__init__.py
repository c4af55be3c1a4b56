"""Natural frequencies and mode shapes: the platform's mass matrix on its legs and the modal analysis."""
