"""Scenarios as data (load, from_yaml, from_dict, set, resolved) and
arisim.InputError: every case of the bad-input corpus (tests/bad_inputs/README.md)
raises it with the file, line, key and reason the table gives."""
import json
import os
import re
import unittest

import arisim
from common import ROOT, cli, scenario

CORPUS = os.path.join(ROOT, "tests", "bad_inputs")
ROW = re.compile(r"^\| `([^`]+)` \| `([^`]+)` \| (\d+) \| `([^`]*)` \| `(.*?)` \|")


def corpus_rows():
    rows = []
    with open(os.path.join(CORPUS, "README.md")) as f:
        for line in f:
            m = ROW.match(line)
            if m:
                rows.append((m.group(1), m.group(2), int(m.group(3)), m.group(4), m.group(5)))
    return rows


class BadInputs(unittest.TestCase):
    def test_every_corpus_case_raises_input_error(self):
        rows = corpus_rows()
        files = sorted(f for f in os.listdir(CORPUS) if f.endswith(".yaml"))
        self.assertEqual(sorted(r[0] for r in rows), files, "every corpus file has a row")
        for name, err_file, line, key, reason in rows:
            with self.subTest(name=name):
                with self.assertRaises(arisim.InputError) as cm:
                    arisim.Scenario.load(os.path.join(CORPUS, name))
                e = cm.exception
                self.assertIsInstance(e, ValueError)
                self.assertTrue(e.file.endswith(err_file), "%s: file %r" % (name, e.file))
                self.assertEqual(e.line, line)
                self.assertEqual(e.key, "" if key == "-" else key)
                self.assertIn(reason, e.reason)
                self.assertIn(e.reason, str(e))

    def test_from_yaml_names_the_text(self):
        with open(scenario("baseline_passive.yaml")) as f:
            text = f.read()
        bad = text.replace("racks:", "rackz:", 1)
        with self.assertRaises(arisim.InputError) as cm:
            arisim.Scenario.from_yaml(bad, "notebook.yaml")
        self.assertEqual(cm.exception.file, "notebook.yaml")
        self.assertGreater(cm.exception.line, 0)


class ScenarioAsData(unittest.TestCase):
    def test_resolved_is_validate_json(self):
        sc = arisim.Scenario.load(scenario("baseline_passive.yaml"))
        ref = json.loads(cli("validate", scenario("baseline_passive.yaml")).stdout)
        self.assertEqual(sc.resolved(), ref)

    def test_set_as_the_command_line(self):
        sc = arisim.Scenario.load(scenario("baseline_passive.yaml"))
        self.assertIs(sc.set("racks[0].mass", "30 slug"), sc)
        slug = 14.593902937206364  # kg (1 lbf s^2/ft)
        self.assertAlmostEqual(sc.resolved()["racks"][0]["mass"], 30 * slug, places=9)
        ref = json.loads(cli("validate", scenario("baseline_passive.yaml"), "--set", "racks[0].mass=30 slug").stdout)
        self.assertEqual(sc.resolved(), ref)
        self.assertEqual(sc.overrides, ["racks[0].mass=30 slug"])

    def test_bad_set_leaves_the_scenario_unchanged(self):
        sc = arisim.Scenario.load(scenario("baseline_passive.yaml"))
        before = sc.resolved()
        with self.assertRaises(arisim.InputError) as cm:
            sc.set("racks[0].mas", "30 slug")
        self.assertEqual(cm.exception.key, "racks[0].mas")
        self.assertIn("mass", cm.exception.reason)  # the suggestion
        with self.assertRaises(arisim.InputError) as cm:
            sc.set("racks[0].mass", "30 parsec")
        self.assertEqual(cm.exception.key, "racks[0].mass")
        self.assertEqual(sc.resolved(), before)

    def test_from_dict_equals_the_file(self):
        import yaml
        with open(scenario("baseline_passive.yaml")) as f:
            d = yaml.safe_load(f)
        sc = arisim.Scenario.from_dict(d, os.path.join(ROOT, "scenarios", "from_dict.yaml"))
        ref = arisim.Scenario.load(scenario("baseline_passive.yaml")).resolved()
        got = sc.resolved()
        for k in ("source_file", "source_text"):  # where it came from: the only difference
            self.assertNotEqual(got.pop(k), ref.pop(k))
        self.assertEqual(got, ref)

    def test_copy_is_independent(self):
        a = arisim.Scenario.load(scenario("baseline_passive.yaml"))
        b = a.copy().set("racks[0].mass", "700 kg")
        self.assertEqual(b.resolved()["racks"][0]["mass"], 700.0)
        self.assertNotEqual(a.resolved()["racks"][0]["mass"], 700.0)


if __name__ == "__main__":
    unittest.main()
