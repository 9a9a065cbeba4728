#!/usr/bin/env python3
"""core/catalog/generate_catalog.py: what it writes, and that it refuses what the flight stack
could not carry (docs/parameters.md). Run as the ctest catalog.generator."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "core", "catalog", "generate_catalog.py")
PARAM_HEADER = "group\tname\ttype\tunit\tmin\tmax\tdefault\taccess\tin_flight\tdescription\n"
LOG_HEADER = "group\tname\ttype\tunit\tdescription\n"
GOOD_PARAM = "posCtl\tkpX\tfloat\t1/s2\t0.5\t100\t6\trw\tband 0.5 2\tProportional \"gain\"\n"


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def run(kind, text, out_dir):
    source = os.path.join(out_dir, "in.tsv")
    output = os.path.join(out_dir, "out.hpp")
    with open(source, "w", encoding="utf-8") as f:
        f.write(text)
    result = subprocess.run([sys.executable, SCRIPT, kind, source, output], capture_output=True,
                            text=True)
    return result, output


class Generator(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def refused(self, kind, text, message):
        stale = os.path.join(self.dir.name, "out.hpp")
        if os.path.exists(stale):
            os.remove(stale)
        result, output = run(kind, text, self.dir.name)
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn(message, result.stderr)
        self.assertFalse(os.path.exists(output))

    def test_writes_float_literals_escaped_strings_and_the_rule(self):
        text = "# comment\n" + PARAM_HEADER + GOOD_PARAM + \
            "ctrl\ttype\tuint8\tenum\t0\t2\t0\trw\tground\tController\n"
        result, output = run("params", text, self.dir.name)
        self.assertEqual(result.returncode, 0, result.stderr)
        code = read(output)
        self.assertIn('{"posCtl", "kpX", ValueType::Float, "1/s2", 0.5f, 100.0f, 6.0f, false, '
                      'InFlight::Banded, 0.5f, 2.0f, "Proportional \\"gain\\""},', code)
        self.assertIn("InFlight::GroundOnly, 1.0f, 1.0f", code)
        self.assertIn("inline constexpr ParamSpec kParamSpecs[]", code)

    def test_unchanged_output_is_not_rewritten(self):
        result, output = run("params", PARAM_HEADER + GOOD_PARAM, self.dir.name)
        self.assertEqual(result.returncode, 0, result.stderr)
        os.utime(output, (1, 1))
        run("params", PARAM_HEADER + GOOD_PARAM, self.dir.name)
        self.assertEqual(os.stat(output).st_mtime, 1)

    def test_log_description(self):
        result, output = run("log", LOG_HEADER + "stateEstimate\tz\tfloat\tm\tHeight\n",
                             self.dir.name)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn('{"stateEstimate", "z", ValueType::Float, "m", "Height"},',
                      read(output))
        self.refused("log", LOG_HEADER + "stateEstimate\tz\tuint8\tm\tHeight\n", "log type")

    def test_refusals(self):
        self.refused("params", GOOD_PARAM, "the columns must be")
        self.refused("params", PARAM_HEADER + "posCtl\tkpX\tfloat\n", "columns, expected 10")
        self.refused("params", PARAM_HEADER + GOOD_PARAM + GOOD_PARAM, "already on line")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("float", "double"), "type")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("\t6\t", "\t200\t"),
                     "default 200 outside")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("\t6\t", "\tnan\t"),
                     "not finite")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("posCtl", "p" * 22), "longer")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("kpX", "kp.X"), "letters")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("band 0.5 2", "band 1.5 2"),
                     "must hold the preset")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("band 0.5 2", "sometimes"),
                     "in_flight")
        self.refused("params", PARAM_HEADER + GOOD_PARAM.replace("\trw\t", "\tw\t"), "access")
        self.refused("params", PARAM_HEADER + "ctrl\ttype\tuint8\tenum\t0\t2.5\t0\trw\tground\tx\n",
                     "integer")
        self.refused("params", PARAM_HEADER + "ctrl\ttype\tuint8\tenum\t0\t2\t0\trw\tband 0.5 2\tx\n",
                     "only a float")
        self.refused("params", PARAM_HEADER, "no entries")


if __name__ == "__main__":
    unittest.main()
