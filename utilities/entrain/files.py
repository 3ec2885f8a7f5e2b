"""Files that other runs read while these are written: atomic replacement, and JSON read back
as None when it is missing or half-written."""
import json
from pathlib import Path


def write_atomic(path, text):
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def write_json(path, data):
    write_atomic(path, json.dumps(data, indent=2) + "\n")


def read_json(path):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None
