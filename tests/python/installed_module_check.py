"""Run by tests/install/python_module.cmake: the module installed at SITE (argv[1]) is the
one imported, and it evaluates STUDY (argv[3]) to the numbers of the installed executable
SMCTUNE (argv[2]) `evaluate --json --no-report --out OUT` (argv[4])."""
import json
import os
import subprocess
import sys

site, cli, study_path, out = sys.argv[1:5]
import smctune  # noqa: E402  (after reading the arguments: the path is the environment's)

assert os.path.realpath(smctune.__file__).startswith(os.path.realpath(site) + os.sep), smctune.__file__
expected = json.loads(subprocess.run([cli, "evaluate", study_path, "--json", "--no-report", "--out", out],
                                     check=True, capture_output=True, text=True).stdout)
got = smctune.Study(study_path).evaluate()
mine = [{k: v for k, v in e.items() if k != "per_scenario"} for e in got["evaluations"]]
assert mine == expected["evaluations"], "the installed module's evaluations differ from smctune evaluate --json"
print(f"installed module {smctune.__file__} (smctune {smctune.__version__}): "
      f"{len(mine)} evaluations of {got['study']} equal to smctune evaluate --json")
