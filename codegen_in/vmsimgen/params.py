"""Parameter files: every value has a unit, a description and a source with a tag.

Format (YAML):

    model: vehicle
    description: one line
    parameters:
      chassis_mass_kg:
        value: 10000.0
        unit: kg
        description: sprung chassis mass
        source: "[A] between the MAN 5t and 10t chassis of physics.md 1.8"
      ...

Tags (from the design documents): [S] read in a cited source, [D] derived, [V] checked by running,
[A] assumption, [K] standard knowledge, [R] reconstruction. [A] and [R] values are labelled as such
wherever they are used; the generator carries the source text into the generated signal tables.
"""

import math
import re

import yaml

TAGS = ("[S]", "[D]", "[V]", "[A]", "[K]", "[R]")
_NAME = re.compile(r"^[a-z][A-Za-z0-9_]*$")
_REQUIRED = ("value", "unit", "description", "source")


class ParamError(Exception):
    pass


class Param:
    def __init__(self, name, value, unit, description, source):
        self.name = name
        self.value = value
        self.unit = unit
        self.description = description
        self.source = source

    @property
    def tag(self):
        for t in TAGS:
            if self.source.startswith(t):
                return t
        return ""


class _LineLoader(yaml.SafeLoader):
    pass


def _construct_mapping(loader, node):
    mapping, lines = {}, {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node)
        if key in mapping:
            raise ParamError(f"line {key_node.start_mark.line + 1}: duplicate key '{key}'")
        mapping[key] = loader.construct_object(value_node, deep=True)
        lines[key] = key_node.start_mark.line + 1
    mapping["__lines__"] = lines
    return mapping


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def load(path):
    """Load and validate a parameter file; errors name the file, line and key."""
    with open(path, encoding="utf-8") as f:
        try:
            doc = yaml.load(f, Loader=_LineLoader)
        except (yaml.YAMLError, ParamError) as e:
            raise ParamError(f"{path}: {e}") from None
    if not isinstance(doc, dict) or "parameters" not in doc:
        raise ParamError(f"{path}: expected a mapping with a 'parameters' key")
    out = []
    lines = doc["parameters"].get("__lines__", {}) if isinstance(doc["parameters"], dict) else {}
    if not isinstance(doc["parameters"], dict):
        raise ParamError(f"{path}: 'parameters' must be a mapping of names to parameters")
    for name, spec in doc["parameters"].items():
        if name == "__lines__":
            continue
        where = f"{path}:{lines.get(name, '?')}: parameters.{name}"
        if not _NAME.match(name):
            raise ParamError(f"{where}: name must be snake_case (starting lower-case) with a unit suffix")
        if not isinstance(spec, dict):
            raise ParamError(f"{where}: expected a mapping with {', '.join(_REQUIRED)}")
        for key in spec:
            if key != "__lines__" and key not in _REQUIRED:
                raise ParamError(f"{where}: unknown key '{key}' (allowed: {', '.join(_REQUIRED)})")
        for key in _REQUIRED:
            if key not in spec:
                raise ParamError(f"{where}: missing '{key}'")
        value = spec["value"]
        if isinstance(value, str):
            # PyYAML (YAML 1.1) reads 1.0e7 without an exponent sign as a string
            try:
                value = float(value)
            except ValueError:
                pass
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ParamError(f"{where}.value: expected a finite number, got {value!r}")
        for key in ("unit", "description", "source"):
            if not isinstance(spec[key], str) or not spec[key].strip():
                raise ParamError(f"{where}.{key}: expected a non-empty string")
        if not spec["source"].startswith(TAGS):
            raise ParamError(f"{where}.source: must start with one of {' '.join(TAGS)}, got {spec['source']!r}")
        out.append(Param(name, float(value), spec["unit"], spec["description"], spec["source"]))
    return doc.get("description", ""), out
