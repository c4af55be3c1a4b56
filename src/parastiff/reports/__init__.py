"""What an analysis prints, shared by the command line and the inspector: strict JSON and the analysis payload.

Below both apps (``cli`` and ``inspector`` import it; it imports neither), so that the
inspector's ``POST /api/analyze`` answers exactly what ``parastiff analyze --json``
prints without the inspector importing the command line.
"""
