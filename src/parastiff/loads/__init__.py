"""Loads on the platform: gravity and payload statics, the tangent stiffness, equilibrium, buckling, strength."""
