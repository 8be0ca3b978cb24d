"""The config toolkit (gaitopt.config): the builder's messages, overrides, includes."""

from __future__ import annotations

import dataclasses

import pytest

from gaitopt.config import apply_overrides, build, load_mapping, setting
from gaitopt.errors import ScenarioError


@dataclasses.dataclass(frozen=True)
class Inner:
    rate: float = setting(1.0, gt=0)
    mode: str = setting("a", choices=("a", "b"))


@dataclasses.dataclass(frozen=True)
class Outer:
    count: int = setting(1, lo=1)
    span: float = setting(0.5, lo=0, hi=1)
    on: bool = True
    rom: tuple[float, ...] = setting((0.0, 1.0), length=2, shape="[min, max]")
    step: float | None = setting(None, gt=0, what="a number > 0 [s]")
    inner: Inner = Inner()

    def __post_init__(self) -> None:
        if self.rom[0] >= self.rom[1]:
            raise ScenarioError("rom: min must be below max")


@pytest.mark.parametrize("mapping, message", [
    ({"cuont": 2}, "f.yaml: cuont: unknown key (did you mean 'count'?)"),
    ({"count": 0}, "f.yaml: count: expected a positive integer, got 0"),
    ({"count": 1.0}, "f.yaml: count: expected a positive integer, got 1.0"),
    ({"span": 2}, "f.yaml: span: expected a number in [0, 1], got 2"),
    ({"on": "yes"}, "f.yaml: on: expected true or false, got 'yes'"),
    ({"rom": [1, 2, 3]}, "f.yaml: rom: expected [min, max], got [1, 2, 3]"),
    ({"rom": [0, "x"]}, "f.yaml: rom[1]: expected a number, got 'x'"),
    ({"step": -1}, "f.yaml: step: expected a number > 0 [s], got -1"),
    ({"inner": {"rate": float("inf")}}, "f.yaml: inner.rate: expected a finite number, got inf"),
    ({"inner": {"mode": "c"}}, "f.yaml: inner.mode: unknown value 'c' (valid: a, b)"),
    ({"inner": {"rat": 1}}, "f.yaml: inner.rat: unknown key (did you mean 'rate'?)"),
    ({"inner": [1]}, "f.yaml: inner: expected a mapping, got [1]"),
    ({"rom": [1, 0]}, "f.yaml: rom: min must be below max"),  # the class's own check
])
def test_builder_messages_name_the_file_and_dotted_key(mapping, message):
    with pytest.raises(ScenarioError) as e:
        build(Outer, mapping, where="f.yaml")
    assert str(e.value) == message


def test_builder_converts_and_fills_defaults():
    out = build(Outer, {"span": 1, "rom": [0, 2], "step": None, "inner": {"rate": 3}},
                where="f.yaml")
    assert out == Outer(span=1.0, rom=(0.0, 2.0), inner=Inner(rate=3.0))
    assert type(out.span) is float and type(out.inner.rate) is float


def test_overrides_reach_list_items_and_new_keys():
    d = {"a": {"b": [{"c": 1}, {"c": 2}]}}
    out = apply_overrides(d, ["a.b[1].c=5", "a.new=[1, 2]", "top=x"], where="s.yaml")
    assert out == {"a": {"b": [{"c": 1}, {"c": 5}], "new": [1, 2]}, "top": "x"}
    assert d["a"]["b"][1]["c"] == 2  # a copy
    for text, message in [("a.b[2].c=1", "s.yaml: override 'a.b[2].c': no item [2]"),
                          ("a.b[0].c.d=1", "s.yaml: override 'a.b[0].c.d': 'd' is not a section"),
                          ("a.b", "s.yaml: override 'a.b': expected key=value")]:
        with pytest.raises(ScenarioError) as e:
            apply_overrides(d, [text], where="s.yaml")
        assert str(e.value) == message


def test_includes_merge_underneath_and_cycles_are_named(tmp_path):
    (tmp_path / "base.yaml").write_text("a: {x: 1, y: 2}\nb: 3\n")
    (tmp_path / "top.yaml").write_text("include: base.yaml\na: {y: 5}\n")
    assert load_mapping(tmp_path / "top.yaml") == {"a": {"x": 1, "y": 5}, "b": 3}
    (tmp_path / "base.yaml").write_text("include: top.yaml\n")
    with pytest.raises(ScenarioError) as e:
        load_mapping(tmp_path / "top.yaml")
    assert str(e.value) == f"{tmp_path / 'top.yaml'}: include cycle"


def test_usdeid_scenarios_take_includes_and_item_overrides(tmp_path):
    """The USDEID loader shares the reflex one's grammar: includes and `[i]` overrides."""
    from gaitopt.usdeid.scenario import load_scenario
    (tmp_path / "base.yaml").write_text("method: usdeid\noptimizer: {method: slsqp}\n")
    (tmp_path / "s.yaml").write_text("include: base.yaml\nspeeds: [1.0, 2.0]\n")
    sc, resolved = load_scenario(tmp_path / "s.yaml", overrides=["speeds[1]=3.5"])
    assert sc.speeds == (1.0, 3.5) and sc.optimizer.method == "slsqp"
    assert resolved["speeds"] == [1.0, 3.5]
