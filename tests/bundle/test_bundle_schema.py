"""The shipped JSON Schema is valid draft 2020-12 and accepts the documented example."""
from __future__ import annotations

import json
import re
from pathlib import Path

import jsonschema

from physcan.bundle.manifest import check_manifest, load_schema

DOC = Path(__file__).resolve().parents[2] / "docs" / "bundle.md"


def test_schema_is_valid_draft_2020_12():
    jsonschema.Draft202012Validator.check_schema(load_schema("1.0"))


def test_documented_example_manifest_is_valid():
    block = re.search(r"## Example bundle.json\n\n```json\n(.*?)```", DOC.read_text(), re.S)
    check_manifest(json.loads(block.group(1)))
