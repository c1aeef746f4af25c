"""Helpers of the Python module's tests (tests/python/test_*.py, run by ctest: see
cmake/SmctunePython.cmake). The environment names the build's smctune executable
(SMCTUNE_CLI) and the source tree (SMCTUNE_SOURCE_DIR); PYTHONPATH holds the built module.
Each test compares the module with the command line of the same build, number for number."""
import csv
import json
import os
import shutil
import subprocess
import tempfile

CLI = os.environ["SMCTUNE_CLI"]
SOURCE = os.environ["SMCTUNE_SOURCE_DIR"]
SMALL_STUDY = os.path.join(SOURCE, "tests", "python", "small_study.toml")
PAPER_STUDY = os.path.join(SOURCE, "studies", "paper-pendulum.toml")


def run_cli(*args, stdin=None, expect=0):
    """`smctune ARGS...` of this build; its exit code must be `expect`."""
    done = subprocess.run([CLI, *args], input=stdin, capture_output=True, text=True, cwd=SOURCE)
    if done.returncode != expect:
        raise AssertionError(f"smctune {' '.join(args)}: exit {done.returncode}, expected {expect}\n"
                             f"{done.stdout}\n{done.stderr}")
    return done


def temporary_directory(test_case, name):
    """A fresh directory removed after `test_case` (a unittest.TestCase)."""
    path = tempfile.mkdtemp(prefix=f"smctune-python-{name}-")
    test_case.addCleanup(shutil.rmtree, path, True)
    return path


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def read_csv_columns(path):
    """{column: [values]} of a CSV smctune wrote; numbers as Python floats (17 significant
    digits: the same doubles)."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    columns = {}
    for name in rows[0].keys():
        values = [row[name] for row in rows]
        try:
            columns[name] = [float(v) for v in values]
        except ValueError:
            columns[name] = values
    return columns


def without(document, *keys):
    """A copy of dict `document` without `keys`."""
    return {k: v for k, v in document.items() if k not in keys}
