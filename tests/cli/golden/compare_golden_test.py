#!/usr/bin/env python3
"""Tests of compare_golden.py: what it accepts, what it refuses, on made-up and on the real goldens."""

import glob
import os
import re
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_golden as cg  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RULES = cg.read_tolerances(cg.DEFAULT_TOLERANCES)


def differences(expected, actual):
    return cg.compare(expected, actual, RULES)


def scale_first_float(text, factor):
    """`text` with its first non-zero decimal that has a point or an exponent multiplied by `factor`."""
    for m in cg.NUMBER.finditer(text):
        token = m.group(0)
        if re.search(r"[.eE]", token) and float(token) != 0.0:
            return text[: m.start()] + repr(float(token) * factor) + text[m.end():], token
    return None, None


class Csv(unittest.TestCase):
    HEADER = "name,a_cr,evaluations,status\n"

    def test_rounding_passes_and_a_change_fails(self):
        expected = self.HEADER + "GouPitan2,18.022387582828127,5,found\n"
        self.assertEqual(differences(expected, self.HEADER + "GouPitan2,18.022387582828131,5,found\n"), [])
        failed = differences(expected, self.HEADER + "GouPitan2,18.0223877,5,found\n")
        self.assertEqual(len(failed), 1)
        self.assertIn("column 'a_cr'", failed[0])

    def test_counters_and_text_are_exact(self):
        expected = self.HEADER + "GouPitan2,18.0,5,found\n"
        self.assertIn("column 'evaluations'", differences(expected, self.HEADER + "GouPitan2,18.0,6,found\n")[0])
        self.assertTrue(differences(expected, self.HEADER + "GouPitan2,18.0,5,failed\n"))
        self.assertTrue(differences(expected, self.HEADER + "GouPitan3,18.0,5,found\n"))

    def test_zero_up_to_rounding(self):
        header = "name,dev_pct\n"
        self.assertEqual(differences(header + "x,0\n", header + "x,-1.1102230246251565e-14\n"), [])
        self.assertTrue(differences(header + "x,0\n", header + "x,1e-6\n"))

    def test_numbers_inside_a_message_are_numbers(self):
        header = "name,message\n"
        expected = header + "x,det S(a) = 0: a_cr = 29.841020 m\n"
        self.assertEqual(differences(expected, header + "x,det S(a) = 0: a_cr = 29.8410200000001 m\n"), [])
        self.assertTrue(differences(expected, header + "x,det S(a) = 0: a_cr = 29.841021 m\n"))
        self.assertTrue(differences(expected, header + "x,det S(a) = 1: a_cr = 29.841020 m\n"))

    def test_a_missing_row_or_cell_fails(self):
        expected = self.HEADER + "a,1.0,1,ok\nb,2.0,1,ok\n"
        self.assertTrue(differences(expected, self.HEADER + "a,1.0,1,ok\n"))
        self.assertTrue(differences(expected, self.HEADER + "a,1.0,1\nb,2.0,1,ok\n"))


class Json(unittest.TestCase):
    def test_numbers_keys_and_types(self):
        expected = '{"a_cr": 18.022387582828127, "evaluations": 5, "marginal": false, "status": "found"}'
        self.assertEqual(
            differences(expected, '{"a_cr": 18.02238758282813, "evaluations": 5, "marginal": false, "status": "found"}'),
            [])
        self.assertIn("'a_cr'", differences(expected, expected.replace("18.022387582828127", "18.0224"))[0])
        self.assertTrue(differences(expected, expected.replace('"evaluations": 5', '"evaluations": 6')))
        self.assertTrue(differences(expected, expected.replace("false", "true")))
        self.assertTrue(differences(expected, expected.replace("false", "0")))
        self.assertTrue(differences(expected, expected.replace('"status"', '"state"')))
        self.assertTrue(differences(expected, "not json"))

    def test_array_elements_take_the_key_of_the_array(self):
        expected = '{"steps": [10, 20]}'
        self.assertIn("column 'steps'", differences(expected, '{"steps": [10, 21]}')[0])
        self.assertTrue(differences(expected, '{"steps": [10]}'))


class Table(unittest.TestCase):
    def test_one_unit_of_the_tenth_significant_digit(self):
        expected = "critical distance\n\na_cr         18.02238758 m\nevaluations  5\nstatus       found\n"
        self.assertEqual(differences(expected, expected.replace("18.02238758", "18.02238759")), [])
        self.assertTrue(differences(expected, expected.replace("18.02238758", "18.02238761")))
        self.assertTrue(differences(expected, expected.replace("evaluations  5", "evaluations  6")))
        self.assertTrue(differences(expected, expected.replace("found", "failed")))
        # Alignment is not content: a wider number shifts the columns.
        self.assertEqual(differences("a  1.5 m\n", "a    1.5 m\n"), [])


class RealGoldens(unittest.TestCase):
    """Every committed golden file: a relative change of 1e-13 (rounding) in its first number passes,
    one of 1e-6 (a change of a tolerance or a method) fails."""

    def test_each_file(self):
        files = sorted(glob.glob(os.path.join(HERE, "expected", "*.out")))
        self.assertGreater(len(files), 20)
        for path in files:
            with open(path, encoding="utf-8") as f:
                text = f.read()
            with self.subTest(file=os.path.basename(path)):
                self.assertEqual(differences(text, text), [])
                rounded, token = scale_first_float(text, 1.0 + 1e-13)
                if rounded is None:
                    continue
                self.assertEqual(differences(text, rounded), [], token)
                changed, _ = scale_first_float(text, 1.0 + 1e-6)
                self.assertTrue(differences(text, changed), token)


class Rules(unittest.TestCase):
    def test_last_matching_pattern_wins_and_the_default_comes_first(self):
        self.assertEqual(cg.tolerance_of(RULES, "a_cr"), (1e-9, 1e-12))
        self.assertEqual(cg.tolerance_of(RULES, "brent_evaluations"), (0.0, 0.0))

    def test_digit_unit(self):
        self.assertAlmostEqual(cg.digit_unit(18.24, 10), 1e-8)
        self.assertAlmostEqual(cg.digit_unit(-1.5e-15, 10), 1e-24)
        self.assertEqual(cg.digit_unit(0.0, 10), 0.0)


if __name__ == "__main__":
    unittest.main()
