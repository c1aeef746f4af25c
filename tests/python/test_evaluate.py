"""smctune.Study and Study.evaluate against `smctune evaluate --json` of the same build:
the same evaluations (every aggregate, term and cost, bit for bit) on both backends, the
per-scenario arrays equal to metrics.csv; the study's properties; refusals as
smctune.StudyError with the command line's message; the GIL released while evaluating."""
import json
import math
import os
import threading
import time
import unittest

import numpy as np

import smctune
from smctune_test_support import (PAPER_STUDY, SMALL_STUDY, read_csv_columns, read_json, run_cli,
                                  temporary_directory, without)


class StudyTest(unittest.TestCase):
    def test_properties(self):
        study = smctune.Study(SMALL_STUDY, set=["gamma1=1.2"])
        self.assertEqual(study.name, "python-small")
        self.assertEqual(study.laws, ["fprl", "pdprl"])
        self.assertEqual(study.plant_type, "cart_pendulum")
        self.assertEqual(sorted(study.plant), ["L", "g", "m1", "m2"])
        self.assertEqual(study.scenario_sets, ["drawn", "small"])
        self.assertEqual(study.default_scenario_set, "small")
        self.assertEqual(study.overrides, ["gamma1=1.2"])
        self.assertEqual(study.gains["gamma1"], 1.2)
        self.assertEqual(study.Ts, 1e-3)
        self.assertEqual(study.horizon, 2.0)
        self.assertAlmostEqual(study.x0[0], math.radians(-30.0), places=15)
        self.assertTrue(study.has_tune and study.has_pareto)
        self.assertEqual(study.scenario_set("small"), {"name": "small", "factors": ["x1_deg", "disturbance"],
                                                       "scenarios": 4})
        self.assertEqual(study.with_overrides(["gamma2=1.1"]).overrides, ["gamma1=1.2", "gamma2=1.1"])
        self.assertIn("pdprl", smctune.laws())
        self.assertIn("cart_pendulum", smctune.plant_types())
        self.assertIn("gamma1", smctune.overridable_parameters())
        self.assertIn("settling_time_x1", [o["name"] for o in smctune.objectives()])

    def test_refusals_carry_the_command_lines_message(self):
        with self.assertRaises(smctune.StudyError) as refused:
            smctune.Study(SMALL_STUDY, set=["alpha1=1.3"])
        message = str(refused.exception)
        self.assertIn("alpha1", message)
        cli = run_cli("evaluate", SMALL_STUDY, "--set", "alpha1=1.3", "--no-report", expect=2)
        self.assertIn("smctune: refused: " + message, cli.stderr)
        self.assertTrue(issubclass(smctune.StudyError, ValueError))
        with self.assertRaises(smctune.StudyError):
            smctune.Study(SMALL_STUDY).evaluate(scenario_set="no-such-set")
        with self.assertRaises(smctune.StudyError):
            smctune.Study(SMALL_STUDY).evaluate(laws=["smc"])
        with self.assertRaises(smctune.StudyError):
            smctune.Study(SMALL_STUDY, seed=-1)
        with self.assertRaises(ValueError):
            smctune.Study(SMALL_STUDY).evaluate(backend="gpu")


class EvaluateTest(unittest.TestCase):
    def compare_with_cli(self, study_path, cli_args, **python_args):
        out = temporary_directory(self, "evaluate")
        cli = run_cli("evaluate", study_path, "--json", "--no-report", "--out", out, *cli_args)
        expected = read_json(os.path.join(out, "evaluate.json"))
        self.assertEqual(expected, json.loads(cli.stdout))
        got = smctune.Study(study_path).evaluate(**python_args)
        for key in ("study", "seed", "scenario_set", "scenarios"):
            self.assertEqual(got[key], expected[key], key)
        self.assertEqual(got["simulator"]["backend"], expected["provenance"]["backend"])
        self.assertEqual(got["simulator"]["batch_width"], expected["provenance"]["batch_width"])
        self.assertEqual(len(got["evaluations"]), len(expected["evaluations"]))
        for mine, theirs in zip(got["evaluations"], expected["evaluations"]):
            self.assertEqual(without(mine, "per_scenario"), theirs)  # every number, exactly
        # per_scenario: metrics.csv's rows (law, scenario, status, failed, objectives).
        metrics = read_csv_columns(os.path.join(out, "metrics.csv"))
        row = 0
        for evaluation in got["evaluations"]:
            per = evaluation["per_scenario"]
            n = evaluation["scenarios"]
            self.assertEqual(per["status"], metrics["status"][row:row + n])
            np.testing.assert_array_equal(per["failed"], np.array(metrics["failed"][row:row + n]) == 1.0)
            for objective in smctune.objectives():
                name = objective["name"]
                self.assertIsInstance(per[name], np.ndarray)
                self.assertEqual(per[name].tolist(), metrics[name][row:row + n], name)
            row += n
        self.assertEqual(row, len(metrics["law"]))
        return got

    def test_paper_study_same_metrics_as_the_cli(self):
        got = self.compare_with_cli(PAPER_STUDY, [])
        self.assertEqual([e["law"] for e in got["evaluations"]], ["fprl", "dprl", "pdprl"])

    def test_small_study_both_backends(self):
        self.compare_with_cli(SMALL_STUDY, ["--backend", "batch"], backend="batch")
        self.compare_with_cli(SMALL_STUDY, ["--backend", "scalar", "--threads", "1"], backend="scalar", threads=1)
        self.compare_with_cli(SMALL_STUDY, ["--scenarios", "drawn", "--law", "pdprl"], scenario_set="drawn",
                              laws=["pdprl"])

    def test_gil_released_while_evaluating(self):
        study = smctune.Study(os.path.join(os.environ["SMCTUNE_SOURCE_DIR"], "studies", "robust-pendulum.toml"))
        ticks = []
        running = threading.Event()
        done = threading.Event()

        def ticker():
            running.set()
            while not done.is_set():
                ticks.append(time.monotonic())
                time.sleep(0.002)

        thread = threading.Thread(target=ticker)
        thread.start()
        running.wait()
        start = time.monotonic()
        study.evaluate(laws=["pdprl"], backend="scalar", threads=1)
        end = time.monotonic()
        done.set()
        thread.join()
        during = [t for t in ticks if start < t < end]
        # A held GIL would stop the ticker for the whole call.
        self.assertGreater(len(during), 0.25 * (end - start) / 0.002, f"{len(during)} ticks in {end - start:.3f} s")


if __name__ == "__main__":
    unittest.main()
