#!/usr/bin/env python3
"""The benchmark tables of docs/benchmarks.md, from Google Benchmark's JSON output.

    bench_tables.py --doc DOC [--command CMD] TABLE=JSON [TABLE=JSON ...]

TABLE is one of the tables below (model, tick); JSON is the file that `--benchmark_out=FILE
--benchmark_out_format=json` wrote for its program. Each table replaces what lies between the
lines `<!-- bench-tables:TABLE begin -->` and `<!-- bench-tables:TABLE end -->` of DOC; the
rest of DOC is left as it is. Per benchmark: the median of the real time over the repetitions
and its min-max range, the medians of the benchmark's counters, the ratio to its baseline and
the verdict on its target. Nothing is written unless every table could be made: a missing
marker, a benchmark missing from the JSON (or there with an error, or without its
repetitions) and a benchmark the table does not know stop with an error naming the file.
`tools/pact bench --markdown` runs the programs and then this script.
"""
import json
import os
import re
import statistics
import sys
import textwrap


class Row:
    def __init__(self, name, label, baseline=None, targets=()):
        self.name = name  # the benchmark's name, without Google Benchmark's /key:value suffixes
        self.label = label
        self.baseline = baseline  # the benchmark this one is compared with, in the same process
        self.targets = targets  # (quantity, limit): "median" in ns, or a counter in its unit


class Table:
    def __init__(self, program, rows, counters=(), baseline_header=None, target_header=None):
        self.program = program
        self.rows = rows
        self.counters = counters  # the counters' columns in this order, then any others
        # Baselines that are not rows themselves get a column of their medians.
        self.baseline_header = baseline_header
        self.target_header = target_header


def _model_row(fn, label, baseline=True, targets=()):
    return Row("generated_" + fn, label, "reference_" + fn if baseline else None, targets)


TABLES = {
    "model": Table(
        "bench_model",
        [
            _model_row("forward_kinematics", "forward_kinematics (24 bodies, 8 frames)"),
            _model_row("frame_jacobians", "frame_jacobians (8 frames)"),
            _model_row("frame_biases", "forward_velocities + frame_biases (8 dJ*nu)"),
            _model_row("mass_matrix", "spatial_inertias + mass_matrix (CRBA)"),
            _model_row("bias_forces", "bias_forces h (RNEA)"),
            _model_row("gravity_forces", "gravity_forces g"),
            _model_row("inverse_dynamics", "inverse_dynamics (RNEA)"),
            _model_row("com_jacobian", "center_of_mass + com_jacobian"),
            _model_row("centroidal", "centroidal matrix, bias, momentum"),
            _model_row("factorize_mass_matrix",
                       "factorize_mass_matrix (sparse L^T D L) vs dense LLT"),
            _model_row("solve_mass_matrix", "solve_mass_matrix (M^-1 x)", baseline=False),
            _model_row("bundle", "**per-agent bundle**", targets=[("median", 2200.0)]),
        ],
        baseline_header="reference median",
        target_header="target (issue 25)",
    ),
    "tick": Table(
        "bench_tick",
        [
            Row("controller_tick", "`controller_tick` (seated)", "naive_dense",
                [("median", 20e3)]),
            # naive_dense is the seated tick's chain: no baseline for the standing one.
            Row("controller_tick_standing", "`controller_tick_standing` (synthetic)",
                targets=[("median", 30e3), ("p99.9_us", 60.0)]),
            Row("controller_tick_standing_closed_loop",
                "`controller_tick_standing_closed_loop` (the demo's)",
                targets=[("median", 30e3), ("p99.9_us", 60.0)]),
            Row("naive_dense", "`naive_dense`"),
        ],
        counters=["p50_us", "p99.9_us", "max_us", "qp_failed_pct", "qp_active",
                  "qp_iterations"],
        target_header="target (issue 23)",
    ),
}

# The keys Google Benchmark's JSON reporter writes for every run; the other numbers are counters.
RUN_KEYS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
    "repetition_index", "threads", "aggregate_name", "aggregate_unit", "error_occurred",
    "error_message", "iterations", "real_time", "cpu_time", "time_unit", "label",
}
NS_PER = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
# The parts of a run name that the benchmark's settings add: /min_time:1.000/repeats:5 ...
SETTING = re.compile(r"^(min_time|min_warmup_time|iterations|repeats|threads):[^/]*$"
                     r"|^(real_time|manual_time|process_time)$")


class Error(Exception):
    pass


def base_name(run_name):
    parts = run_name.split("/")
    while len(parts) > 1 and SETTING.match(parts[-1]):
        parts.pop()
    return "/".join(parts)


class Result:
    def __init__(self, times_ns, counters):
        self.times_ns = times_ns
        self.median_ns = statistics.median(times_ns)
        # A counter's median over the repetitions that report it.
        self.counters = {k: statistics.median(v) for k, v in counters.items()}


def read_results(path):
    """{benchmark name: Result} and the JSON's context, from one program's JSON output."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        raise Error(f"{path}: cannot read it ({e.strerror})")
    except json.JSONDecodeError as e:
        raise Error(f"{path}: not JSON ({e})")
    if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        raise Error(f"{path}: no \"benchmarks\" list (not Google Benchmark's JSON output?)")
    runs, counters, aggregated = {}, {}, set()
    for b in data["benchmarks"]:
        name = base_name(b.get("run_name", b.get("name", "")))
        if b.get("error_occurred"):
            raise Error(f"{path}: benchmark '{name}' failed: {b.get('error_message', '?')}")
        if b.get("run_type") == "aggregate":
            aggregated.add(name)
            continue
        unit = b.get("time_unit", "ns")
        if unit not in NS_PER or not isinstance(b.get("real_time"), (int, float)):
            raise Error(f"{path}: benchmark '{name}' has no real_time in a known unit")
        runs.setdefault(name, []).append(b["real_time"] * NS_PER[unit])
        c = counters.setdefault(name, {})
        for k, v in b.items():
            if k not in RUN_KEYS and isinstance(v, (int, float)) and not isinstance(v, bool):
                c.setdefault(k, []).append(float(v))
    only_aggregates = sorted(aggregated - runs.keys())
    if only_aggregates:
        raise Error(f"{path}: benchmark '{only_aggregates[0]}' has only aggregates, not its "
                    "repetitions (ReportAggregatesOnly? DisplayAggregatesOnly keeps them in "
                    "the file)")
    results = {n: Result(t, counters[n]) for n, t in runs.items()}
    return results, data.get("context", {})


def number(v):
    if v >= 100:
        return f"{v:,.0f}"
    if v >= 10:
        return f"{v:.1f}"
    return f"{v:.2f}" if v else "0"


def limit_text(v):
    return f"{v:,.0f}" if v == int(v) else number(v)


def counter_name_unit(key):
    """p99.9_us -> ("p99.9", "us"), qp_failed_pct -> ("qp failed", "%")."""
    for suffix, unit in (("_us", "us"), ("_ns", "ns"), ("_pct", "%")):
        if key.endswith(suffix):
            return key[: -len(suffix)].replace("_", " "), unit
    return key.replace("_", " "), ""


def counter_header(key):
    return " ".join(p for p in counter_name_unit(key) if p)


def target_cell(row, result, unit, scale):
    if not row.targets:
        return ""
    conditions, missed = [], []
    for quantity, limit in row.targets:
        if quantity == "median":
            conditions.append(f"<= {limit_text(limit / scale)} {unit}")
            value = result.median_ns
        else:
            name, counter_unit = counter_name_unit(quantity)
            conditions.append(f"{name} <= {limit_text(limit)} {counter_unit}".rstrip())
            value = result.counters.get(quantity)
        if value is None or value > limit:
            missed.append("median" if quantity == "median" else counter_name_unit(quantity)[0])
    verdict = "met" if not missed else "**missed**"
    if missed and len(row.targets) > 1:
        verdict += f" ({', '.join(missed)})"
    return f"{', '.join(conditions)}: {verdict}"


def machine(context):
    parts = []
    cpu = context.get("cpu")  # tools/pact's --benchmark_context=cpu=...: not in Google's own
    parts.append(str(cpu) if cpu else "CPU model not recorded")
    if "num_cpus" in context:
        parts.append(f"{context['num_cpus']} CPUs")
    load, cpus = context.get("load_avg"), context.get("num_cpus")
    if isinstance(load, list) and load:
        text = f"load average {load[0]:.2f} when the program started"
        # The programs before it in the same command add less than 0.5 (a core for ~30 s).
        if isinstance(cpus, int) and load[0] >= 0.5 * cpus:
            text += " (other work was running: the times can be higher than on an idle machine)"
        parts.append(text)
    if context.get("cpu_scaling_enabled"):
        parts.append("CPU frequency scaling on")
    text = ", ".join(parts)
    if "library_build_type" in context:
        text += f"; Google Benchmark library built as {context['library_build_type']}"
    return text


def make_table(table_name, json_path, command):
    table = TABLES[table_name]
    results, context = read_results(json_path)
    wanted = [r.name for r in table.rows] + [r.baseline for r in table.rows if r.baseline]
    for name in dict.fromkeys(wanted):
        if name not in results:
            raise Error(f"{json_path}: benchmark '{name}' is missing "
                        f"(the {table_name} table needs it; run without --benchmark_filter)")
    for name in results:
        if name not in wanted:
            raise Error(f"{json_path}: benchmark '{name}' is not in the {table_name} table "
                        "(add it to TABLES in tools/bench/bench_tables.py)")

    shown = [results[n].median_ns for n in dict.fromkeys(wanted)]
    unit, scale = ("us", 1e3) if min(shown) >= 1e4 else ("ns", 1.0)
    reported = {k for r in table.rows for k in results[r.name].counters}
    counters = [k for k in table.counters if k in reported]
    counters += sorted(reported - set(counters))
    as_rows = {r.name for r in table.rows}
    baseline_column = table.baseline_header and any(
        r.baseline and r.baseline not in as_rows for r in table.rows)
    has_targets = any(r.targets for r in table.rows)

    header = ["benchmark", f"median {unit}", f"min-max {unit}"]
    header += [counter_header(k) for k in counters]
    if baseline_column:
        header.append(f"{table.baseline_header} {unit}")
    header.append("x baseline")
    if has_targets:
        header.append(table.target_header or "target")
    align = ["---"] + ["---:"] * (len(header) - 1 - has_targets) + ["---"] * has_targets

    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(align) + "|"]
    baselines = {r.baseline for r in table.rows if r.baseline}
    for row in table.rows:
        res = results[row.name]
        cells = [row.label, number(res.median_ns / scale),
                 f"{number(min(res.times_ns) / scale)}-{number(max(res.times_ns) / scale)}"]
        cells += [number(res.counters[k]) if k in res.counters else "-" for k in counters]
        base = results[row.baseline] if row.baseline else None
        if baseline_column:
            cells.append(number(base.median_ns / scale) if base and row.baseline not in as_rows
                         else "-")
        if base:
            cells.append(f"{base.median_ns / res.median_ns:.1f}x")
        else:
            cells.append("baseline" if row.name in baselines else "-")
        if has_targets:
            cells.append(target_cell(row, res, unit, scale))
        lines.append("| " + " | ".join(cells) + " |")

    reps = sorted({len(results[n].times_ns) for n in wanted})
    reps_text = str(reps[0]) if len(reps) == 1 else f"{reps[0]}-{reps[-1]}"
    caption = (
        f"Command: `{command}` (`{table.program}`, {reps_text} repetitions of each benchmark; "
        f"real time, the median and the range over the repetitions"
        + ("; counters: their medians over the repetitions" if counters else "")
        + "; x baseline: the baseline's median over the row's). "
        f"Machine: {machine(context)}."
    )
    caption = textwrap.wrap(caption, width=99, break_long_words=False, break_on_hyphens=False)
    return ["<!-- Written by tools/bench/bench_tables.py: edit the script, not this table. -->",
            *caption, ""] + lines


def markers(name):
    return f"<!-- bench-tables:{name} begin -->", f"<!-- bench-tables:{name} end -->"


def replace_between(doc_path, lines, name, body):
    begin, end = markers(name)
    found = {}
    for tag, marker in (("begin", begin), ("end", end)):
        at = [i for i, line in enumerate(lines) if line.strip() == marker]
        if not at:
            raise Error(f"{doc_path}: no line '{marker}' (the {name} table's {tag} marker)")
        if len(at) > 1:
            raise Error(f"{doc_path}: the line '{marker}' is there {len(at)} times")
        found[tag] = at[0]
    if found["end"] < found["begin"]:
        raise Error(f"{doc_path}: '{end}' comes before '{begin}'")
    return lines[: found["begin"] + 1] + [""] + body + [""] + lines[found["end"]:]


def main(argv):
    doc, command, pairs = None, "tools/pact bench --markdown", []
    args = list(argv)
    while args:
        a = args.pop(0)
        if a in ("--doc", "--command") and args:
            if a == "--doc":
                doc = args.pop(0)
            else:
                command = args.pop(0)
        elif "=" in a and not a.startswith("-"):
            pairs.append(tuple(a.split("=", 1)))
        else:
            raise Error(f"unknown argument '{a}'\n{__doc__.strip().splitlines()[2].strip()}")
    if not doc or not pairs:
        raise Error("usage: " + __doc__.strip().splitlines()[2].strip())
    for name, _ in pairs:
        if name not in TABLES:
            raise Error(f"unknown table '{name}' (known: {', '.join(TABLES)})")

    try:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise Error(f"{doc}: cannot read it ({e.strerror})")
    lines = text.split("\n")
    for name, path in pairs:
        lines = replace_between(doc, lines, name, make_table(name, path, command))
    new_text = "\n".join(lines)
    if new_text != text:
        tmp = doc + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(new_text)
        os.replace(tmp, doc)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except Error as e:
        print(f"bench_tables.py: error: {e}", file=sys.stderr)
        sys.exit(1)
