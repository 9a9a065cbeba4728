#!/usr/bin/env python3
"""Checks that no function in the project's sources is longer than docs/design.md allows.

The rule (docs/design.md, "Function length"): a function body is at most 80 lines and a lambda at
most 50, outside tests/ and generated tables. A function that must be longer is listed in the
table between <!-- long-functions:begin --> and <!-- long-functions:end --> with the reason; the
checker fails on an unlisted long function and on a listed one that is no longer long (so the
table never excuses what was fixed). Exit status 0 when clean, 1 with one line per finding.

The scanner is a brace matcher over the source with comments, string and character literals and
preprocessor lines blanked out. At namespace or class scope a brace whose header ends in a
parameter list (plus qualifiers, a trailing return type or a constructor's initialiser list) opens
a function; anywhere, `] (…) {` or `] {` opens a lambda. That is enough for this code base, which
is clang-formatted; `--self-test` runs it on small synthetic sources.
"""
import argparse
import os
import re
import sys
import tempfile

FUNCTION_LIMIT = 80
LAMBDA_LIMIT = 50
SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".cc", ".c")
SKIPPED_TOP = ("build", "tests", ".git", ".ci", "translations", "resources", "docs", "scripts")
QUALIFIERS = {"const", "noexcept", "override", "final", "mutable", "volatile", "&", "&&"}
SCOPE_WORDS = ("namespace", "class", "struct", "union", "enum", "extern")


def blank_noise(text):
    """The text with comments, literals and preprocessor lines replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in " \t":
            out.append(c)
            i += 1
            continue
        if line_start and c == "#":
            while i < n and text[i] != "\n":  # a directive, with its continuation lines
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        line_start = c == "\n"
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        raw = re.match(r'R"([^(\s]*)\(', text[i:i + 20])
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + raw.group(1) + '"', i)
            end = n if end < 0 else end + len(raw.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        if c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):  # 1'000 separators
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
            continue
        out.append(c)
        i += 1
    return "".join(out)


def is_lambda_header(header):
    return re.search(r"\]\s*(\([^;{}]*\))?\s*(mutable|constexpr|noexcept|->[^;{}=]*|\s)*$", header) is not None


def ends_like_signature(header):
    """True when the text before a brace ends like a function declarator."""
    h = header.strip()
    if not h or "(" not in h:
        return False
    if re.match(r"(template\s*<.*>\s*)?(%s)\b" % "|".join(SCOPE_WORDS), h, re.S):
        return False
    if h.startswith("=") or re.search(r"=\s*$", h) or re.search(r"\breturn\b", h):
        return False
    if re.search(r"\)\s*(const\s*)?(noexcept\s*(\([^)]*\))?\s*)?:\s*[^:]", h):  # initialiser list
        return h.endswith(")") or h.endswith("}")  # else a member's own braces come next
    close = h.rfind(")")
    tail = h[close + 1:].strip()
    if close < 0:
        return False
    if tail.startswith("->") or tail.startswith("requires"):
        return "=" not in tail
    words = re.findall(r"&&|&|[A-Za-z_]\w*", tail)
    return all(w in QUALIFIERS for w in words) and not re.search(r"[=,;]", tail)


def function_name(header):
    h = " ".join(header.split())
    m = re.search(r"((?:[A-Za-z_~]\w*\s*::\s*)*(?:operator\s*[^\s(]+|~?[A-Za-z_]\w*))\s*\(", h)
    return re.sub(r"\s+", "", m.group(1)) if m else "?"


def scan(text):
    """[(kind, name, first_line, lines)] for every function and lambda body in `text`."""
    clean = blank_noise(text)
    found = []
    # Each frame: (kind, open line, name); kinds: scope, function, lambda, block, init, data.
    stack = [("scope", 0, "")]
    header_start = 0
    line = 1
    for i, c in enumerate(clean):
        if c == "\n":
            line += 1
        elif c == ";":
            if stack[-1][0] in ("scope", "class"):
                header_start = i + 1
        elif c == "{":
            header = clean[header_start:i]
            parent = stack[-1][0]
            if is_lambda_header(header[-200:]):
                kind = "lambda"
            elif parent in ("scope", "class"):
                h = header.strip()
                if re.match(r"(template\s*<.*>\s*)?(namespace|extern)\b", h, re.S) or h == "":
                    kind = "scope"
                elif re.match(r"(template\s*<.*>\s*)?(class|struct|union)\b", h, re.S) and "(" not in h.split("{")[0]:
                    kind = "class"
                elif ends_like_signature(header):
                    kind = "function"
                elif re.search(r"\)\s*(const\s*)?:\s*[^;]*[\w>]\s*$", h, re.S):
                    kind = "init"  # a member's braces inside a constructor's initialiser list
                else:
                    kind = "data"
            else:
                kind = "block"
            stack.append((kind, line, function_name(header) if kind == "function" else "lambda"))
            if kind in ("scope", "class"):
                header_start = i + 1
        elif c == "}":
            if len(stack) == 1:
                continue
            kind, first, name = stack.pop()
            if kind in ("function", "lambda"):
                found.append((kind, name, first, line - first + 1))
            if kind in ("function", "scope", "class", "data") and stack[-1][0] in ("scope", "class"):
                header_start = i + 1
    return found


def source_files(root):
    for base, dirs, files in os.walk(root):
        rel = os.path.relpath(base, root)
        top = rel.split(os.sep)[0]
        if rel != "." and (top in SKIPPED_TOP or top.startswith("build") or top.startswith(".")):
            dirs[:] = []
            continue
        for f in sorted(files):
            if f.endswith(SOURCE_SUFFIXES):
                yield os.path.join(rel, f) if rel != "." else f


def excused(design_text):
    m = re.search(r"<!-- long-functions:begin -->(.*?)<!-- long-functions:end -->", design_text, re.S)
    if not m:
        return {}
    rows = {}
    for row in m.group(1).strip().splitlines():
        cells = [c.strip().strip("`") for c in row.strip().strip("|").split("|")]
        if len(cells) >= 3 and cells[0] not in ("file", "") and not set(cells[0]) <= set("-: "):
            rows[(cells[0], cells[1])] = cells[2]
    return rows


def check(root):
    findings = []
    design = os.path.join(root, "docs", "design.md")
    allowed = excused(open(design, encoding="utf-8").read()) if os.path.exists(design) else {}
    seen_long = set()
    count = 0
    for rel in source_files(root):
        text = open(os.path.join(root, rel), encoding="utf-8", errors="replace").read()
        for kind, name, first, lines in scan(text):
            count += 1
            limit = FUNCTION_LIMIT if kind == "function" else LAMBDA_LIMIT
            if lines <= limit:
                continue
            key = (rel.replace(os.sep, "/"), name)
            seen_long.add(key)
            if key not in allowed:
                findings.append("%s:%d: %s %s is %d lines (limit %d; docs/design.md, Function length)"
                                % (key[0], first, kind, name, lines, limit))
    for key in sorted(set(allowed) - seen_long):
        findings.append("docs/design.md: %s %s is listed as long but is not (remove the row)" % key)
    return findings, count


def self_test():
    cases = [
        ("void f() {\n" + "x();\n" * 81 + "}\n", [("function", "f", 83)]),
        ("namespace a {\nint g(int x) const noexcept {\nreturn x;\n}\n}\n", [("function", "g", 3)]),
        ("Foo::Foo(int a) : a_(a), b_{a} {\n  c();\n}\n", [("function", "Foo::Foo", 3)]),
        ("struct S {\n  int x{3};\n  void h() { y(); }\n};\n", [("function", "h", 1)]),
        ("const int k[] = {1, 2};\nenum class E : int { A, B };\n", []),
        ("void f() {\n  auto l = [&](int v) {\n  return v;\n  };\n  if (x) {\n  }\n}\n",
         [("lambda", "lambda", 3), ("function", "f", 7)]),
        ("void f() {\n  // }\n  const char* s = \"{\";\n}\n", [("function", "f", 4)]),
        ("auto f() -> std::optional<int> {\nreturn {};\n}\n", [("function", "f", 3)]),
        ("#define M(x) { x }\nbool operator==(const A&, const A&) {\nreturn true;\n}\n",
         [("function", "operator==", 3)]),
    ]
    failed = 0
    for src, want in cases:
        got = [(k, n, l) for k, n, _, l in scan(src)]
        if got != want:
            failed += 1
            print("self-test: %r\n  got %r\n  want %r" % (src[:60], got, want))
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "docs"))
        os.makedirs(os.path.join(root, "core"))
        with open(os.path.join(root, "core", "a.cpp"), "w") as f:
            f.write("void big() {\n" + "x();\n" * 90 + "}\n")
        design = os.path.join(root, "docs", "design.md")
        for table, want in (("", 1), ("| `core/a.cpp` | `big` | a reason |\n", 0),
                            ("| `core/a.cpp` | `big` | r |\n| `core/a.cpp` | `small` | r |\n", 1)):
            with open(design, "w") as f:
                f.write("<!-- long-functions:begin -->\n| file | function | why |\n| --- | --- | --- |\n"
                        + table + "<!-- long-functions:end -->\n")
            got = len(check(root)[0])
            if got != want:
                failed += 1
                print("self-test: table %r gave %d findings, want %d" % (table, got, want))
    print("check_function_length self-test: %d failed" % failed)
    return 1 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    findings, count = check(os.path.abspath(args.root))
    for f in findings:
        print(f)
    print("check_function_length: %d functions and lambdas, %d findings" % (count, len(findings)))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
