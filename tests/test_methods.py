"""The method registry: a scenario's `method:` and a result's summary.json choose it."""

import json
import shutil
import subprocess
import sys

import pytest

from gaitopt.cli import main
from gaitopt.errors import ScenarioError
from gaitopt.methods import METHODS, results_method, scenario_method
from tests.shared import ROOT, SCENARIO, SHIPPED

# a reflex `gaitopt run`, then the modules it imported (USDEID's would be gaitopt.usdeid.*,
# casadi; scipy.optimize and matplotlib.pyplot come with `import cma` itself)
PROBE = """
import json, sys
from gaitopt.cli import main
rc = main(["run", sys.argv[1], "--seeds", "1", "--generations", "1", "--set",
           "simulation.duration=0.05", "--set", "optimizer.popsize=4", "--out", sys.argv[2],
           "--quiet"])
print(json.dumps({"rc": rc, "modules": sorted(sys.modules)}))
"""


def test_a_reflex_run_does_not_import_usdeid(tmp_path):
    r = subprocess.run([sys.executable, "-c", PROBE, str(SCENARIO), str(tmp_path / "r")],
                       capture_output=True, text=True, timeout=300)
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["rc"] == 0, r.stderr
    mods = out["modules"]
    # it ran through the registry
    assert "gaitopt.runfolder.run" in mods and "gaitopt.methods" in mods
    assert [m for m in mods if m.startswith(("gaitopt.usdeid", "casadi"))] == []


def test_the_method_comes_from_the_scenario_and_the_result():
    assert scenario_method({}, where="s.yaml") is METHODS["reflex"]
    assert scenario_method({"method": "usdeid"}, where="s.yaml") is METHODS["usdeid"]
    with pytest.raises(ScenarioError) as e:
        scenario_method({"method": "usdied"}, where="s.yaml")
    assert str(e.value) == "s.yaml: method: unknown method 'usdied' (did you mean 'usdeid'?)"
    assert results_method([SHIPPED]) is METHODS["reflex"]
    assert results_method([ROOT / "results" / "ssp2d_usdeid"]) is METHODS["usdeid"]


def test_a_usdeid_result_is_not_resumed(capsys, tmp_path):
    (tmp_path / "u").mkdir()
    shutil.copy(ROOT / "results" / "ssp2d_usdeid" / "summary.json", tmp_path / "u")
    assert main(["run", "--resume", str(tmp_path / "u")]) == 2
    assert capsys.readouterr().err.strip() == (
        f"gaitopt: {tmp_path / 'u'}: a USDEID result has no checkpoint (its solves do not "
        "resume); run its scenario again")


def test_a_report_of_two_methods_is_refused(capsys, tmp_path):
    assert main(["report", str(SHIPPED), str(ROOT / "results" / "ssp2d_usdeid"),
                 "--out", str(tmp_path / "rep")]) == 2
    err = capsys.readouterr().err.strip()
    assert err == ("gaitopt: gaitopt report: the results come from different methods "
                   "(reflex, usdeid); report each method's results separately")
    assert not (tmp_path / "rep").exists()
