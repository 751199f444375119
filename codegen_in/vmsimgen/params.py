"""Parameter files: every value has a unit, a description and a source with a tag.

Format (YAML):

    model: vehicle
    description: one line
    parameters:
      chassis_mass_kg:
        value: 10000.0
        unit: kg
        range: "> 0"
        description: sprung chassis mass
        source: "[A] between the MAN 5t and 10t chassis of physics.md 1.8"
      ...

Ranges (quoted, since YAML reads [ and > itself): "> a", ">= a", "< b", "<= b", or an interval
"[a, b]", "(a, b]", "[a, b)", "(a, b)" whose ends are numbers, -inf or inf (open at an infinite
end). Every parameter needs one and its default must lie in it; the generated code carries it
(ParamInfo::min_value ...) and the runtime refuses values outside it.

Tags (from the design documents): [S] read in a cited source, [D] derived, [V] checked by running,
[A] assumption, [K] standard knowledge, [R] reconstruction. [A] and [R] values are labelled as such
wherever they are used; the generator carries the source text into the generated signal tables.
"""

import math
import re

import yaml

TAGS = ("[S]", "[D]", "[V]", "[A]", "[K]", "[R]")
_NAME = re.compile(r"^[a-z][A-Za-z0-9_]*$")
_REQUIRED = ("value", "unit", "range", "description", "source")
_NUMBER = r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?|[-+]?inf"
_ONE_SIDED = re.compile(rf"^(>=|<=|>|<)\s*({_NUMBER})$")
_INTERVAL = re.compile(rf"^([\[(])\s*({_NUMBER})\s*,\s*({_NUMBER})\s*([\])])$")
RANGE_SYNTAX = '"> a", ">= a", "< b", "<= b", "[a, b]", "(a, b]", "[a, b)" or "(a, b)" (ends: numbers, -inf, inf)'


class ParamError(Exception):
    pass


class Range:
    """The values a parameter may take: lo..hi, each end included or not (infinite ends are open).
    lo_text and hi_text are the ends as written ("0", "1e-6", "inf"), for the docs."""

    def __init__(self, lo, lo_open, hi, hi_open, lo_text, hi_text):
        self.lo, self.lo_open, self.hi, self.hi_open = lo, lo_open, hi, hi_open
        self.lo_text, self.hi_text = lo_text, hi_text

    def admits(self, v):
        return (v > self.lo if self.lo_open else v >= self.lo) and (v < self.hi if self.hi_open else v <= self.hi)

    def text(self):
        """Interval notation: "(0, inf)", "[0, 1]", "[-3.1416, 3.1416]"."""
        return f"{'(' if self.lo_open else '['}{self.lo_text}, {self.hi_text}{')' if self.hi_open else ']'}"


def parse_range(text):
    """A Range from its text, or a ParamError saying what is wrong (without the location)."""
    if not isinstance(text, str):
        hint = " (quote it: YAML reads an unquoted [a, b] as a list)" if isinstance(text, list) else ""
        raise ParamError(f"expected a quoted string such as \"> 0\" or \"[0, 1]\", got {text!r}{hint}")
    t = text.strip()
    m = _ONE_SIDED.match(t)
    if m:
        op, num = m.groups()
        v = float(num)
        num = num.lstrip("+")
        if op in (">", ">="):
            lo, lo_open, hi, hi_open, lo_t, hi_t = v, op == ">", float("inf"), True, num, "inf"
        else:
            lo, lo_open, hi, hi_open, lo_t, hi_t = float("-inf"), True, v, op == "<", "-inf", num
    else:
        m = _INTERVAL.match(t)
        if not m:
            raise ParamError(f"cannot read {text!r}: write {RANGE_SYNTAX}")
        lb, lo_t, hi_t, rb = m.groups()
        lo_t, hi_t = lo_t.lstrip("+"), hi_t.lstrip("+")
        lo, hi, lo_open, hi_open = float(lo_t), float(hi_t), lb == "(", rb == ")"
    if lo == float("inf") or hi == float("-inf"):
        raise ParamError(f"{text!r}: an end at {'+' if lo == float('inf') else '-'}inf leaves no finite value")
    if (lo == float("-inf") and not lo_open) or (hi == float("inf") and not hi_open):
        raise ParamError(f"{text!r}: an infinite end is open: write ( or ) there")
    if not lo < hi:
        raise ParamError(f"{text!r}: the lower end must be below the upper end")
    return Range(lo, lo_open, hi, hi_open, lo_t, hi_t)


class Param:
    def __init__(self, name, value, unit, description, source, range_=None):
        self.name = name
        self.value = value
        self.unit = unit
        self.description = description
        self.source = source
        self.range = range_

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
        rwhere = f"{path}:{spec['__lines__'].get('range', '?')}: parameters.{name}.range"
        try:
            rng = parse_range(spec["range"])
        except ParamError as e:
            raise ParamError(f"{rwhere}: {e}") from None
        if not rng.admits(float(value)):
            raise ParamError(f"{rwhere}: the default value {float(value)!r} lies outside {rng.text()}")
        out.append(Param(name, float(value), spec["unit"], spec["description"], spec["source"], rng))
    return doc.get("description", ""), out
