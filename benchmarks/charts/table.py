"""Reading a sweep's table.csv (written by `fsilab compare`) for the chart scripts.

Each row is a dict of column -> value: numbers as floats, empty cells as None, text as text.
The columns the charts rely on: run, case, strategy, level, dt, variant, status, cpu_seconds,
coupling_per_step, nonlinear_per_step, and <quantity>.<statistic>[.rel_error].
"""
import csv
import math

# The order in which strategies are listed, monolithic first, then by coupling strength.
STRATEGIES = ["unified", "explicit", "constant", "aitken", "iqn-ils", "anderson"]

TEXT_COLUMNS = {"run", "case", "strategy", "variant", "status", "reason"}


def _value(column, text):
    if text == "":
        return None
    if column in TEXT_COLUMNS:
        return text
    try:
        return float(text)
    except ValueError:
        return text


def read(path):
    with open(path, newline="") as f:
        return [{k: _value(k, v) for k, v in row.items()} for row in csv.DictReader(f)]


def number(value):
    """A finite float, or None."""
    if isinstance(value, float) and math.isfinite(value):
        return value
    return None


def variant_settings(row):
    """The run's --set values, from its variant cell "fem.degree=2 solid.rho=1000"."""
    settings = {}
    for item in (row.get("variant") or "").split():
        key, _, value = item.partition("=")
        settings[key] = _value(key, value)
    return settings


def column_or_setting(row, name):
    """A table column, or else a --set key of the run's variant (e.g. solid.rho)."""
    if row.get(name) is not None:
        return row[name]
    return variant_settings(row).get(name)


def strategy_order(names):
    known = len(STRATEGIES)
    return sorted(names, key=lambda s: (STRATEGIES.index(s) if s in STRATEGIES else known, s))


def curve_label(row, several_cases):
    """What tells one curve from another: strategy, the variant, the case when several."""
    parts = [row.get("strategy") or "?"]
    if row.get("variant"):
        parts.append(row["variant"])
    if several_cases:
        parts.insert(0, row.get("case") or "?")
    return " ".join(parts)


def point_label(row):
    """Where on its curve a run sits: its mesh level and, for timed cases, its time step."""
    label = "L%d" % row["level"] if number(row.get("level")) is not None else ""
    if number(row.get("dt")) is not None:
        label += " dt %g" % row["dt"]
    return label.strip()
