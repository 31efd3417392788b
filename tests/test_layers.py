"""No module imports from a layer above its own (docs/design.md, "Layers")."""

import ast
from pathlib import Path

import ebnn_drake

# Bottom to top; a module may import from its own layer and the ones below.
LAYERS = [
    {"config", "files", "parallel", "dynamics", "track", "track_mesh", "ddp", "faults",
     "fault_effects"},
    {"learning", "weights"},
    {"systems"},
    {"builder", "camera_scene"},
    {"simulation", "results", "plots"},
    {"run"},
    {"collect", "study", "study_report", "reproduce", "bench", "campaign", "campaign_metrics",
     "campaign_report", "campaign_compare", "survival_criteria", "monitor_replay"},
    {"cli"},
]
PACKAGE = Path(ebnn_drake.__file__).parent


def layer_of(module):
    """The layer of a dotted module name under ebnn_drake (its first component decides)."""
    first = module.split(".")[0]
    return next(i for i, names in enumerate(LAYERS) if first in names)


def imported(path):
    """The ebnn_drake modules a file imports, at module level or inside functions."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith(
                "ebnn_drake"):
            names = [node.module] if node.module != "ebnn_drake" else [
                f"ebnn_drake.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names if a.name.startswith("ebnn_drake.")]
        else:
            continue
        yield from (name.removeprefix("ebnn_drake.") for name in names)


def modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        name = ".".join(path.relative_to(PACKAGE).with_suffix("").parts)
        if name.split(".")[-1] != "__init__" or "." in name:
            yield name, path


def test_every_module_has_a_layer():
    for name, _ in modules():
        assert any(name.split(".")[0] in layer for layer in LAYERS), name


def test_no_module_imports_from_a_layer_above():
    upward = [(name, target) for name, path in modules() for target in imported(path)
              if layer_of(target) > layer_of(name)]
    assert upward == []
