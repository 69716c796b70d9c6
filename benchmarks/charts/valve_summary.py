"""The valve's phases as a run records them in summary.json (core/valve_phases.cpp, to_json):
an object with "phases" {"rapid_opening", "quasi_steady", "slow_closing", "rapid_closing"},
each {"start", "end", "duration"} (null where the run did not show it), and the instants
"closure_time", "contact_time", "reopening_time". The object may sit anywhere in the summary
(at the top or under a key such as "valve"); the first one found is used.
"""
import json
import os

PHASES = ["rapid_opening", "quasi_steady", "slow_closing", "rapid_closing"]
LABELS = {"rapid_opening": "rapid opening", "quasi_steady": "quasi-steady",
          "slow_closing": "slow closing", "rapid_closing": "rapid closing"}
INSTANTS = ["closure_time", "contact_time", "reopening_time"]


class SummaryError(Exception):
    pass


def read(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        raise SummaryError(f"{path} does not exist")
    except (OSError, json.JSONDecodeError) as error:
        raise SummaryError(f"{path}: {error}")


def find_phases(summary):
    """The object holding "phases" (with the four phase names), or None."""
    if isinstance(summary, dict):
        phases = summary.get("phases")
        if isinstance(phases, dict) and all(p in phases for p in PHASES):
            return summary
        for value in summary.values():
            found = find_phases(value)
            if found is not None:
                return found
    elif isinstance(summary, list):
        for value in summary:
            found = find_phases(value)
            if found is not None:
                return found
    return None


def instants(record):
    """(label, time) of every instant the record holds, in time order: each phase's start,
    the closure, the contact and the reopening; an instant repeated under two names once."""
    found = []
    for name in PHASES:
        start = record["phases"][name].get("start")
        if start is not None:
            found.append((f"{name}_start", start))
    for name in INSTANTS:
        if record.get(name) is not None:
            found.append((name.replace("_time", ""), record[name]))
    found.sort(key=lambda item: item[1])
    unique = []
    for label, time in found:
        if unique and abs(time - unique[-1][1]) <= 1e-12 * max(1.0, abs(time)):
            continue
        unique.append((label, time))
    return unique


def phase_instants(run_dir):
    """(label, time) of the instants of the valve's phases in RUN_DIR/summary.json, for the
    snapshot scripts' --phases; a SummaryError naming the file where there are none."""
    path = os.path.join(run_dir, "summary.json")
    try:
        record = find_phases(read(path))
    except SummaryError as error:
        raise SummaryError(f"{error} (needed for --phases; or give --times)")
    if record is None:
        raise SummaryError(f"{path} has no valve phases (an object with \"phases\": rapid_opening, ...); "
                           "give --times")
    found = instants(record)
    if not found:
        raise SummaryError(f"{path}: the valve phases record no instant (the valve never opened?); give --times")
    return found


def case_name(summary, directory):
    return summary.get("case") if isinstance(summary, dict) and summary.get("case") else os.path.basename(
        os.path.abspath(directory))
