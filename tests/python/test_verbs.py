"""smctune.tune, smctune.pareto and smctune.cli (the command line run in this process)
against the smctune executable of the same build: the same result files (tuned.json but
its provenance, history.csv, pareto.json, pareto.csv byte for byte), the documents
returned as dicts, the folder's path; a refusal inside the verb raises smctune.StudyError
with the message the executable prints; Ctrl-C stops a tune (partial result written,
KeyboardInterrupt, Python's SIGINT handler back)."""
import os
import signal
import threading
import time
import unittest

import smctune
from smctune_test_support import PAPER_STUDY, SMALL_STUDY, read_json, run_cli, temporary_directory, without


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


class VerbsTest(unittest.TestCase):
    def test_tune_as_the_cli(self):
        work = temporary_directory(self, "tune")
        python_out, cli_out = os.path.join(work, "python"), os.path.join(work, "cli")
        result = smctune.tune(SMALL_STUDY, out=python_out, threads=1, report=False)
        run_cli("tune", SMALL_STUDY, "--out", cli_out, "--threads", "2", "--quiet", "--no-report")
        self.assertIn(result["exit_code"], (0, 3))
        self.assertEqual(result["out"], python_out)
        self.assertIsNone(result["report"])
        on_disk = read_json(os.path.join(python_out, "tuned.json"))
        self.assertEqual(result["tuned"], on_disk)
        self.assertEqual(without(on_disk, "provenance"), without(read_json(os.path.join(cli_out, "tuned.json")), "provenance"))
        for name in ("history.csv", "comparison.csv"):
            self.assertEqual(read_bytes(os.path.join(python_out, name)), read_bytes(os.path.join(cli_out, name)), name)
        self.assertEqual(result["tuned"]["study"], "python-small")
        # The tuned gains back into a study, bit for bit (repr): the same objectives on the
        # tuning set (the cost differs: its "baseline" scales are now the tuned gains').
        study = smctune.Study(SMALL_STUDY).with_overrides([f"{k}={v!r}" for k, v in result["tuned"]["gains"].items()])
        tuned = study.evaluate(laws=[result["tuned"]["law"]])["evaluations"][0]
        self.assertEqual(tuned["aggregated"], result["tuned"]["tuning_set"]["aggregated"])

    def test_pareto_as_the_cli(self):
        work = temporary_directory(self, "pareto")
        python_out, cli_out = os.path.join(work, "python"), os.path.join(work, "cli")
        result = smctune.pareto(SMALL_STUDY, out=python_out, report=False)
        run_cli("pareto", SMALL_STUDY, "--out", cli_out, "--quiet", "--no-report")
        self.assertEqual(result["exit_code"], 0)
        self.assertEqual(result["front_csv"], os.path.join(python_out, "pareto.csv"))
        self.assertEqual(result["pareto"], read_json(os.path.join(python_out, "pareto.json")))
        for name in ("pareto.json", "pareto.csv"):
            self.assertEqual(read_bytes(os.path.join(python_out, name)), read_bytes(os.path.join(cli_out, name)), name)
        self.assertEqual([law["law"] for law in result["pareto"]["laws"]], ["fprl", "pdprl"])
        self.assertGreater(len(result["pareto"]["laws"][0]["front"]), 0)

    def test_refusals_inside_a_verb(self):
        out = temporary_directory(self, "refused")
        with self.assertRaises(smctune.StudyError) as refused:
            smctune.tune(PAPER_STUDY, out=os.path.join(out, "t"))  # the study has no [tune]
        cli = run_cli("tune", PAPER_STUDY, "--out", os.path.join(out, "t"), "--quiet", expect=2)
        self.assertEqual("smctune: refused: " + str(refused.exception), cli.stderr.strip())
        self.assertFalse(os.path.exists(os.path.join(out, "t")))
        with self.assertRaises(smctune.StudyError):
            smctune.tune(SMALL_STUDY, out=os.path.join(out, "t"), set=["nonsense=1"])
        with self.assertRaises(smctune.StudyError):  # an argument CLI11 refuses
            smctune.tune(SMALL_STUDY, out=os.path.join(out, "t"), backend="gpu")

    def test_interrupted_tune(self):
        work = temporary_directory(self, "interrupt")
        with open(SMALL_STUDY, encoding="utf-8") as f:
            text = f.read()
        study = os.path.join(work, "long.toml")
        with open(study, "w", encoding="utf-8") as f:
            f.write(text.replace("max_evaluations = 24", "max_evaluations = 100000"))  # minutes uninterrupted
        out = os.path.join(work, "out")
        timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
        start = time.monotonic()
        timer.start()
        with self.assertRaises(KeyboardInterrupt) as interrupted:
            smctune.tune(study, out=out, report=False, threads=1)
        timer.join()
        self.assertLess(time.monotonic() - start, 20)
        self.assertIn("partial result written", str(interrupted.exception))
        tuned = read_json(os.path.join(out, "tuned.json"))
        self.assertTrue(tuned["interrupted"])
        self.assertIs(signal.getsignal(signal.SIGINT), signal.default_int_handler)

    def test_cli(self):
        out = temporary_directory(self, "cli")
        self.assertEqual(smctune.cli(["evaluate", PAPER_STUDY, "--out", out, "--no-report", "--json"]), 0)
        self.assertEqual(read_json(os.path.join(out, "evaluate.json"))["study"], "paper-pendulum")
        self.assertEqual(smctune.cli(["evaluate", "--no-such-option"]), 2)
        self.assertEqual(smctune.cli(["--version"]), 0)


if __name__ == "__main__":
    unittest.main()
