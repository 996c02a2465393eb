"""The version of gnurbs (one place: read by ``gnurbs.__version__`` and ``gnurbs --version``)."""

__version__ = "0.1.0"
