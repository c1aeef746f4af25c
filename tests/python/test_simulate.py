"""Study.simulate against `smctune simulate --json --trajectory` of the same build: the
same runs (status, t_end, final state, every metric, bit for bit) and trajectories (numpy
arrays equal to trajectory_<law>.csv); a scenario's run equal to the evaluator's
(metrics.csv) for every completed scenario."""
import json
import math
import os
import unittest

import numpy as np

import smctune
from smctune_test_support import PAPER_STUDY, SMALL_STUDY, read_csv_columns, run_cli, temporary_directory, without

COLUMNS = ["t", "x1", "x2", "x3", "x4", "u", "s1", "s2", "z", "d", "d_hat"]


class SimulateTest(unittest.TestCase):
    def test_runs_and_trajectories_equal_the_cli(self):
        out = temporary_directory(self, "simulate")
        cli = run_cli("simulate", PAPER_STUDY, "--json", "--trajectory", "--out", out)
        expected = json.loads(cli.stdout)
        study = smctune.Study(PAPER_STUDY)
        runs = study.simulate()
        self.assertEqual([without(r, "trajectory", "steps") for r in runs], expected)
        for run in runs:
            trajectory = run["trajectory"]
            csv = read_csv_columns(os.path.join(out, f"trajectory_{run['law']}.csv"))
            for column in COLUMNS:
                self.assertIsInstance(trajectory[column], np.ndarray)
                self.assertEqual(trajectory[column].dtype, np.float64)
                self.assertEqual(trajectory[column].tolist(), csv[column], column)
            self.assertEqual(trajectory["t"].shape, (len(csv["t"]),))
            self.assertGreater(len(csv["t"]), 100)
            self.assertTrue(all(np.isfinite(a).all() for a in trajectory.values()))
        one = study.simulate("pdprl", record_every=0)
        self.assertEqual(without(one, "trajectory", "steps"), expected[2])
        self.assertEqual(one["trajectory"]["t"].shape, (0,))
        if one["status"] == "completed":
            self.assertEqual(one["steps"], round(study.horizon / study.Ts) * study.substeps)

    def test_overrides_and_laws_as_the_cli(self):
        cli = run_cli("simulate", PAPER_STUDY, "--json", "--law", "dprl", "--set", "gamma1=1.2", "--set", "Ts=5e-4",
                      "--out", temporary_directory(self, "simulate-set"))
        run = smctune.Study(PAPER_STUDY, set=["gamma1=1.2", "Ts=5e-4"]).simulate("dprl", record_every=100)
        self.assertEqual(without(run, "trajectory", "steps"), json.loads(cli.stdout)[0])
        self.assertEqual(run["status"], "completed")
        self.assertEqual(run["trajectory"]["t"][1], 100 * 5e-4)
        with self.assertRaises(smctune.StudyError):
            smctune.Study(PAPER_STUDY).simulate("smc")

    def test_a_scenario_runs_as_the_evaluator_runs_it(self):
        study = smctune.Study(SMALL_STUDY)
        evaluation = study.evaluate(backend="scalar")
        shared = [o["name"] for o in smctune.objectives()]
        for e in evaluation["evaluations"]:
            per = e["per_scenario"]
            for i in range(e["scenarios"]):
                run = study.simulate(e["law"], scenario=i, record_every=0)
                self.assertEqual(run["status"], per["status"][i])
                self.assertEqual(run["scenario_set"], "small")
                if per["failed"][i]:
                    continue
                compared = [name for name in run["metrics"] if name in shared]
                self.assertGreater(len(compared), 8)
                for name in compared:
                    self.assertEqual(run["metrics"][name], per[name][i], f"{e['law']} scenario {i}: {name}")
        with self.assertRaises(IndexError):
            study.simulate("pdprl", scenario=4)
        drawn = study.simulate("pdprl", scenario=2, scenario_set="drawn")
        self.assertEqual(drawn["scenario_set"], "drawn")
        self.assertTrue(math.isfinite(drawn["t_end"]))


if __name__ == "__main__":
    unittest.main()
