"""What the benchmark tables (noisy_spheres_table.py, scale_table.py) read from scripts/batch.py
results: the records, a member of the tool's report, and a cell of a Markdown table. Standard
library only."""
import json


def read_results(path):
    """the records of a results file, one JSON object per line"""
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def get(record, *keys):
    """record["report"][keys[0]][keys[1]]..., None where a key is missing"""
    value = record.get("report", {})
    for key in keys:
        if not isinstance(value, dict) or key not in value:
            return None
        value = value[key]
    return value


def fmt(value, digits=3):
    """a table cell: '-' for None, yes/no, a float to `digits` significant digits"""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return "%.*g" % (digits, value)
    return str(value)
