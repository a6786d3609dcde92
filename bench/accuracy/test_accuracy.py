#!/usr/bin/env python3
"""Checks of the accuracy study's post-processing: python3 bench/accuracy/test_accuracy.py"""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
import report  # noqa: E402

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {name};
}}
"""


def row(**fields):
    base = {k: "" for k in ("sweep case method device threads resolution l0 particles steps wall_s cpu_s "
                            "pressure_iterations status end_time front_rms front_max front_shift front_rms_shifted "
                            "front_max_shifted height_rms "
                            "height_rms_shifted bottom_p_error p_noise nd_mean_error nd_max_error message machine "
                            "cores date commit").split()}
    base.update(sweep="quick", case="damBreak2D", method="standard", device="cpu", threads="2", status="ok")
    base.update(fields)
    return base


def write_field(path, cls, name, values):
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, name=name) + f"\n{len(values)}\n(\n" + "\n".join(values) + "\n)\n")


def hydrostatic_error(kinds, ys, pressures, l0):
    with tempfile.TemporaryDirectory() as d:
        write_field(f"{d}/kind", "labelField", "kind", [str(k) for k in kinds])
        write_field(f"{d}/positions", "vectorField", "positions", [f"(0.1 {y} 0)" for y in ys])
        write_field(f"{d}/p", "scalarField", "p", [repr(p) for p in pressures])
        out = subprocess.run(["awk", "-v", "H=0.3", "-v", f"l0={l0}", "-f", f"{HERE}/hydrostaticError.awk",
                              f"{d}/kind", f"{d}/positions", f"{d}/p"], capture_output=True, text=True)
    return out


class ObservedOrder(unittest.TestCase):
    def test_an_exact_power_law_gives_its_exponent(self):
        points = [(n, 3.0 * n ** -1.5) for n in (10, 20, 40, 80)]
        self.assertAlmostEqual(report.observed_order(points), 1.5, places=12)

    def test_a_growing_error_gives_a_negative_order(self):
        self.assertAlmostEqual(report.observed_order([(10, 0.1), (20, 0.2)]), -1.0, places=12)

    def test_fewer_than_two_resolutions_give_no_order(self):
        self.assertIsNone(report.observed_order([(10, 0.1)]))
        self.assertIsNone(report.observed_order([(10, 0.1), (20, None)]))


class Pareto(unittest.TestCase):
    def test_keeps_only_runs_that_no_faster_run_beats(self):
        runs = [row(wall_s="1", front_rms="0.3"), row(wall_s="2", front_rms="0.4"),
                row(wall_s="3", front_rms="0.2"), row(wall_s="0.5", front_rms="0.1", status="diverged")]
        self.assertEqual([r["wall_s"] for r in report.pareto(runs, "front_rms")], ["1", "3"])


class Markdown(unittest.TestCase):
    def test_a_diverged_run_is_listed_with_the_solvers_message(self):
        text = report.markdown([row(resolution="10", wall_s="1", front_rms="0.3", front_rms_shifted="0.05"),
                                row(resolution="20", status="diverged", steps="12", end_time="0.01",
                                    message="diverged at step 13: particle 4 left the domain")])
        self.assertIn("**diverged**", text)
        self.assertIn("particle 4 left the domain", text)
        self.assertIn("quick-sweep", text)


    def test_every_table_row_has_as_many_cells_as_its_header(self):
        text = report.markdown([row(resolution="10", wall_s="1", front_rms="0.3", front_rms_shifted="0.05"),
                                row(case="hydrostatic2D", resolution="30", bottom_p_error="0.011")])
        tables, current = [], []
        for line in text.splitlines() + [""]:
            if line.startswith("|"):
                current.append(line.count("|"))
            elif current:
                tables.append(current)
                current = []
        self.assertEqual(len(tables), 3)
        for cells in tables:
            self.assertEqual(len(set(cells)), 1, cells)


class HydrostaticError(unittest.TestCase):
    def test_an_exact_hydrostatic_field_has_no_error_or_noise(self):
        ys = [0.005, 0.005, 0.015, 0.105, 0.4]
        out = hydrostatic_error([0, 0, 0, 0, 1], ys, [9810 * (0.3 - y) for y in ys], 0.01)
        self.assertEqual(out.returncode, 0, out.stderr)
        bottom, noise = map(float, out.stdout.split())
        self.assertAlmostEqual(bottom, 0.0, places=6)
        self.assertAlmostEqual(noise, 0.0, places=6)

    def test_a_pressure_one_percent_high_at_the_bottom_row_reads_plus_one_percent(self):
        ys = [0.005, 0.005, 0.105]
        out = hydrostatic_error([0, 0, 0], ys, [1.01 * 9810 * (0.3 - y) for y in ys], 0.01)
        bottom, _ = map(float, out.stdout.split())
        self.assertAlmostEqual(bottom, 0.01, places=5)

    def test_files_of_different_lengths_are_refused(self):
        with tempfile.TemporaryDirectory() as d:
            write_field(f"{d}/kind", "labelField", "kind", ["0", "0"])
            write_field(f"{d}/positions", "vectorField", "positions", ["(0 0.005 0)"])
            write_field(f"{d}/p", "scalarField", "p", ["1"])
            out = subprocess.run(["awk", "-v", "H=0.3", "-v", "l0=0.01", "-f", f"{HERE}/hydrostaticError.awk",
                                  f"{d}/kind", f"{d}/positions", f"{d}/p"], capture_output=True, text=True)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("same number of values", out.stderr)


if __name__ == "__main__":
    unittest.main()
