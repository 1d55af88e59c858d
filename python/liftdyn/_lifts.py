"""Lifts files as the program reads them: ``read_lifts`` / ``bundled_lifts`` give a dict name ->
LiftParameters whose lookups match names case-insensitively (as ``--lift``), ``damping_ratio`` as the
program's ``--damping-ratio``, and ``lifts_check`` is ``liftdyn lifts check``."""

import os

from . import _liftdyn
from ._results import Result


class Lifts(dict):
    """dict name -> LiftParameters in file order, names as the file spells them; ``lifts["goupitan2"]``,
    ``get`` and ``in`` match case-insensitively as the program's --lift. An unknown name raises KeyError
    with the program's message (naming the lifts the file has). ``table`` is the LiftTable read."""

    def __init__(self, table):
        super().__init__((r.parameters.name, r.parameters) for r in table.lifts)
        self.table = table

    def __missing__(self, name):
        if not isinstance(name, str):
            raise KeyError(name)
        try:
            return super().__getitem__(self.table.find(name).parameters.name)
        except ValueError as error:
            raise KeyError(str(error)) from None

    def __contains__(self, name):
        try:
            self[name]
        except KeyError:
            return False
        return True

    def get(self, name, default=None):
        return self[name] if name in self else default


def read_lifts(path, *, damping_ratio=None):
    """dict name -> LiftParameters of the lifts file at `path` (format: docs/cli.md), case-insensitive
    lookups. A malformed file raises LiftDataError (a ValueError) naming file, line and column.
    damping_ratio [-] >= 0 replaces the gammas by modal damping of that ratio (--damping-ratio)."""
    return Lifts(_liftdyn.read_lift_table(os.fspath(path), damping_ratio=damping_ratio))


def parse_lifts(text, label="<string>", *, damping_ratio=None):
    """read_lifts() of a lifts file given as text."""
    return Lifts(_liftdyn.parse_lift_table(text, label, damping_ratio=damping_ratio))


def bundled_lifts(*, damping_ratio=None):
    """dict name -> LiftParameters of the seven lifts of paper 1, Table 1 (data/ship_lifts.csv)."""
    return Lifts(_liftdyn.bundled_lift_table(damping_ratio=damping_ratio))


def read_lift_records(path, *, damping_ratio=None):
    """Every row of the lifts file at `path` (LiftRecord list, file order)."""
    return _liftdyn.read_lift_table(os.fspath(path), damping_ratio=damping_ratio).lifts


def bundled_lift_records(*, damping_ratio=None):
    """Every row of the bundled data/ship_lifts.csv (LiftRecord list)."""
    return _liftdyn.bundled_lift_table(damping_ratio=damping_ratio).lifts


class LiftsCheck(Result):
    """``liftdyn lifts check``: lifts_file, lift_count, the table of what the engine reads (name, line,
    every numeric field [units], pub_* values, source; NaN or None where a cell is empty), units and the
    warnings (lifts whose every mode is undamped)."""

    _table = "table"
    _key_fields = ("lifts_file", "lift_count", "damping_ratio", "warnings")


def lifts_check(path, *, damping_ratio=None):
    """Validates the lifts file at `path` as every command reads it and returns what the engine reads
    (``liftdyn lifts check FILE``); a malformed file raises LiftDataError with the program's message."""
    return LiftsCheck(_liftdyn._lifts_check(os.fspath(path), damping_ratio))
