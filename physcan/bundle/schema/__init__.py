"""The JSON Schemas of bundle.json, one file per schema version (loaded with importlib.resources)."""
