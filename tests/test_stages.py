"""Staged runs: restarts chained inside one `gaitopt run`, checkpointed and resumable."""

import json
import signal
import subprocess
import sys

import pytest
import yaml

from gaitopt.cli import main
from tests.shared import SCENARIO, SHIPPED

STAGED = f"""include: {SCENARIO}
simulation: {{duration: 0.5}}
optimizer: {{seeds: 1, popsize: 4, sigma: 0.03, init_file: {SHIPPED / 'best.par'},
            init_use_best: true, checkpoint_every: 1}}
stages:
  - {{name: first, generations: 2}}
  - {{name: second, generations: 3, set: {{simulation.duration: 0.6, optimizer.sigma: 0.01}}}}
"""


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "gaitopt.cli", *args, "--json"],
                          capture_output=True, text=True, cwd=cwd, timeout=300)


def test_stages_chain_restarts_and_resume_is_identical(tmp_path):
    (tmp_path / "staged.yaml").write_text(STAGED)
    r = _cli("run", "staged.yaml", "--out", "a", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout.splitlines()[-1])
    assert [st["folder"] for st in s["stages"]] == ["01_first", "02_second"]
    assert s["final_stage"] == "02_second" and s["generations"] == 3
    assert "[stage 2/2 second] gen" in r.stderr
    # stored paths are relative: overrides to the scenario they apply to, scenario.yaml's
    # to its own folder
    second = (tmp_path / "a" / "02_second" / "overrides.txt").read_text()
    assert "optimizer.init_file=a/01_first/best.par\n" in second
    saved = yaml.safe_load((tmp_path / "a" / "02_second" / "scenario.yaml").read_text())
    assert saved["optimizer"]["init_file"] == "../01_first/best.par"
    assert (tmp_path / "a" / "best.par").read_text() == (
        tmp_path / "a" / "02_second" / "best.par").read_text()
    # interrupted inside stage 2, then resumed: the same result as the uninterrupted run
    p = subprocess.Popen([sys.executable, "-m", "gaitopt.cli", "run", "staged.yaml",
                          "--out", "b"], cwd=tmp_path, stderr=subprocess.PIPE, text=True)
    for line in p.stderr:
        if line.startswith("[stage 2/2 second] gen"):
            p.send_signal(signal.SIGTERM)
            break
    _, rest = p.communicate(timeout=120)
    assert p.returncode == 130
    assert not (tmp_path / "b" / "02_second" / "summary.json").exists()
    assert rest.strip().endswith("the checkpoint was written (continue with --resume b)")
    r2 = _cli("run", "--resume", "b", cwd=tmp_path)
    assert r2.returncode == 0, r2.stderr
    s2 = json.loads(r2.stdout.splitlines()[-1])
    assert s2["fitness"] == s["fitness"] and s2["stages"] == s["stages"]


def test_a_later_stage_with_new_draws_every_generation_gets_its_own_seed(tmp_path):
    from gaitopt.controller.noise import NoiseSpec
    (tmp_path / "staged.yaml").write_text(
        STAGED.replace("simulation: {duration: 0.5}", "simulation: {duration: 0.2}")
        .replace("simulation.duration: 0.6, ", "")
        + "objective: {draws: 2, noise: {motor: 0.01, seed: 3, reseed: generation}}\n")
    assert main(["run", str(tmp_path / "staged.yaml"), "--out", str(tmp_path / "a"),
                 "--quiet"]) == 0
    first = (tmp_path / "a" / "01_first" / "overrides.txt").read_text()
    second = (tmp_path / "a" / "02_second" / "overrides.txt").read_text()
    seed = NoiseSpec(seed=3, reseed="generation").stage_seed(1)
    assert "objective.noise.seed" not in first and seed != 3
    assert f"objective.noise.seed={seed}\n" in second


def test_a_changed_stage_list_is_refused_on_resume(tmp_path, capsys):
    (tmp_path / "staged.yaml").write_text(STAGED.replace("generations: 3", "generations: 1"))
    assert main(["run", str(tmp_path / "staged.yaml"), "--out", str(tmp_path / "a")]) == 0
    scn = tmp_path / "a" / "scenario.yaml"
    scn.write_text(scn.read_text().replace("generations: 1", "generations: 9"))
    capsys.readouterr()
    assert main(["run", "--resume", str(tmp_path / "a")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.endswith("the stage list in scenario.yaml no longer matches stages.json; "
                        "start a new run instead of resuming this one")
    assert len(err.splitlines()) == 1


@pytest.mark.parametrize(("stages", "message"), [
    ("[]", "stages: expected a non-empty list of stages"),
    ("[{name: a, generations: 2, sigma: 1}]", "stages[0].sigma: unknown key"),
    ("[{name: a, generations: 0}]", "stages[0].generations: expected an integer >= 1, got 0"),
    ("[{name: a, generations: 2, from: b}]", "stages[0].from: 'b' is not an earlier stage"),
    ("[{name: a, generations: 2, set: {optimizer.sigmaa: 1}}]",
     "stages[0] (a): optimizer.sigmaa: unknown key"),
])
def test_bad_stage_lists_are_one_line_errors(tmp_path, capsys, stages, message):
    head = STAGED[:STAGED.index("stages:")]
    (tmp_path / "bad.yaml").write_text(head + f"stages: {stages}\n")
    assert main(["run", str(tmp_path / "bad.yaml"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
    assert not (tmp_path / "o" / "01_a").exists()


@pytest.mark.parametrize(("argv", "message"), [
    (["run", "{s}", "--executor", "dask"], "--executor dask takes a single-stage scenario"),
    (["sweep", "weights", "{s}", "--dry-run"],
     "a sweep run is a single stage; sweep a scenario without a stage list"),
])
def test_staged_scenarios_are_refused_where_stages_cannot_run(tmp_path, capsys, monkeypatch,
                                                             argv, message):
    (tmp_path / "staged.yaml").write_text(STAGED)
    monkeypatch.chdir(tmp_path)  # the default results/<scenario>/<date> would be made here
    argv = [a.format(s=tmp_path / "staged.yaml") for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.endswith(message) and len(err.splitlines()) == 1
    assert [p.name for p in tmp_path.iterdir()] == ["staged.yaml"]  # refused before any folder


def test_a_validated_stage_is_labelled_and_its_reproduce_names_its_scenario(tmp_path):
    staged = STAGED.replace(
        "optimizer.sigma: 0.01}",
        "optimizer.sigma: 0.01, objective.draws: 2, "
        "objective.noise: {motor: 0.05, reseed: generation, validate: 2}}")
    (tmp_path / "staged.yaml").write_text(staged)
    r = _cli("run", "staged.yaml", "--out", "a", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout.splitlines()[-1])
    assert [st["validated"] for st in s["stages"]] == [False, True]
    assert s["reproduce_scenario"] == "02_second/scenario.yaml"
    sets = [a for kv in s["reproduce"] for a in ("--set", kv)]
    sim = _cli("simulate", f"a/{s['reproduce_scenario']}", "--params", "a/best.par", *sets,
               cwd=tmp_path)
    assert sim.returncode == 0, sim.stderr
    assert json.loads(sim.stdout.splitlines()[-1])["draws"]["objective"] == s["fitness"]


def test_stages_from_appends_stages_to_a_finished_run(tmp_path, capsys):
    one = STAGED[:STAGED.index("  - {name: second")]
    (tmp_path / "one.yaml").write_text(one)
    (tmp_path / "two.yaml").write_text(STAGED)
    assert main(["run", str(tmp_path / "one.yaml"), "--out", str(tmp_path / "a"),
                 "--quiet"]) == 0
    first = (tmp_path / "a" / "01_first" / "best.par").read_bytes()
    # the two-stage scenario run at once, for comparison
    assert main(["run", str(tmp_path / "two.yaml"), "--out", str(tmp_path / "b"),
                 "--quiet", "--json"]) == 0
    whole = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert main(["run", "--resume", str(tmp_path / "a"), "--stages-from",
                 str(tmp_path / "two.yaml"), "--json"]) == 0
    out, err = capsys.readouterr()
    extended = json.loads(out.splitlines()[-1])
    assert "added stage(s) second from" in err and "[stage 1/2 first] done before" in err
    assert (tmp_path / "a" / "01_first" / "best.par").read_bytes() == first  # untouched
    assert extended["fitness"] == whole["fitness"] and extended["stages"] == whole["stages"]
    record = json.loads((tmp_path / "a" / "stages.json").read_text())
    assert record["stages"] == ["01_first", "02_second"]
    assert (tmp_path / "a" / "source.txt").read_text().strip().endswith("two.yaml")
    # a plain resume now continues the extended list
    assert main(["run", "--resume", str(tmp_path / "a"), "--quiet"]) == 0


def test_stages_from_with_out_extends_a_copy_and_leaves_the_run(tmp_path, capsys):
    one = STAGED[:STAGED.index("  - {name: second")]
    (tmp_path / "one.yaml").write_text(one)
    (tmp_path / "two.yaml").write_text(STAGED)
    a, branch = tmp_path / "a", tmp_path / "deeper" / "branch"  # not at the run's depth
    assert main(["run", str(tmp_path / "one.yaml"), "--out", str(a), "--quiet"]) == 0
    def files(d):
        return {p.relative_to(d): p.read_bytes() for p in d.rglob("*") if p.is_file()}

    before = files(a)
    assert main(["run", str(tmp_path / "two.yaml"), "--out", str(tmp_path / "b"),
                 "--quiet", "--json"]) == 0
    whole = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert main(["run", "--resume", str(a), "--stages-from", str(tmp_path / "two.yaml"),
                 "--out", str(branch), "--json"]) == 0
    out, err = capsys.readouterr()
    extended = json.loads(out.splitlines()[-1])
    assert f"{branch}: added stage(s) second from" in err
    assert extended["fitness"] == whole["fitness"] and extended["out_dir"] == str(branch)
    assert files(a) == before
    # the copied stage's paths hold from the new place: it resumes as a finished stage
    saved = yaml.safe_load((branch / "01_first" / "scenario.yaml").read_text())
    assert (branch / "01_first" / saved["optimizer"]["init_file"]).resolve() == (
        SHIPPED / "best.par").resolve()
    assert main(["run", "--resume", str(branch), "--quiet"]) == 0
    # a folder that exists is refused before anything is copied
    assert main(["run", "--resume", str(a), "--stages-from", str(tmp_path / "two.yaml"),
                 "--out", str(tmp_path / "b")]) == 2
    assert capsys.readouterr().err.strip() == (
        f"gaitopt: {tmp_path / 'b'}: already exists; give a new folder to copy the run into")
    assert main(["run", "--resume", str(a), "--out", str(tmp_path / "c")]) == 2
    assert "--out cannot change a run being resumed" in capsys.readouterr().err
    assert not (tmp_path / "c").exists()


THIRD = "  - {name: third, generations: 1}\n"


@pytest.mark.parametrize(("edit", "message"), [
    (lambda t: t.replace("sigma: 0.03", "sigma: 0.04") + THIRD,
     "optimizer: differs from the run's {run}/scenario.yaml; --stages-from may only add stages"),
    (lambda t: t.replace("generations: 2}", "generations: 5}") + THIRD,
     "stages[0]: differs from the run's stage 'first'; --stages-from may only add stages after "
     "the run's 2"),
    (lambda t: t, "lists no stage after the run's 2; nothing to add"),
])
def test_stages_from_refuses_anything_but_new_stages(tmp_path, capsys, edit, message):
    (tmp_path / "two.yaml").write_text(STAGED.replace("simulation: {duration: 0.5}",
                                                      "simulation: {duration: 0.1}"))
    assert main(["run", str(tmp_path / "two.yaml"), "--out", str(tmp_path / "a"),
                 "--quiet"]) == 0
    (tmp_path / "more.yaml").write_text(edit((tmp_path / "two.yaml").read_text()))
    before = (tmp_path / "a" / "scenario.yaml").read_bytes()
    capsys.readouterr()
    assert main(["run", "--resume", str(tmp_path / "a"), "--stages-from",
                 str(tmp_path / "more.yaml")]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"gaitopt: {tmp_path / 'more.yaml'}: " + message.format(run=tmp_path / "a")
    assert (tmp_path / "a" / "scenario.yaml").read_bytes() == before
