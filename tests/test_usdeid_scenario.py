"""USDEID scenario loading: strict keys, literal error messages, overrides, CLI predicates."""

from pathlib import Path

import pytest
import yaml

from gaitopt.errors import ScenarioError
from gaitopt.methods import METHODS, result_method, scenario_method
from gaitopt.usdeid.scenario import load_scenario, scenario_from_mapping

SHIPPED = Path(__file__).resolve().parents[1] / "scenarios" / "ssp2d_usdeid.yaml"


def _write(tmp_path, mapping):
    p = tmp_path / "x.yaml"
    p.write_text(yaml.safe_dump(mapping))
    return p


def test_shipped_scenario_loads_with_four_speeds():
    sc, resolved = load_scenario(SHIPPED)
    assert sc.speeds == (1.55, 2.07, 3.10, 4.07)
    shipped = yaml.safe_load(SHIPPED.read_text())
    assert scenario_method(shipped, where=SHIPPED) is METHODS["usdeid"]
    assert resolved["method"] == "usdeid"
    with pytest.raises(ScenarioError, match="^x.yaml: method: unknown method 'cmaes'"):
        scenario_method({"method": "cmaes"}, where="x.yaml")


@pytest.mark.parametrize("mapping, message", [
    ({"method": "usdeid", "speeds": [1.55, 2.0, -1]},
     "x.yaml: speeds[2]: expected a positive number, got -1"),
    ({"method": "usdeid", "optimizer": {"max_iterr": 5}},
     "x.yaml: optimizer.max_iterr: unknown key (did you mean 'max_iter'?)"),
    ({"method": "usdeid", "cost": {"kind": "fatique"}},
     "x.yaml: cost.kind: unknown value 'fatique' (did you mean 'fatigue'?)"),
    ({"method": "usdeid", "timing": {"nodes": 2.5}},
     "x.yaml: timing.nodes: expected a positive integer, got 2.5"),
    ({"method": "usdeid", "constraints": {"rom_knee": [90, 0]}},
     "x.yaml: constraints.rom_knee: min must be below max, got [90.0, 0.0]"),
])
def test_bad_scenarios_name_file_and_key(tmp_path, mapping, message):
    with pytest.raises(ScenarioError) as err:
        load_scenario(_write(tmp_path, mapping))
    assert str(err.value) == str(tmp_path / message)


def test_overrides_apply_and_are_validated(tmp_path):
    p = _write(tmp_path, {"method": "usdeid"})
    sc, _ = load_scenario(p, overrides=["optimizer.max_iter=50", "speeds=[1.55]"])
    assert sc.optimizer.max_iter == 50 and sc.speeds == (1.55,)
    with pytest.raises(ScenarioError, match=r"optimizer\.bogus: unknown key"):
        load_scenario(p, overrides=["optimizer.bogus=1"])
    with pytest.raises(ScenarioError, match="expected dotted key=value"):
        load_scenario(p, overrides=["optimizer.max_iter"])


def test_harmonics_must_fit_the_nodes():
    with pytest.raises(ScenarioError, match="2K\\+1 must not exceed timing.nodes"):
        scenario_from_mapping({"timing": {"nodes": 8, "intervals": 7},
                               "fourier": {"harmonics": 4}}, file="f.yaml")


def test_result_method(tmp_path):
    assert result_method(tmp_path) is METHODS["reflex"]  # not a run folder: a sweep's, say
    (tmp_path / "summary.json").write_text('{"method": "usdeid"}')
    assert result_method(tmp_path) is METHODS["usdeid"]
