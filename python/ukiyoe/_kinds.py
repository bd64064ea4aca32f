"""The kinds of important edge (paper Algorithm 1), for strokes and their SVG layers."""

KINDS = ("silhouette", "boundary", "crease")
"""The kinds of important edge, in the order :attr:`ukiyoe.Stroke.kind` prefers them on a tie
and the SVG lists their layers."""

_KIND_FLAGS = {"boundary": 1, "crease": 2, "silhouette": 4}
"""Each kind's bit in the edge kind flags (as ``ObjectEdges.kinds`` has them)."""

_KIND_OF_FLAG = {flag: kind for kind, flag in _KIND_FLAGS.items()}
"""Each kind by its bit."""
