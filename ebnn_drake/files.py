"""Small file helpers shared by the dataset, training, drives and the study."""

import json
import os
from pathlib import Path


def write_json(path, data):
    """Writes ``data`` as indented JSON atomically: a crash leaves the old file or the new one."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    os.replace(tmp, path)


def read_json(path):
    """The JSON at ``path``, or None if there is no such file."""
    path = Path(path)
    return json.loads(path.read_text()) if path.exists() else None


def shown(path):
    """``path`` as a record names it: relative to the working directory where it lies inside
    it (so a shipped record does not carry one machine's directories), else absolute."""
    path = Path(path).resolve()
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)
