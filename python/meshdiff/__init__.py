# SPDX-License-Identifier: MIT
"""meshdiff: compare triangle meshes, numpy in, numpy out.

The same engine and plugins as the ``meshdiff`` command line, with the same numbers:

    >>> import meshdiff
    >>> base = meshdiff.load("gen:torus")
    >>> coarse, info = meshdiff.simplify(base, "quadric", ratio=0.1)
    >>> r = meshdiff.compare(base, coarse, metrics=["distance", "hausdorff"])
    >>> r.stats["distance"]["max"], r.hausdorff["symmetric"]

Meshes are immutable; ``Mesh.V``, ``Mesh.F``, ``Mesh.fields`` and ``Report.fields`` are
read-only views of the engine's own storage (no copy). Long calls release the GIL; Ctrl-C
cancels them (KeyboardInterrupt) and nothing is returned. Errors carry the command line's
one-line messages: InputError and UsageError (both ValueError), ComputationError.

Plugins are found from the core library (``lib/meshdiff/plugins`` beside it), the user's
``~/.local/lib/meshdiff/plugins`` and ``MESHDIFF_PLUGIN_PATH``; ``load_plugins(dir)`` adds more.
"""
from __future__ import annotations

import csv as _csv
import io as _io
import json as _json
import os as _os
import warnings as _warnings

from . import _meshdiff
from ._meshdiff import (
    Cancelled,
    ComputationError,
    Error,
    InputError,
    Mesh,
    MeshWarning,
    PluginLoadError,
    Report,
    UsageError,
    version,
)

__version__ = version()
__all__ = [
    "Mesh", "Report", "load", "save", "compare", "simplify", "render", "write_png", "study",
    "plugins", "load_plugins", "version", "Error", "InputError", "UsageError",
    "ComputationError", "Cancelled", "PluginLoadError", "MeshWarning",
]

for _line in _meshdiff.load_errors:
    _warnings.warn("plugin not loaded: " + _line, MeshWarning, stacklevel=2)


def _param_text(key, value):
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):
        value = value.item()  # numpy scalars
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)  # shortest text that reads back as the same double
    if isinstance(value, str):
        return value
    raise UsageError(f"params['{key}']: {type(value).__name__} is not a parameter value "
                     "(give bool, int, float or str)")


def _params(params):
    if params is None:
        return {}
    if not isinstance(params, dict):
        raise UsageError("params: expected a dict such as {'distance.mode': 'montecarlo'}")
    out = {}
    for key, value in params.items():
        if not isinstance(key, str):
            raise UsageError(f"params: key {key!r} is not a string 'ID.key'")
        out[key] = _param_text(key, value)
    return out


def _names(names, what):
    if names is None:
        return []
    if isinstance(names, str):
        names = [n for n in names.split(",") if n]
    names = list(names)
    if not all(isinstance(n, str) for n in names):
        raise UsageError(f"{what}: expected names (str)")
    return names


def _threads(threads):
    if not isinstance(threads, int) or isinstance(threads, bool) or threads < 0:
        raise UsageError(f"threads must be an int >= 0 (0: every core), got {threads!r}")
    return threads


def load(path, params=None, threads=0, progress=None) -> Mesh:
    """Loads a mesh from a file (PLY, OFF, OBJ, STL, VRML, Inventor; ``.gz`` too) or a
    generator URI (``gen:torus?minor=0.2``). Reader parameters go in ``params``."""
    return _meshdiff._load(_os.fspath(path), _params(params), _threads(threads), progress)


def save(mesh: Mesh, path, params=None) -> None:
    """Writes ``mesh`` with the writer for the extension of ``path``, whole or not at all
    (a temporary file, then a rename). PLY keeps every field; ``.gz`` is gzipped."""
    if not isinstance(mesh, Mesh):
        raise UsageError("save: expected a meshdiff.Mesh")
    _meshdiff._save(mesh, _os.fspath(path), _params(params))


def compare(base, other, metrics=None, params=None, both_directions=False, seed=None,
            threads=0, progress=None, *, bins=64, stats_exclude=None,
            overflow_threshold=3.4e10, keep_fields=True) -> Report:
    """BASE against OTHER: the paper's comparison, the run of ``meshdiff compare``.

    base, other: Meshes or paths / URIs (loaded as by ``meshdiff compare``).
    metrics: names or ids (list, or a comma-separated str); None runs the default set.
    params: {"ID.key": value} for the metrics (and readers), as ``--set ID.key=value``.
    both_directions: also OTHER against BASE (``Report.reverse``).
    seed: seed of every random sampling (None: 0, the command line's default).
    threads: 0 uses every core; the numbers are the same at any count.
    progress: None or a callable (fraction, message); returning False cancels.
    bins, stats_exclude, overflow_threshold: as --bins, --stats-exclude, --overflow-threshold.
    keep_fields: False frees each field once its statistics are taken (``Report.fields`` and
    ``Report.stats`` are then empty; ``Report.metrics`` has every number): the memory of
    ``meshdiff compare --report``, for large scans.

    Returns a Report: ``fields`` (numpy per BASE vertex), ``stats``, ``hausdorff``,
    ``metrics``, ``to_json()`` (the text of ``--report``), ``to_csv()`` (of ``--csv``).
    """
    seed = 0 if seed is None else seed
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise UsageError(f"seed must be an int >= 0, got {seed!r}")
    return _meshdiff._compare(base, other, _names(metrics, "metrics"), _params(params),
                              bool(both_directions), seed, _threads(threads), int(bins),
                              _names(stats_exclude, "stats_exclude"),
                              float(overflow_threshold), bool(keep_fields), progress)


def simplify(mesh, method="quadric", *, faces=None, ratio=None, max_error=None, params=None,
             progress=None):
    """Runs one simplifier (HMR method) on ``mesh`` (a Mesh or a path).

    Give exactly one target: ``faces`` (a count), ``ratio`` (of the input's faces, in (0, 1])
    or ``max_error`` (mesh units, or a str such as "0.5%diag").
    Returns (Mesh, info): info holds the method's reported error, time_s, warnings, the
    target, the input and output counts and ``vertex_origin`` (input vertex of each output
    vertex, where the method keeps them).
    """
    targets = [(k, v) for k, v in (("faces", faces), ("ratio", ratio), ("max_error", max_error))
               if v is not None]
    if len(targets) != 1:
        raise UsageError("simplify: give exactly one of faces=, ratio= or max_error=")
    kind, value = targets[0]
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if not (number or (kind == "max_error" and isinstance(value, str))):
        raise UsageError(f"{kind}: expected a number, got {value!r}")
    if kind == "faces" and not float(value).is_integer():
        raise UsageError(f"faces must be a whole number, got {value!r}")
    return _meshdiff._simplify(mesh, method, kind, value, _params(params), progress)


def render(mesh, field=None, mapping=None, params=None, size=(1024, 768), view=(30, 20),
           shading="smooth"):
    """A picture of ``mesh`` (a Mesh, a path, or a Report: its BASE), headless (EGL), as a
    (height, width, 4) uint8 numpy array.

    field: None (the mesh's own colours, or grey), the name of a field of the mesh (of the
    Report's fields for a Report), or an array of one value per vertex.
    mapping: a mapping plugin; None is rainbow, or coolwarm for a signed field (as the
    command line). A colour bar is drawn beside a field.
    size: (width, height) in pixels; view: (azimuth, elevation) in degrees;
    shading: flat, smooth, wireframe or wireframe-shaded.
    """
    if isinstance(mesh, Report):
        report, mesh = mesh, mesh.base
        if isinstance(field, str) and field in report.fields:
            field = (field, report.fields[field])
    elif not isinstance(mesh, Mesh):
        mesh = load(mesh)
    if isinstance(field, tuple) and len(field) != 2:
        raise UsageError("field: a tuple must be (name, values)")
    if field is not None and not isinstance(field, (str, tuple)):
        field = ("field", field)  # an array: its colour bar is labelled "field"
    try:
        width, height = (int(v) for v in size)
        azimuth, elevation = (float(v) for v in view)
    except (TypeError, ValueError):
        raise UsageError("size must be (width, height) and view (azimuth, elevation)") from None
    return _meshdiff._render(mesh, field, mapping or "", _params(params), width, height,
                             azimuth, elevation, shading)


def write_png(path, image) -> None:
    """Writes a (height, width, 3 or 4) uint8 array (``render``'s result) as PNG, atomically."""
    _meshdiff._write_png(_os.fspath(path), image)


def _cell(text):
    if text == "":
        return None
    for convert in (int, float):
        try:
            return convert(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text, text)


def study(spec, out, threads=0, quiet=True, progress=None):
    """A study (``meshdiff study``): datasets x methods x levels x metrics, cached in
    ``out/cache``, with results.csv, tables.md, the figures and index.html in ``out``.

    spec: the SPEC.json as a dict (relative mesh paths then resolve from the working
    folder), or its path. Returns the rows of results.csv as dicts (numbers as int or float).
    """
    if isinstance(spec, dict):
        text, spec_path = _json.dumps(spec), "<dict>"
    else:
        text, spec_path = None, _os.fspath(spec)
    csv_text = _meshdiff._study(text, spec_path, _os.fspath(out), _threads(threads),
                                bool(quiet), progress)
    return [{k: _cell(v) for k, v in row.items()}
            for row in _csv.DictReader(_io.StringIO(csv_text))]


def plugins(kind=None):
    """Every loaded component (reader, writer, metric, mapping, simplifier) as a dict: id,
    kind, name, version, description, file, source and ``params`` (its ParamSpecs)."""
    items = _meshdiff._plugins()
    return [p for p in items if kind is None or p["kind"] == kind]


def load_plugins(directory):
    """Loads every plugin library of ``directory``; returns the ids it added. A library that
    cannot be used raises PluginLoadError (the others stay loaded)."""
    added = _meshdiff._load_plugins(_os.fspath(directory))
    _refresh_docs()
    return added


def _from_meshio(m):
    """A Mesh from a meshio.Mesh: its triangle cells, and point_data as fields."""
    import numpy as np
    tris = [c.data for c in m.cells if c.type == "triangle"]
    if not tris:
        raise InputError("meshio mesh: no triangle cells")
    fields = {k: v for k, v in m.point_data.items() if getattr(v, "ndim", 0) == 1}
    return Mesh(m.points, np.concatenate(tris), fields=fields)


def _to_meshio(self):
    """This mesh as a meshio.Mesh (triangle cells; per-vertex fields as point_data)."""
    import meshio
    return meshio.Mesh(self.V, [("triangle", self.F)],
                       point_data={k: v for k, v in self.fields.items()})


Mesh.from_meshio = staticmethod(_from_meshio)
Mesh.to_meshio = _to_meshio


def _spec_line(name, s):
    rng = ""
    if s["min"] is not None or s["max"] is not None:
        rng = f" in [{s['min']}, {s['max']}]"
    choices = f" one of {', '.join(s['choices'])}" if s["choices"] else ""
    unit = f" ({s['unit']})" if s["unit"] not in ("", "none") else ""
    return (f"        {name}.{s['key']} = {s['default']!r}: {s['type']}{rng}{choices}{unit}. "
            f"{s['help']}\n")


def _components_doc(kind, heading):
    text = f"\n{heading}\n"
    for p in plugins(kind):
        text += f"    {p['name']} ({p['id']} {p['version']}): {p['display_name']}\n"
        for s in p["params"]:
            text += _spec_line(p["name"], s)
    return text


_DOCS = {f: f.__doc__ for f in (compare, simplify, render, load)}


def _refresh_docs():
    """Appends every loaded plugin's parameters (from its ParamSpecs) to the docstrings."""
    compare.__doc__ = _DOCS[compare] + _components_doc(
        "metric", "Metrics and their params keys (name.key = default):")
    simplify.__doc__ = _DOCS[simplify] + _components_doc(
        "simplifier", "Methods and their params keys (name.key = default):")
    render.__doc__ = _DOCS[render] + _components_doc(
        "mapping", "Mappings and their params keys (name.key = default):")
    load.__doc__ = _DOCS[load] + _components_doc(
        "reader", "Readers and their params keys (name.key = default):")


_refresh_docs()
