#!/usr/bin/env python3
"""Fails when a visible string of the console is left untranslated (docs/translations.md).

complete: runs lupdate over the current sources into temporary copies of the .ts files (so a tr()
    added since the last `ninja ns_ui_lupdate` shows up as unfinished there) and checks every
    message of every language: a translation, not marked unfinished, every numerus form filled,
    the same %1..%99 / %n placeholders, the same &-accelerator count, the same leading/trailing
    whitespace and the same rich-text tags as the English source.
wrapped: a lint over the sources for user-visible literals that bypass tr(): QStringLiteral or a
    plain "..." literal with a word in it handed directly to setText, setWindowTitle, addAction,
    QMessageBox::warning, new QLabel(...) and the like. A line ending in `// i18n: none` is
    exempt (product names, units, file names).
self-test: the checker's own rules on small made-up files (each rule must catch its case).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

PLACEHOLDER = re.compile(r"%L?(\d{1,2}|n)")
ENTITY = re.compile(r"&(?:[a-zA-Z]+|#\d+);")
ACCELERATOR = re.compile(r"(?<!&)&(?![&\s])")
# Rich-text (HTML) tags only: "<channel>" in a URI pattern is a word the translation may translate.
TAG = re.compile(
    r"</?(a|b|big|br|center|code|div|em|font|h[1-6]|hr|i|img|li|nobr|ol|p|pre|s|small|span|"
    r"strong|sub|sup|table|td|th|tr|tt|u|ul)\b[^>]*>",
    re.IGNORECASE,
)


def placeholders(text):
    return sorted(set(PLACEHOLDER.findall(text)))


def accelerators(text):
    return len(ACCELERATOR.findall(ENTITY.sub("", text)))


def tags(text):
    return sorted(t.lower() for t in TAG.findall(text))


def edges(text):
    lead = re.match(r"\s*", text).group(0)
    trail = re.search(r"\s*$", text).group(0)
    return lead, trail


def check_pair(source, translation, numerus):
    """Problems of one translated form against its English source."""
    problems = []
    if not translation.strip():
        return ["empty translation"]
    src_ph = placeholders(source)
    if numerus and "n" not in src_ph:
        src_ph = sorted(set(src_ph) | {"n"})
    if placeholders(translation) != src_ph:
        problems.append(
            "placeholders %s in the source, %s in the translation"
            % (src_ph, placeholders(translation))
        )
    if accelerators(source) != accelerators(translation):
        problems.append(
            "%d &-accelerator(s) in the source, %d in the translation"
            % (accelerators(source), accelerators(translation))
        )
    if edges(source) != edges(translation):
        problems.append("leading/trailing whitespace differs from the source")
    if tags(source) != tags(translation):
        problems.append("rich-text tags differ from the source")
    return problems


def check_ts(path):
    """(number of live messages, list of problem lines) for one .ts file."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return 0, ["%s: not a readable .ts file: %s" % (path, e)]
    language = root.get("language", "?")
    count = 0
    problems = []
    for context in root.iter("context"):
        name = context.findtext("name", default="?")
        for message in context.iter("message"):
            source = message.findtext("source", default="")
            translation = message.find("translation")
            kind = translation.get("type", "") if translation is not None else ""
            if kind in ("vanished", "obsolete"):
                continue  # no longer in the code: lrelease leaves it out
            count += 1
            where = "%s [%s] %s %r" % (os.path.basename(path), language, name, source)
            if translation is None or kind == "unfinished":
                problems.append("%s: untranslated" % where)
                continue
            numerus = message.get("numerus") == "yes"
            if numerus:
                forms = [f.text or "" for f in translation.iter("numerusform")]
                if not forms:
                    problems.append("%s: no numerus forms" % where)
                for i, form in enumerate(forms):
                    for p in check_pair(source, form, True):
                        problems.append("%s: plural form %d: %s" % (where, i, p))
            else:
                for p in check_pair(source, translation.text or "", False):
                    problems.append("%s: %s" % (where, p))
    return count, problems


def run_lupdate(lupdate, root, source_dirs, ts_copy):
    tree = ET.parse(ts_copy).getroot()
    cmd = [lupdate, "-I", root, "-locations", "none", "-no-obsolete", "-source-language", "en",
           "-target-language", tree.get("language", "")]
    cmd += [os.path.join(root, d) for d in source_dirs]
    cmd += ["-ts", ts_copy]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("lupdate failed (%d):\n%s%s" % (done.returncode, done.stdout, done.stderr))


def complete(args):
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for ts in args.ts:
            copy = os.path.join(tmp, os.path.basename(ts))
            shutil.copyfile(ts, copy)
            run_lupdate(args.lupdate, args.root, args.sources, copy)
            count, problems = check_ts(copy)
            print("%s: %d strings, %d problems" % (os.path.basename(ts), count, len(problems)))
            if count < args.min_messages:
                problems.append(
                    "%s: only %d strings found in %s (expected at least %d): is lupdate "
                    "scanning the right folders?" % (ts, count, args.sources, args.min_messages)
                )
            failures += problems
    for f in failures:
        print(f)
    if failures:
        print("\n%d problem(s). Run `ninja ns_ui_lupdate` in the build folder, translate the "
              "new strings in translations/*.ts (Qt Linguist or by hand) and remove "
              "type=\"unfinished\"; docs/translations.md." % len(failures))
        return 1
    return 0


VISIBLE_CALLS = (
    r"setText|setWindowTitle|setToolTip|setStatusTip|setWhatsThis|setPlaceholderText|setTitle|"
    r"setLabelText|setInformativeText|setDetailedText|showMessage|addAction|addMenu|addTab|"
    r"insertTab|setTabText|addToolBar|setHorizontalHeaderLabels|setVerticalHeaderLabels|"
    r"setHeaderLabels|setHeaderLabel|setSpecialValueText|addRow|"
    r"QMessageBox::warning|QMessageBox::information|QMessageBox::critical|QMessageBox::question|"
    r"QFileDialog::getOpenFileName|QFileDialog::getSaveFileName|QInputDialog::getText|"
    r"QInputDialog::getDouble|QInputDialog::getInt|QInputDialog::getItem|"
    r"new QLabel|new QPushButton|new QCheckBox|new QRadioButton|new QGroupBox|new QAction|"
    r"new QDockWidget|new QMenu|new QMessageBox"
)
CALL = re.compile(r"(?<![\w:])(?:%s)\s*\(" % VISIBLE_CALLS)
# A literal handed straight to the call: QStringLiteral("..."), QString("..."), u"..."_s or "...".
LITERAL = re.compile(r'^\s*(?:QStringLiteral|QString|QLatin1String|QString::fromUtf8)?\s*\(?\s*"((?:[^"\\]|\\.)*)"')
WORD = re.compile(r"[A-Za-z]{3,}")


def split_args(text, start):
    """(offset, text) of the top-level arguments of the call whose '(' is at text[start - 1]."""
    depth, i, arg_start, out = 1, start, start, []
    while i < len(text) and depth:
        c = text[i]
        if c == '"':
            i += 1
            while i < len(text) and text[i] != '"':
                i += 2 if text[i] == "\\" else 1
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
            if depth == 0:
                out.append((arg_start, text[arg_start:i]))
        elif c == "," and depth == 1:
            out.append((arg_start, text[arg_start:i]))
            arg_start = i + 1
        i += 1
    return out


def lint_file(path, rel):
    text = open(path, encoding="utf-8", errors="replace").read()
    lines = text.split("\n")
    problems = []
    for m in CALL.finditer(text):
        line_no = text.count("\n", 0, m.start()) + 1
        for arg_at, arg in split_args(text, m.end()):
            lit = LITERAL.match(arg)
            if not lit or not WORD.search(lit.group(1)):
                continue
            # The literal must be the whole argument (not "x" + tr(...) or a key into a map).
            rest = arg[lit.end():].strip()
            if rest.startswith(")"):
                rest = rest[1:].strip()
            if rest and not rest.startswith(".arg("):
                continue
            arg_line = text.count("\n", 0, arg_at + lit.start(1)) + 1
            window = lines[line_no - 1:arg_line + 1]
            if any("i18n: none" in l for l in window):
                continue
            problems.append('%s:%d: "%s" reaches %s without tr()'
                            % (rel, arg_line, lit.group(1), m.group(0).rstrip("( ")))
    return problems


def wrapped(args):
    problems = []
    for d in args.sources:
        for dirpath, _, files in os.walk(os.path.join(args.root, d)):
            for f in sorted(files):
                if f.endswith((".cpp", ".hpp", ".h")):
                    full = os.path.join(dirpath, f)
                    problems += lint_file(full, os.path.relpath(full, args.root))
    for p in problems:
        print(p)
    print("%d visible literal(s) without tr()" % len(problems))
    return 1 if problems else 0


SELF_TS = """<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sk" sourcelanguage="en">
<context><name>C</name>
%s
</context></TS>
"""


def self_test(_args):
    cases = {
        "good": ('<message><source>&amp;File</source><translation>&amp;Súbor</translation></message>'
                 '<message><source>%1 of %2</source><translation>%2 z %1</translation></message>'
                 '<message><source>Gone</source><translation type="vanished">Preč</translation></message>'
                 '<message numerus="yes"><source>%n vehicle(s)</source><translation>'
                 '<numerusform>%n vozidlo</numerusform><numerusform>%n vozidlá</numerusform>'
                 '<numerusform>%n vozidiel</numerusform></translation></message>', 0),
        "unfinished": ('<message><source>Land</source><translation type="unfinished">Pristáť'
                       '</translation></message>', 1),
        "empty": ('<message><source>Land</source><translation></translation></message>', 1),
        "placeholder": ('<message><source>%1 lost</source><translation>stratené</translation>'
                        '</message>', 1),
        "accelerator": ('<message><source>&amp;Swarm</source><translation>Roj</translation>'
                        '</message>', 1),
        "tags": ('<message><source>&lt;b&gt;Stop&lt;/b&gt; at &lt;rate&gt;</source><translation>'
                 'Stop pri &lt;rýchlosť&gt;</translation></message>', 1),
        "edges": ('<message><source>Health: </source><translation>Stav:</translation></message>', 1),
        "numerus": ('<message numerus="yes"><source>%n vehicle(s)</source><translation>'
                    '<numerusform>%n vozidlo</numerusform><numerusform></numerusform>'
                    '</translation></message>', 1),
    }
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, (body, expected) in cases.items():
            path = os.path.join(tmp, name + ".ts")
            with open(path, "w", encoding="utf-8") as f:
                f.write(SELF_TS % body)
            _, problems = check_ts(path)
            if len(problems) != expected:
                print("self-test %s: expected %d problem(s), got %s" % (name, expected, problems))
                bad += 1
        src = os.path.join(tmp, "w.cpp")
        with open(src, "w") as f:
            f.write('a->setText(QStringLiteral("Take off"));\n'
                    'b->setText(tr("Land"));\n'
                    'c->setWindowTitle(QStringLiteral("nanoswarm"));  // i18n: none\n'
                    'd->setToolTip(QStringLiteral("%1 m").arg(x));\n'
                    'auto* l = new QLabel(\n    "Battery low", this);\n'
                    'e->setText(QStringLiteral("%1 vehicles").arg(n));\n')
        lint = lint_file(src, "w.cpp")
        want = ['w.cpp:1: "Take off"', 'w.cpp:6: "Battery low"', 'w.cpp:7: "%1 vehicles"']
        got = [p.split(" reaches")[0] for p in lint]
        if got != want:
            print("self-test lint: expected %s, got %s" % (want, got))
            bad += 1
    print("self-test: %d case(s) wrong" % bad)
    return 1 if bad else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("mode", choices=["complete", "wrapped", "self-test"])
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))))
    parser.add_argument("--lupdate", default="/usr/lib/qt6/bin/lupdate")
    parser.add_argument("--sources", nargs="+", default=["app", "widgets"])
    parser.add_argument("--ts", nargs="+", default=[])
    parser.add_argument("--min-messages", type=int, default=50)
    args = parser.parse_args()
    if args.mode == "complete" and not args.ts:
        parser.error("complete needs --ts")
    return {"complete": complete, "wrapped": wrapped, "self-test": self_test}[args.mode](args)


if __name__ == "__main__":
    sys.exit(main())
