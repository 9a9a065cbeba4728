#!/usr/bin/env python3
"""Checks every #include and every target_link_libraries against docs/design.md.

docs/design.md holds two tables between HTML comment markers: the units (folder, allowed
dependencies, allowed Qt level, library) and the known deviations. This script reads both, walks
the source tree and reports each edge that breaks the rules, each listed deviation that no longer
exists, and any heap, exception, RTTI or double use in core/. Exit status 0 when clean, 1 with one
line per finding otherwise. `--self-test` runs the checker on small synthetic trees and checks that
it catches what it should.
"""
import argparse
import os
import re
import sys
import tempfile

SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".c", ".cc")
SKIPPED_TOP = ("build", "tests", ".git", ".ci", "translations", "resources", "docs", "scripts")
QT_INCLUDE_ROOTS = ("/usr/include/x86_64-linux-gnu/qt6", "/usr/include/qt6", "/usr/include/aarch64-linux-gnu/qt6")
CORE_FORBIDDEN = [
    (re.compile(r"\bdouble\b"), "double"),
    (re.compile(r"\bthrow\b"), "throw"),
    (re.compile(r"\btry\b"), "try"),
    (re.compile(r"\bnew\b"), "new"),
    (re.compile(r"\bmalloc\b"), "malloc"),
    (re.compile(r"std::vector\b"), "std::vector"),
    (re.compile(r"std::string\b"), "std::string"),
    (re.compile(r"\bdynamic_cast\b"), "dynamic_cast"),
    (re.compile(r"\btypeid\b"), "typeid"),
]
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
LINK_RE = re.compile(r"target_link_libraries\s*\(\s*([^\s)]+)(.*?)\)", re.S)
DEFINE_RE = re.compile(r"add_(?:library|executable)\s*\(\s*([^\s)]+)")


def table_rows(text, marker):
    """The rows of the markdown table between <!-- marker:begin --> and <!-- marker:end -->."""
    m = re.search(r"<!-- %s:begin -->(.*?)<!-- %s:end -->" % (marker, marker), text, re.S)
    if not m:
        raise SystemExit("docs/design.md: no %s table" % marker)
    rows = []
    for line in m.group(1).strip().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if not cells or set(cells[0]) <= set("-: ") or cells[0] in ("unit", "from"):
            continue
        rows.append(cells)
    return rows


def plain(cell):
    return cell.replace("`", "").strip()


def parse_design(path):
    text = open(path, encoding="utf-8").read()
    units = {}
    for cells in table_rows(text, "units"):
        name, folder, deps, qt = plain(cells[0]), plain(cells[1]), plain(cells[2]), plain(cells[3])
        allowed = set() if deps in ("—", "-", "") else {d.strip() for d in deps.split(",")}
        units[name] = {"folder": folder.rstrip("/") + "/", "deps": allowed, "qt": qt}
    for name, u in units.items():
        unknown = u["deps"] - set(units)
        if unknown:
            raise SystemExit("docs/design.md: unit %s depends on unknown %s" % (name, sorted(unknown)))
    deviations = {(plain(c[0]), plain(c[1])) for c in table_rows(text, "deviations")}
    return units, deviations


def unit_of(units, rel_path):
    best = None
    for name, u in units.items():
        if rel_path.startswith(u["folder"]) and (best is None or len(u["folder"]) > len(units[best]["folder"])):
            best = name
    return best


def source_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root)
        top = rel_dir.split(os.sep)[0]
        if top in SKIPPED_TOP or top.startswith("build"):
            dirnames[:] = []
            continue
        for f in filenames:
            yield os.path.normpath(os.path.join(rel_dir, f)).replace(os.sep, "/")


def resolve_quoted(root, rel_file, target):
    candidates = [target, os.path.join(os.path.dirname(rel_file), target),
                  os.path.join("app/sim/include", target)]
    for c in candidates:
        c = os.path.normpath(c).replace(os.sep, "/")
        if os.path.isfile(os.path.join(root, c)):
            return c
    return None


def qt_module(header):
    first = header.split("/")[0]
    if first.startswith("Qt") and "/" in header:
        return first
    for base in QT_INCLUDE_ROOTS:
        if not os.path.isdir(base):
            continue
        for module in sorted(os.listdir(base)):
            if os.path.isfile(os.path.join(base, module, header)):
                return module
    return "Qt?"


def is_qt_header(header):
    return re.match(r"Q[A-Z]|Qt[A-Z]", header) is not None


def strip_comments_and_strings(code):
    pattern = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)
    return pattern.sub(lambda m: "\n" * m.group(0).count("\n"), code)


class Findings:
    def __init__(self):
        self.lines = []
        self.edges = {}  # (from, to) -> first place seen

    def add(self, text):
        self.lines.append(text)

    def edge(self, src, dst, where):
        self.edges.setdefault((src, dst), where)


def check_includes(root, units, findings):
    for rel in source_files(root):
        if not rel.endswith(SOURCE_SUFFIXES):
            continue
        src_unit = unit_of(units, rel)
        if src_unit is None:
            continue
        code = open(os.path.join(root, rel), encoding="utf-8", errors="replace").read()
        for m in INCLUDE_RE.finditer(code):
            line = code.count("\n", 0, m.start()) + 1
            kind, target = m.group(1), m.group(2)
            if kind == '"':
                resolved = resolve_quoted(root, rel, target)
                dst_unit = unit_of(units, resolved) if resolved else None
                if dst_unit and dst_unit != src_unit and dst_unit not in units[src_unit]["deps"]:
                    findings.edge(src_unit, dst_unit, "%s:%d includes %s" % (rel, line, target))
            elif is_qt_header(target):
                level = units[src_unit]["qt"]
                module = qt_module(target)
                if level == "none" or (level == "core" and module != "QtCore"):
                    findings.add("%s:%d: %s may not include <%s> (%s; unit %s allows Qt %s)"
                                 % (rel, line, src_unit, target, module, src_unit, level))
        if src_unit == "core":
            check_core_purity(rel, code, findings)


def check_core_purity(rel, code, findings):
    stripped = strip_comments_and_strings(code)
    for number, text in enumerate(stripped.splitlines(), start=1):
        if text.lstrip().startswith("#"):
            continue
        for regex, what in CORE_FORBIDDEN:
            if regex.search(text):
                findings.add("%s:%d: core may not use %s" % (rel, number, what))


def cmake_files(root):
    for rel in source_files(root):
        if os.path.basename(rel) == "CMakeLists.txt":
            yield rel


def check_links(root, units, findings):
    defined = {}
    texts = {}
    for rel in cmake_files(root):
        text = open(os.path.join(root, rel), encoding="utf-8").read()
        text = re.sub(r"#[^\n]*", "", text)
        texts[rel] = text
        for m in DEFINE_RE.finditer(text):
            if "${" not in m.group(1):
                defined[m.group(1)] = unit_of(units, rel)
    for rel, text in texts.items():
        for m in LINK_RE.finditer(text):
            src_unit = defined.get(m.group(1))
            if src_unit is None:
                continue
            for token in m.group(2).split():
                dst_unit = defined.get(token)
                if dst_unit and dst_unit != src_unit and dst_unit not in units[src_unit]["deps"]:
                    findings.edge(src_unit, dst_unit, "%s: %s links %s" % (rel, m.group(1), token))


def run_check(root, out=sys.stdout):
    units, deviations = parse_design(os.path.join(root, "docs/design.md"))
    findings = Findings()
    check_includes(root, units, findings)
    check_links(root, units, findings)
    for (src, dst), where in sorted(findings.edges.items()):
        if (src, dst) not in deviations:
            findings.add("%s: %s may not depend on %s (docs/design.md)" % (where, src, dst))
    for src, dst in sorted(deviations - set(findings.edges)):
        findings.add("docs/design.md: deviation %s -> %s is listed but no longer exists; remove it"
                     % (src, dst))
    for line in findings.lines:
        print(line, file=out)
    print("check_dependencies: %d units, %d findings" % (len(units), len(findings.lines)), file=out)
    return 1 if findings.lines else 0


SELF_TEST_DESIGN = """
<!-- units:begin -->
| unit | folder | may depend on | qt | library |
| --- | --- | --- | --- | --- |
| core | `core/` | — | none | `ns_core` |
| radio | `radio/` | core | core | `ns_radio` |
<!-- units:end -->
<!-- deviations:begin -->
| from | to | where | why |
| --- | --- | --- | --- |
%s
<!-- deviations:end -->
"""


def write_tree(root, files, deviation_row=""):
    os.makedirs(os.path.join(root, "docs"), exist_ok=True)
    with open(os.path.join(root, "docs/design.md"), "w") as f:
        f.write(SELF_TEST_DESIGN % deviation_row)
    for rel, text in files.items():
        os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
        with open(os.path.join(root, rel), "w") as f:
            f.write(text)


def expect(files, deviation_row, wanted_substrings, expected_status):
    with tempfile.TemporaryDirectory() as root:
        write_tree(root, files, deviation_row)

        class Capture:
            text = ""

            def write(self, s):
                Capture.text += s

        status = run_check(root, Capture())
        ok = status == expected_status and all(s in Capture.text for s in wanted_substrings)
        if not ok:
            print("self-test failed: status %d, output:\n%s" % (status, Capture.text))
        return ok


def self_test():
    clean = {"core/a.hpp": "#pragma once\n#include <cstdint>\n// double in a comment is fine\n",
             "radio/b.cpp": '#include "core/a.hpp"\n#include <QString>\n'}
    upward = dict(clean, **{"core/c.cpp": '#include "radio/b.cpp"\n'})
    heap = dict(clean, **{"core/d.cpp": "float* p = new float[3];\ndouble x = 1;\n"})
    qt_gui = dict(clean, **{"radio/e.cpp": "#include <QWidget>\n"})
    link = dict(clean, **{"core/CMakeLists.txt": "add_library(ns_core STATIC a.cpp)\ntarget_link_libraries(ns_core PUBLIC ns_radio)\n",
                          "radio/CMakeLists.txt": "add_library(ns_radio STATIC b.cpp)\n"})
    row = "| core | radio | core/c.cpp | test |"
    results = [
        expect(clean, "", ["0 findings"], 0),
        expect(upward, "", ["core may not depend on radio"], 1),
        expect(upward, row, ["0 findings"], 0),
        expect(clean, row, ["no longer exists"], 1),
        expect(heap, "", ["core may not use new", "core may not use double"], 1),
        expect(link, "", ["ns_core links ns_radio"], 1),
    ]
    if os.path.isdir(QT_INCLUDE_ROOTS[0]):
        results.append(expect(qt_gui, "", ["may not include <QWidget>"], 1))
    passed = sum(results)
    print("%d passed, %d failed" % (passed, len(results) - passed))
    return 0 if all(results) else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    return run_check(os.path.abspath(args.root))


if __name__ == "__main__":
    sys.exit(main())
