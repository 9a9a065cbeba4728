#!/usr/bin/env python3
"""Generates the C++ tables of core/catalog/catalog.hpp from the tab-separated descriptions.

    generate_catalog.py params <params.tsv> <out.hpp>
    generate_catalog.py log <log_vars.tsv> <out.hpp>

The format is described in docs/parameters.md: '#' lines are comments, the first other line names
the columns, every further line is one entry. The script refuses what the flight stack could not
carry (unknown types, duplicate or over-long names, limits that do not hold the default) so a
mistake fails the build instead of reaching a vehicle. The output is rewritten only when it
changes, so touching the description without changing it rebuilds nothing.
"""
import math
import os
import struct
import sys

PARAM_COLUMNS = ["group", "name", "type", "unit", "min", "max", "default", "access", "in_flight",
                 "description"]
LOG_COLUMNS = ["group", "name", "type", "unit", "description"]
PARAM_TYPES = {"float": "Float", "uint8": "Uint8", "bool": "Bool", "int32": "Int32"}
LOG_TYPES = {"float": "Float"}
# The CRTP TOC carries group and name of one entry in one packet (docs/crtp.md).
MAX_NAME_CHARS = 24


class DescriptionError(Exception):
    pass


def read_rows(path, columns):
    """(line number, {column: text}) for every entry line of a description file."""
    header = None
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, start=1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            cells = line.split("\t")
            if header is None:
                if cells != columns:
                    raise DescriptionError("%s:%d: the columns must be %s" % (path, number, columns))
                header = cells
                continue
            if len(cells) != len(columns):
                raise DescriptionError("%s:%d: %d columns, expected %d" % (path, number, len(cells),
                                                                           len(columns)))
            rows.append((number, dict(zip(columns, cells))))
    if header is None:
        raise DescriptionError("%s: no header line" % path)
    return rows


def as_float32(text, where):
    """The C++ float literal of a number, checked to be finite and exactly what float holds."""
    try:
        value = float(text)
    except ValueError:
        raise DescriptionError("%s: %r is not a number" % (where, text))
    if not math.isfinite(value):
        raise DescriptionError("%s: %r is not finite" % (where, text))
    single = struct.unpack("f", struct.pack("f", value))[0]
    literal = text if any(c in text for c in ".eE") else text + ".0"
    return single, literal + "f"


def c_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def check_name(row, where, seen):
    full = row["group"] + "." + row["name"]
    for part in ("group", "name"):
        if not row[part] or not all(c.isalnum() or c == "_" for c in row[part]):
            raise DescriptionError("%s: %s %r must be letters, digits or _" % (where, part,
                                                                               row[part]))
    if len(row["group"]) + len(row["name"]) > MAX_NAME_CHARS:
        raise DescriptionError("%s: %s is longer than %d characters" % (where, full,
                                                                        MAX_NAME_CHARS))
    if full in seen:
        raise DescriptionError("%s: %s already on line %d" % (where, full, seen[full]))
    seen[full] = where


def in_flight_fields(text, where):
    words = text.split()
    if words == ["ground"]:
        return "InFlight::GroundOnly", "1.0f", "1.0f"
    if words == ["free"]:
        return "InFlight::Free", "1.0f", "1.0f"
    if len(words) == 3 and words[0] == "band":
        lo, lo_literal = as_float32(words[1], where)
        hi, hi_literal = as_float32(words[2], where)
        if not 0.0 < lo <= 1.0 <= hi:
            raise DescriptionError("%s: a band must hold the preset value (0 < lo <= 1 <= hi)"
                                   % where)
        return "InFlight::Banded", lo_literal, hi_literal
    raise DescriptionError("%s: in_flight is 'ground', 'free' or 'band <lo> <hi>', not %r"
                           % (where, text))


def param_entry(path, number, row, seen):
    where = "%s:%d" % (path, number)
    check_name(row, where, seen)
    if row["type"] not in PARAM_TYPES:
        raise DescriptionError("%s: type %r is not one of %s" % (where, row["type"],
                                                                 sorted(PARAM_TYPES)))
    lo, lo_literal = as_float32(row["min"], where)
    hi, hi_literal = as_float32(row["max"], where)
    default, default_literal = as_float32(row["default"], where)
    if not lo <= default <= hi:
        raise DescriptionError("%s: default %s outside [%s, %s]" % (where, row["default"],
                                                                    row["min"], row["max"]))
    if row["type"] != "float" and any(v != math.floor(v) for v in (lo, hi, default)):
        raise DescriptionError("%s: an integer type needs integer limits and default" % where)
    if row["access"] not in ("rw", "ro"):
        raise DescriptionError("%s: access is 'rw' or 'ro', not %r" % (where, row["access"]))
    in_flight, band_lo, band_hi = in_flight_fields(row["in_flight"], where)
    if in_flight == "InFlight::Banded" and row["type"] != "float":
        raise DescriptionError("%s: only a float parameter can have a band" % where)
    fields = [c_string(row["group"]), c_string(row["name"]), "ValueType::" + PARAM_TYPES[row["type"]],
              c_string(row["unit"]), lo_literal, hi_literal, default_literal,
              "true" if row["access"] == "ro" else "false", in_flight, band_lo, band_hi,
              c_string(row["description"])]
    return "    {" + ", ".join(fields) + "},"


def log_entry(path, number, row, seen):
    where = "%s:%d" % (path, number)
    check_name(row, where, seen)
    if row["type"] not in LOG_TYPES:
        raise DescriptionError("%s: log type %r is not one of %s" % (where, row["type"],
                                                                     sorted(LOG_TYPES)))
    fields = [c_string(row["group"]), c_string(row["name"]), "ValueType::" + LOG_TYPES[row["type"]],
              c_string(row["unit"]), c_string(row["description"])]
    return "    {" + ", ".join(fields) + "},"


def render(kind, source_name, entries):
    array, spec = ("kParamSpecs", "ParamSpec") if kind == "params" else ("kLogVarSpecs",
                                                                         "LogVarSpec")
    lines = ["// Generated by core/catalog/generate_catalog.py from core/catalog/%s; do not edit."
             % source_name,
             "// Included by core/catalog/catalog.hpp, which declares the types.",
             "#pragma once",
             "",
             '#include "core/catalog/spec.hpp"',
             "",
             "namespace ns::catalog {",
             "",
             "inline constexpr %s %s[] = {" % (spec, array)]
    lines += entries
    lines += ["};", "", "}  // namespace ns::catalog", ""]
    return "\n".join(lines)


def write_if_changed(path, text):
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except FileNotFoundError:
        pass
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv):
    if len(argv) != 4 or argv[1] not in ("params", "log"):
        print(__doc__, file=sys.stderr)
        return 2
    kind, source, output = argv[1], argv[2], argv[3]
    columns, make_entry = (PARAM_COLUMNS, param_entry) if kind == "params" else (LOG_COLUMNS,
                                                                                 log_entry)
    try:
        seen = {}
        entries = [make_entry(source, n, row, seen) for n, row in read_rows(source, columns)]
        if not entries:
            raise DescriptionError("%s: no entries" % source)
    except DescriptionError as e:
        print("generate_catalog: %s" % e, file=sys.stderr)
        return 1
    write_if_changed(output, render(kind, os.path.basename(source), entries))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
