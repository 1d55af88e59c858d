#!/usr/bin/env python3
"""Compares a golden CLI output with the program's output, numbers within a stated tolerance.

Text must match exactly; every number (a JSON number, or a decimal in a CSV cell, a table line or a
message) matches when |actual - expected| <= absolute + relative |expected|, with the (relative,
absolute) of its column from tolerances.txt; in a text table, which prints 10 significant digits
(apps/liftdyn/output.cpp), one unit of the 10th significant digit of the expected value is added.
The column of a number: its CSV header, its JSON key (array elements take the key of the array), or
the first word of its line in a text table. Exit 0 when the outputs match, 1 (listing up to 20
differences with their columns) when they do not.

Usage: compare_golden.py EXPECTED ACTUAL [--tolerances FILE]
"""

import argparse
import csv
import fnmatch
import io
import json
import math
import os
import re
import sys

# A decimal number that is a word of its own: not part of a name such as GouPitan2, eq12 or b14.
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")
DEFAULT_TOLERANCES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tolerances.txt")


def read_tolerances(path):
    """[(pattern, relative, absolute)] in file order; the last matching pattern wins."""
    rules = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            fields = line.split()
            if len(fields) != 3:
                raise SystemExit(f"{path}:{number}: expected 'column relative absolute', got '{line}'")
            relative, absolute = float(fields[1]), float(fields[2])
            if not (relative >= 0.0 and absolute >= 0.0 and math.isfinite(relative + absolute)):
                raise SystemExit(f"{path}:{number}: tolerances must be finite and >= 0, got '{line}'")
            rules.append((fields[0], relative, absolute))
    if not rules or rules[0][0] != "*":
        raise SystemExit(f"{path}: the first rule must be the default '*'")
    return rules


def tolerance_of(rules, column):
    chosen = rules[0]
    for rule in rules:
        if fnmatch.fnmatchcase(column, rule[0]):
            chosen = rule
    return chosen[1], chosen[2]


# Significant digits of a number in a text table ("{:.10g}", apps/liftdyn/output.cpp).
TABLE_DIGITS = 10


def digit_unit(value, digits):
    """One unit of the `digits`-th significant digit of `value` (1e-8 for 18.24 and 10 digits)."""
    if value == 0.0 or not math.isfinite(value):
        return 0.0
    return 10.0 ** (math.floor(math.log10(abs(value))) - (digits - 1))


class Comparison:
    def __init__(self, rules):
        self.rules = rules
        self.differences = []

    def differ(self, where, text):
        self.differences.append(f"{where}: {text}")

    def number(self, where, column, expected, actual, digits=None):
        relative, absolute = tolerance_of(self.rules, column)
        allowed = absolute + relative * abs(expected)
        if digits is not None:
            allowed += digit_unit(expected, digits)
        if not abs(actual - expected) <= allowed:
            self.differ(where, f"column '{column}': expected {expected!r}, got {actual!r} "
                        f"(allowed {allowed:.3g}: relative {relative:g}, absolute {absolute:g})")

    def text(self, where, column, expected, actual, digits=None):
        """Text with numbers in it: the words exactly, the numbers within the column's tolerance (plus
        one unit of the `digits`-th significant digit when the text prints that many)."""
        expected_numbers = NUMBER.findall(expected)
        actual_numbers = NUMBER.findall(actual)
        if NUMBER.sub("#", expected) != NUMBER.sub("#", actual) or len(expected_numbers) != len(actual_numbers):
            self.differ(where, f"column '{column}': expected '{expected}', got '{actual}'")
            return
        for e, a in zip(expected_numbers, actual_numbers):
            self.number(where, column, float(e), float(a), digits)

    def json_value(self, where, column, expected, actual):
        if any(isinstance(v, bool) or v is None for v in (expected, actual)):
            if type(expected) is not type(actual) or expected != actual:
                self.differ(where, f"expected {json.dumps(expected)}, got {json.dumps(actual)}")
        elif isinstance(expected, (int, float)) and isinstance(actual, (int, float)):
            self.number(where, column, float(expected), float(actual))
        elif isinstance(expected, str) and isinstance(actual, str):
            self.text(where, column, expected, actual)
        elif isinstance(expected, list) and isinstance(actual, list):
            if len(expected) != len(actual):
                self.differ(where, f"expected {len(expected)} elements, got {len(actual)}")
                return
            for k, (e, a) in enumerate(zip(expected, actual)):
                self.json_value(f"{where}[{k}]", column, e, a)
        elif isinstance(expected, dict) and isinstance(actual, dict):
            if list(expected) != list(actual):
                self.differ(where, f"expected keys {list(expected)}, got {list(actual)}")
                return
            for key in expected:
                self.json_value(f"{where}.{key}", key, expected[key], actual[key])
        else:
            self.differ(where, f"expected {json.dumps(expected)}, got {json.dumps(actual)}")


def parse_json(text):
    try:
        return json.loads(text)
    except ValueError:
        return None


def is_csv(text):
    lines = text.splitlines()
    if not lines or "," not in lines[0]:
        return False
    width = len(next(csv.reader([lines[0]])))
    return all(len(row) == width for row in csv.reader(io.StringIO(text)))


def compare(expected_text, actual_text, rules):
    c = Comparison(rules)
    expected_json = parse_json(expected_text)
    if expected_json is not None:
        actual_json = parse_json(actual_text)
        if actual_json is None:
            c.differ("output", "expected JSON, got text that does not parse as JSON")
        else:
            c.json_value("$", "*", expected_json, actual_json)
        return c.differences
    expected_lines = expected_text.split("\n")
    actual_lines = actual_text.split("\n")
    if len(expected_lines) != len(actual_lines):
        c.differ("output", f"expected {len(expected_lines)} lines, got {len(actual_lines)}")
        return c.differences
    if is_csv(expected_text):
        expected_rows = list(csv.reader(io.StringIO(expected_text)))
        actual_rows = list(csv.reader(io.StringIO(actual_text)))
        header = expected_rows[0]
        for n, (e_row, a_row) in enumerate(zip(expected_rows, actual_rows), 1):
            if len(e_row) != len(a_row):
                c.differ(f"line {n}", f"expected {len(e_row)} cells, got {len(a_row)}")
                continue
            for column, e, a in zip(header, e_row, a_row):
                c.text(f"line {n}", column if n > 1 else "header", e, a)
        return c.differences
    # A text table: "key  value unit" lines and rows under a header; a number's column is the first
    # word of its line.
    for n, (e, a) in enumerate(zip(expected_lines, actual_lines), 1):
        words = e.split()
        column = re.sub(r"\[\d+\]$", "", words[0]) if words else "*"
        c.text(f"line {n}", column, " ".join(words), " ".join(a.split()), TABLE_DIGITS)
    return c.differences


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("expected")
    parser.add_argument("actual")
    parser.add_argument("--tolerances", default=DEFAULT_TOLERANCES)
    args = parser.parse_args()
    rules = read_tolerances(args.tolerances)
    with open(args.expected, encoding="utf-8") as f:
        expected = f.read()
    with open(args.actual, encoding="utf-8") as f:
        actual = f.read()
    differences = compare(expected, actual, rules)
    if differences:
        print(f"{args.actual} differs from {args.expected} beyond the tolerances of "
              f"{os.path.basename(args.tolerances)} ({len(differences)} differences):")
        for d in differences[:20]:
            print("  " + d)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
