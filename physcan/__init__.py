"""physcan: scan physical interaction behavior of 3-D objects (Pai et al., SIGGRAPH 2001)."""
__version__ = "0.1.0"
