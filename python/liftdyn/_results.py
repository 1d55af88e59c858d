"""Results that show themselves: one implementation of ``to_dict()``, ``__repr__``, ``_repr_html_`` and
``to_pandas()`` for every result of the module, the compiled classes and the Python ones alike.

Everything is built from ``to_dict()``: a compiled class gets a ``to_dict()`` from its properties (nested
results become dicts, lists of results lists of dicts) where it has none of its own, and a Python result
(:class:`Result`) keeps the entries it was made from. ``__repr__`` shows the scalar entries (numbers to six
significant digits, texts, statuses) and the shapes of the arrays; ``_repr_html_`` is a small table with
a ``<thead>``: the columns of a tabular result (its first rows), or field and value. A tabular result
names the entry that holds its columns (a dict of equal-length arrays or lists) in ``_table``;
``to_pandas()`` makes a DataFrame of those columns (pandas is optional: ImportError says so).
"""

import html
import numbers
from typing import Optional, Tuple

import numpy as np

_MAX_REPR_ENTRIES = 10
_MAX_TEXT = 60
_HTML_ROWS = 10


def _pandas():
    try:
        import pandas
    except ImportError as error:
        raise ImportError("to_pandas() needs pandas, which is not installed (pip install pandas, or "
                          "Debian's python3-pandas)") from error
    return pandas


def _is_result(value):
    return hasattr(value, "to_dict") and not isinstance(value, (dict, np.ndarray))


def plain(value):
    """value as plain data: results as dicts, lists of results as lists of dicts."""
    if isinstance(value, (list, tuple)) and value and _is_result(value[0]):
        return [plain(v) for v in value]
    if _is_result(value):
        return value.to_dict()
    return value


def properties_dict(self):
    """to_dict() of a compiled result: every property of its class (and bases), in definition order."""
    entries = {}
    for cls in reversed(type(self).__mro__):
        for name, attribute in vars(cls).items():
            if isinstance(attribute, property) and not name.startswith("_"):
                entries[name] = plain(getattr(self, name))
    return entries


def _number(value):
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
        return f"{complex(value):.6g}"
    return f"{float(value):.6g}"


def _scalar_text(value):
    """The text of a scalar entry, or None for an entry that is not one (arrays, dicts, lists)."""
    if value is None:
        return "None"
    if isinstance(value, str):
        text = value if len(value) <= _MAX_TEXT else value[:_MAX_TEXT - 3] + "..."
        return repr(text)
    if isinstance(value, (numbers.Number, np.bool_)):
        return _number(value)
    return None


def _shape_text(value):
    if isinstance(value, np.ndarray):
        return "array" + str(value.shape).replace(",)", ")")
    if isinstance(value, (list, tuple)):
        if all(_scalar_text(v) is not None for v in value) and len(value) <= 3:
            return "[" + ", ".join(_scalar_text(v) for v in value) + "]"
        return f"[{len(value)} items]"
    if isinstance(value, dict):
        if "value" in value:  # an estimate with its interval: its value
            return _scalar_text(value["value"])
        return f"{{{len(value)} entries}}"
    return None


def _table_of(result):
    name = getattr(result, "_table", None)
    if name is None:
        return None
    entries = result.to_dict()
    return entries[name] if name in entries else getattr(result, name)


def _lookup(entries, key):
    """entries[key]; a dotted key ('eq18.a_min') looks into nested dicts."""
    for part in key.split("."):
        if not isinstance(entries, dict) or part not in entries:
            return None
        entries = entries[part]
    return entries


def text_repr(self):
    """``Name(key=value, ...)``: the scalar entries (or the class's key fields), then the sizes of the
    others, at most ten."""
    entries = self.to_dict()
    keys = getattr(self, "_key_fields", None) or list(entries)
    shown = []
    for key in keys:
        text = _scalar_text(_lookup(entries, key))
        if text is not None:
            shown.append(f"{key}={text}")
    for key in keys:
        if _scalar_text(_lookup(entries, key)) is None:
            text = _shape_text(_lookup(entries, key))
            if text is not None:
                shown.append(f"{key}={text}")
    if len(shown) > _MAX_REPR_ENTRIES:
        shown = shown[:_MAX_REPR_ENTRIES] + ["..."]
    return f"{type(self).__name__}({', '.join(shown)})"


def _cell(value):
    text = _scalar_text(value)
    if text is None:
        text = _shape_text(value) or type(value).__name__
    elif isinstance(value, str):
        text = value
    return html.escape(text)


def html_repr(self):
    """A small HTML table with a <thead>: the first rows of the columns of a tabular result, else the
    result's fields and values."""
    name = html.escape(type(self).__name__)
    table = _table_of(self)
    if table is not None:
        columns = list(table)
        rows = len(table[columns[0]]) if columns else 0
        head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
        body = "".join("<tr>" + "".join(f"<td>{_cell(table[c][k])}</td>" for c in columns) + "</tr>"
                       for k in range(min(rows, _HTML_ROWS)))
        more = f"<p>{rows - _HTML_ROWS} more rows</p>" if rows > _HTML_ROWS else ""
        caption = html.escape(text_repr(self))
        return (f"<table><caption>{caption}</caption><thead><tr>{head}</tr></thead>"
                f"<tbody>{body}</tbody></table>{more}")
    body = "".join(f"<tr><td>{html.escape(str(k))}</td><td>{_cell(v)}</td></tr>"
                   for k, v in self.to_dict().items())
    return (f"<table><caption>{name}</caption><thead><tr><th>field</th><th>value</th></tr></thead>"
            f"<tbody>{body}</tbody></table>")


def to_pandas(self):
    """A pandas DataFrame of the result's columns (tabular results only)."""
    table = _table_of(self)
    if table is None:
        raise TypeError(f"{type(self).__name__} is not tabular: use to_dict()")
    return _pandas().DataFrame({k: (list(v) if isinstance(v, np.ndarray) and v.ndim > 1 else v)
                                for k, v in table.items()})


class Result:
    """A result made in Python: its entries as attributes, to_dict(), a readable repr, an HTML table for
    notebooks and, when tabular (``_table``), to_pandas()."""

    _table: Optional[str] = None  # the entry holding the columns of a tabular result
    _key_fields: Optional[Tuple[str, ...]] = None  # the entries repr shows (default: every scalar)

    def __init__(self, entries):
        self._entries = dict(entries)
        for key, value in self._entries.items():
            setattr(self, key, value)

    def to_dict(self):
        """The entries (arrays stay NumPy arrays, nested results are dicts)."""
        return {k: plain(v) for k, v in self._entries.items()}

    __repr__ = text_repr
    _repr_html_ = html_repr

    to_pandas = to_pandas


def install(cls, *, table=None, key_fields=None, columns=None, keep_repr=False):
    """Gives the compiled class `cls` what Result has: to_dict() (from its properties, unless it has
    its own), __repr__ (unless `keep_repr`), _repr_html_, and to_pandas() when `table` (a property naming
    a dict of columns) or `columns` (a function of the object returning one) is given."""
    if "to_dict" not in vars(cls):
        cls.to_dict = properties_dict
    if columns is not None:
        cls._columns = property(columns)
        table = "_columns"
    cls._table = table
    cls._key_fields = key_fields
    if not keep_repr:
        cls.__repr__ = text_repr
    cls._repr_html_ = html_repr
    if table is not None:
        cls.to_pandas = to_pandas


def has_default_repr(cls):
    """True when instances of `cls` would print as '<... object at 0x...>'."""
    return cls.__repr__ is object.__repr__


def install_all(modules, config):
    """install() on every class of the compiled `modules` (config: class name -> keywords of install());
    a class with a repr of its own keeps it."""
    for module in modules:
        for name in dir(module):
            cls = getattr(module, name)
            if not isinstance(cls, type) or "__members__" in vars(cls) or issubclass(cls, BaseException):
                continue  # enumerations print their names already; exceptions are not results
            options = dict(config.get(name, {}))
            options.setdefault("keep_repr", not has_default_repr(cls))
            install(cls, **options)
