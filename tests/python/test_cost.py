"""Study.cost() against `smctune cost` of the same build: the same problem description
(line 1) and the same answer (cost, constraints, violation, feasible, phi, bit for bit) for
every point, given as a numpy vector, a list or a dict of gains; refusals of points outside
the unit box as smctune.StudyError; f(y) a plain float callable for scipy-style loops."""
import json
import threading
import unittest

import numpy as np

import smctune
from smctune_test_support import PAPER_STUDY, SMALL_STUDY, run_cli


class CostTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.f = smctune.Study(SMALL_STUDY).cost()
        rng = np.random.default_rng(7)
        cls.points = [cls.f.baseline, np.zeros(cls.f.dimension), np.ones(cls.f.dimension)] + \
            [rng.random(cls.f.dimension) for _ in range(3)]
        stdin = "\n".join(" ".join(repr(float(v)) for v in y) for y in cls.points) + "\n"
        lines = run_cli("cost", SMALL_STUDY, stdin=stdin).stdout.splitlines()
        cls.header = json.loads(lines[0])
        cls.answers = [json.loads(line) for line in lines[1:]]

    def test_problem_as_the_cli_describes_it(self):
        self.assertEqual(self.f.header, self.header)
        self.assertEqual(self.f.dimension, 4)
        self.assertEqual([c["name"] for c in self.f.coordinates], ["beta2", "eps1_share", "k2", "lambda1"])
        self.assertEqual(self.f.baseline.tolist(), self.header["baseline"])
        self.assertEqual((self.f.law, self.f.scenario_set, self.f.scenarios), ("pdprl", "small", 4))
        self.assertEqual(self.f.constraints, self.header["constraints"])
        self.assertEqual(len(self.f.constraints), 1)

    def test_same_answers_as_the_cli(self):
        self.assertEqual(len(self.answers), len(self.points))
        for y, expected in zip(self.points, self.answers):
            self.assertEqual(self.f.evaluate(y), expected)
            value = self.f(y)
            self.assertIsInstance(value, float)
            self.assertEqual(value, expected["cost"])
            self.assertEqual(self.f(list(y)), expected["cost"])
        phi = smctune.Study(SMALL_STUDY).cost(value="phi", backend="batch", threads=1)
        self.assertEqual(phi(self.points[3]), self.answers[3]["phi"])

    def test_gains_by_name(self):
        # natural units -> unit box (ParameterSpace::decision) is the search's own map,
        # exact up to the rounding of its log and exp
        y = self.points[4]
        gains = self.f.controller_gains(y)
        self.assertEqual(sorted(gains), sorted(smctune.Study(SMALL_STUDY).gains))
        decision = self.f.decision(gains)
        np.testing.assert_allclose(decision, y, rtol=0, atol=1e-12)
        self.assertEqual(self.f(gains), self.f(decision))
        values = self.f.values(y)
        self.assertEqual(sorted(values), sorted(c["name"] for c in self.f.coordinates))
        np.testing.assert_allclose(self.f.decision(values), y, rtol=0, atol=1e-12)  # eps1_share by name too
        self.assertEqual(self.f(values), self.f(self.f.decision(values)))
        self.assertEqual(self.f(self.f.controller_gains(self.f.baseline)), self.f(self.f.baseline))
        with self.assertRaises(smctune.StudyError):
            self.f({"kk": 1.0})

    def test_refusals(self):
        with self.assertRaises(smctune.StudyError) as refused:
            self.f([0.5, 0.5])
        self.assertIn("2 numbers, expected 4", str(refused.exception))
        with self.assertRaises(smctune.StudyError) as refused:
            self.f([0.5, 0.5, 1.5, 0.5])
        self.assertIn("y[2]: 1.5 is outside the unit box", str(refused.exception))
        with self.assertRaises(smctune.StudyError):
            self.f([0.5, float("nan"), 0.5, 0.5])
        with self.assertRaises(smctune.StudyError):
            self.f(np.full((2, 2), 0.5))
        with self.assertRaises(smctune.StudyError):  # no [tune]
            smctune.Study(PAPER_STUDY).cost()

    def test_calls_from_threads_take_turns(self):
        results = [None] * 4

        def call(i):
            results[i] = self.f(self.points[i])

        threads = [threading.Thread(target=call, args=(i,)) for i in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(results, [a["cost"] for a in self.answers[:4]])


if __name__ == "__main__":
    unittest.main()
