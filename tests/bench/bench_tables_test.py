#!/usr/bin/env python3
"""tools/bench/bench_tables.py on fixed inputs (tests/bench/bench_tables/): Google Benchmark JSON
of bench_tick and bench_model with repetitions and aggregates, and a markdown file with the
tables' markers. Checks what is written between the markers and that nothing else changes, the
medians, ranges, counters, ratios and target verdicts, and the errors. No timing is measured."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURES = os.path.join(HERE, "bench_tables")
SCRIPT = os.path.join(HERE, "..", "..", "tools", "bench", "bench_tables.py")


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def between(text, name):
    """The lines strictly between a table's markers, and the text outside them."""
    begin, end = f"<!-- bench-tables:{name} begin -->", f"<!-- bench-tables:{name} end -->"
    head, rest = text.split(begin + "\n")
    inside, tail = rest.split(end + "\n")
    return inside.splitlines(), head + begin + "\n", end + "\n" + tail


def table_rows(lines):
    """{first cell: [cells]} of the markdown table among lines."""
    rows = [[c.strip() for c in line.strip().strip("|").split("|")]
            for line in lines if line.startswith("|")]
    return rows[0], {r[0]: r for r in rows[2:]}


class BenchTablesTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.doc = os.path.join(self.dir, "benchmarks.md")
        shutil.copy(os.path.join(FIXTURES, "doc.md"), self.doc)
        self.tick = os.path.join(FIXTURES, "tick.json")
        self.model = os.path.join(FIXTURES, "model.json")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def run_script(self, *tables, command="tools/pact bench --markdown"):
        return subprocess.run(
            [sys.executable, SCRIPT, "--doc", self.doc, "--command", command, *tables],
            capture_output=True, text=True)

    def write_json(self, name, edit):
        """A copy of a fixture's JSON, edited."""
        with open(os.path.join(FIXTURES, name + ".json"), encoding="utf-8") as f:
            data = json.load(f)
        edit(data)
        path = os.path.join(self.dir, name + ".json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(data, f)
        return path

    def assert_fails(self, result, *words):
        self.assertNotEqual(result.returncode, 0, result.stderr)
        for w in words:
            self.assertIn(w, result.stderr)
        self.assertEqual(read(self.doc), read(os.path.join(FIXTURES, "doc.md")))

    def test_tick_table_between_its_markers_and_the_rest_unchanged(self):
        before = read(self.doc)
        r = self.run_script("tick=" + self.tick)
        self.assertEqual(r.returncode, 0, r.stderr)
        after = read(self.doc)
        inside, head, tail = between(after, "tick")
        _, old_head, old_tail = between(before, "tick")
        self.assertEqual(head, old_head)
        self.assertEqual(tail, old_tail)
        caption = " ".join(inside)
        self.assertIn("Command: `tools/pact bench --markdown` (`bench_tick`, 5 repetitions",
                      caption)
        self.assertIn("Machine: AMD EPYC, 2 CPUs, load average 0.42 when the program started;",
                      caption)
        self.assertIn("Google Benchmark library built as debug", caption)

        header, rows = table_rows(inside)
        self.assertEqual(header, ["benchmark", "median us", "min-max us", "p50 us", "p99.9 us",
                                  "max us", "qp failed %", "x baseline", "target (issue 23)"])
        seated = rows["`controller_tick` (seated)"]
        self.assertEqual(seated[1:8], ["25.1", "24.8-26.0", "24.0", "57.0", "120", "-", "5.9x"])
        self.assertEqual(seated[8], "<= 20 us: **missed**")
        standing = rows["`controller_tick_standing` (synthetic)"]
        self.assertEqual(standing[1:8], ["29.0", "28.5-30.5", "27.5", "65.0", "140", "0", "-"])
        self.assertEqual(standing[8], "<= 30 us, p99.9 <= 60 us: **missed** (p99.9)")
        closed_loop = rows["`controller_tick_standing_closed_loop` (the demo's)"]
        self.assertEqual(closed_loop[1:3], ["26.1", "25.6-27.4"])
        self.assertEqual(closed_loop[8], "<= 30 us, p99.9 <= 60 us: **missed** (p99.9)")
        naive = rows["`naive_dense`"]
        self.assertEqual(naive[1:3], ["148", "146-150"])
        self.assertEqual(naive[7], "baseline")

    def test_model_table_with_its_references_as_a_column(self):
        r = self.run_script("model=" + self.model, "tick=" + self.tick)
        self.assertEqual(r.returncode, 0, r.stderr)
        inside, _, _ = between(read(self.doc), "model")
        self.assertNotIn("an old table", "\n".join(inside))
        self.assertIn("(`bench_model`, 3 repetitions", " ".join(inside))
        header, rows = table_rows(inside)
        self.assertEqual(header, ["benchmark", "median ns", "min-max ns", "reference median ns",
                                  "x baseline", "target (issue 25)"])
        self.assertEqual(len(rows), 12)
        self.assertEqual(rows["**per-agent bundle**"][1:],
                         ["2,000", "1,960-2,100", "124,000", "62.0x", "<= 2,200 ns: met"])
        self.assertEqual(rows["frame_jacobians (8 frames)"][1:5],
                         ["69.0", "67.6-72.5", "12,600", "182.6x"])
        self.assertEqual(rows["solve_mass_matrix (M^-1 x)"][3:5], ["-", "-"])

    def test_a_second_run_changes_nothing(self):
        tables = ("model=" + self.model, "tick=" + self.tick)
        self.assertEqual(self.run_script(*tables).returncode, 0)
        first = read(self.doc)
        self.assertEqual(self.run_script(*tables).returncode, 0)
        self.assertEqual(read(self.doc), first)

    def test_a_loaded_machine_is_said_to_be(self):
        path = self.write_json("tick", lambda d: d["context"].update(load_avg=[2.4, 2.1, 1.9]))
        self.assertEqual(self.run_script("tick=" + path).returncode, 0)
        caption = " ".join(between(read(self.doc), "tick")[0])
        self.assertIn("load average 2.40 when the program started (other work was running: "
                      "the times can be higher than on an idle machine)", caption)

    def test_the_command_as_given(self):
        r = self.run_script("tick=" + self.tick,
                            command="tools/pact bench --markdown --benchmark_min_time=2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("Command: `tools/pact bench --markdown --benchmark_min_time=2`",
                      read(self.doc))

    def test_a_missing_marker_is_an_error_naming_the_file(self):
        with open(self.doc, encoding="utf-8") as f:
            text = f.read()
        with open(self.doc, "w", encoding="utf-8") as f:
            f.write(text.replace("<!-- bench-tables:tick end -->\n", ""))
        r = self.run_script("tick=" + self.tick)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(self.doc, r.stderr)
        self.assertIn("<!-- bench-tables:tick end -->", r.stderr)
        self.assertIn("end marker", r.stderr)

    def test_a_benchmark_missing_from_the_json_is_an_error_naming_the_file(self):
        path = self.write_json("tick", lambda d: d.update(benchmarks=[
            b for b in d["benchmarks"] if not b["run_name"].startswith("naive_dense")]))
        r = self.run_script("model=" + self.model, "tick=" + path)
        self.assert_fails(r, path, "'naive_dense' is missing")

    def test_a_benchmark_the_table_does_not_know_is_an_error(self):
        def add(d):
            extra = dict(d["benchmarks"][0], name="controller_tick_twice",
                         run_name="controller_tick_twice")
            d["benchmarks"].append(extra)
        path = self.write_json("tick", add)
        self.assert_fails(self.run_script("tick=" + path), path, "'controller_tick_twice'",
                          "not in the tick table")

    def test_aggregates_without_repetitions_are_an_error(self):
        path = self.write_json("tick", lambda d: d.update(benchmarks=[
            b for b in d["benchmarks"] if b["run_type"] == "aggregate"]))
        self.assert_fails(self.run_script("tick=" + path), path, "only aggregates")

    def test_a_failed_benchmark_is_an_error(self):
        def fail(d):
            d["benchmarks"][0].update(error_occurred=True, error_message="controller faulted")
        path = self.write_json("tick", fail)
        self.assert_fails(self.run_script("tick=" + path), path, "controller faulted")

    def test_a_file_that_is_not_json_is_an_error(self):
        path = os.path.join(self.dir, "tick.json")
        with open(path, "w", encoding="utf-8") as f:
            f.write("controller_tick 25 us\n")
        self.assert_fails(self.run_script("tick=" + path), path, "not JSON")

    def test_an_unknown_table_is_an_error(self):
        self.assert_fails(self.run_script("jitter=" + self.tick), "unknown table 'jitter'")


if __name__ == "__main__":
    unittest.main()
