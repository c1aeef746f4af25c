"""smctune.export against `smctune export` of the same build: the same files
(smctune_controller.h, .c), byte for byte, for a tuned.json, a tune run folder and a
study file, in double and in float; a refused input as smctune.StudyError. Skipped (exit code 77, ctest's SKIP_RETURN_CODE)
when the executable has no `export` verb."""
import os
import re
import subprocess
import sys
import unittest

import smctune
from smctune_test_support import CLI, SMALL_STUDY, run_cli, temporary_directory


def read_tree(root):
    files = {}
    for directory, _, names in os.walk(root):
        for name in names:
            path = os.path.join(directory, name)
            with open(path, "rb") as f:
                files[os.path.relpath(path, root)] = f.read()
    return files


class ExportTest(unittest.TestCase):
    def test_same_files_as_the_cli(self):
        work = temporary_directory(self, "export")
        tuned = os.path.join(work, "tuned")
        done = subprocess.run([CLI, "tune", SMALL_STUDY, "--out", tuned, "--quiet", "--no-report"], capture_output=True)
        self.assertIn(done.returncode, (0, 3), done.stderr)  # 3: written, not every requirement met
        for source in (os.path.join(tuned, "tuned.json"), tuned, SMALL_STUDY):
            for precision in ("double", "float"):
                name = f"{os.path.basename(source)}-{precision}"
                python_out, cli_out = os.path.join(work, "python-" + name), os.path.join(work, "cli-" + name)
                result = smctune.export(source, out=python_out, law="pdprl", precision=precision)
                run_cli("export", source, "--out", cli_out, "--law", "pdprl", "--precision", precision)
                self.assertEqual(result["exit_code"], 0)
                self.assertEqual(result["out"], python_out)
                python_files, cli_files = read_tree(python_out), read_tree(cli_out)
                self.assertEqual(result["files"], sorted(python_files))
                self.assertGreater(len(python_files), 0)
                self.assertEqual(python_files, cli_files, name)
                self.assertEqual(result["files"], ["smctune_controller.c", "smctune_controller.h"])
        with self.assertRaises(smctune.StudyError):
            smctune.export(os.path.join(tuned, "tuned.json"), out=os.path.join(work, "refused"), law="dprl")
        with self.assertRaises(smctune.StudyError):
            smctune.export(SMALL_STUDY, out=os.path.join(work, "refused"), set=["alpha1=1.3"])
        self.assertFalse(os.path.exists(os.path.join(work, "refused")))


def has_export_verb():
    """`smctune export --help` prints the verb's usage (without the verb, CLI11 prints the
    program's usage and still exits 0)."""
    done = subprocess.run([CLI, "export", "--help"], capture_output=True, text=True)
    return done.returncode == 0 and re.search(r"^Usage: \S+ export\b", done.stdout, re.MULTILINE) is not None


if __name__ == "__main__":
    if not has_export_verb():
        print("skipped: this build's smctune has no `export` verb (smctune export --help shows no export usage)")
        sys.exit(77)
    unittest.main()
