"""How results show themselves in a notebook: :mod:`.tables` (HTML tables of SI numbers with units, one-line reprs) and :mod:`.views` (the viewer's scenes lent to the kinematics)."""
