"""Every shipped result rebuilds from a clone (issue 35): the paths its records name lie
inside the repository, git ignores none of its files, every sweep row has its run folder,
every run folder simulates from its own scenario, and the docs' tables are their scripts'."""

from __future__ import annotations

import csv
import importlib.util
import json
import os
import subprocess
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
import yaml

from gaitopt.cli import main
from gaitopt.problem.paths import map_paths
from gaitopt.runfolder import RunFolder
from tests.shared import ROOT

RESULTS = ROOT / "results"
RECORDS = sorted(p for name in ("scenario.yaml", "source.txt", "overrides.txt", "summary.json",
                                "sweep.yaml") for p in RESULTS.rglob(name))
# a shipped run folder: what `gaitopt simulate` replays (the USDEID result has no best.par)
RUN_FOLDERS = sorted(p.parent for p in RESULTS.rglob("scenario.yaml")
                     if (p.parent / "best.par").is_file())
SUFFIXES = (".par", ".yaml", ".yml", ".xml", ".csv", ".npz", ".json", ".txt", ".sto")


def _id(p: Path) -> str:
    return str(p.relative_to(RESULTS))


def _scenario_paths(d: dict) -> list[tuple[str, str]]:
    """(key, path) of a scenario mapping's file paths, as gaitopt.problem.paths finds them."""
    found: list[str] = []
    map_paths(d, lambda p: found.append(p) or p)
    return [("scenario path", p) for p in found]


def _override_paths(lines: list[str]) -> list[tuple[str, str]]:
    """(key, path) of the file paths in `key=value` overrides (the same rule as a scenario's)."""
    out = []
    for line in lines:
        key, _, val = line.partition("=")
        node: object = yaml.safe_load(val)
        for part in reversed(key.split(".")):
            node = {part: node}
        out += [(key, p) for _, p in _scenario_paths(node)]  # type: ignore[arg-type]
    return out


def _paths(file: Path) -> tuple[list[tuple[str, str, Path]], object]:
    """(key, path, folder it is relative to) of every path a record holds, and the parsed
    record (for the scan of unchecked path-like values)."""
    folder = file.parent
    if file.name == "source.txt":
        return [("source", file.read_text().strip(), folder)], None
    if file.name == "overrides.txt":  # relative to the folder of the scenario they apply to
        base = RunFolder(folder).source().parent
        return [(k, p, base) for k, p in _override_paths(file.read_text().splitlines())], None
    d = (json.loads if file.suffix == ".json" else yaml.safe_load)(file.read_text())
    if file.name == "sweep.yaml":  # its overrides apply to its scenario
        scenario = folder / d["scenario"]
        return ([("scenario", d["scenario"], folder)]
                + [(k, p, scenario.parent) for k, p in _override_paths(d["overrides"])]), d
    usdeid = d.get("method") == "usdeid"  # its paths are in the working directory: the root
    if file.name == "scenario.yaml":
        if usdeid:
            return [("model.path", d["model"]["path"], ROOT)], d
        return [(k, p, folder) for k, p in _scenario_paths(d)], d
    # summary.json: `out_dir` is relative to the working directory of the run (RunFolder.
    # write_summary), the root here; a reflex run's `scenario` is the scenario's name, no path
    # (a `gaitopt simulate --out` folder's summary has no out_dir)
    out = [("out_dir", d["out_dir"], ROOT)] if "out_dir" in d else []
    out += [(k, d[k], folder) for k in ("reproduce_scenario", "final_stage") if k in d]
    out += [("stages[].folder", s["folder"], folder) for s in d.get("stages", [])]
    if usdeid:
        out += [("scenario", d["scenario"], ROOT), ("model", d["model"], ROOT)]
        out += [("files[]", f, folder) for f in d["files"]]
    return out, d


def _strings(x: object) -> Iterator[str]:
    if isinstance(x, dict):
        for v in x.values():
            yield from _strings(v)
    elif isinstance(x, list):
        for v in x:
            yield from _strings(v)
    elif isinstance(x, str):
        yield x


def _path_like(s: str) -> list[str]:
    """The paths a string may be: those of a `key=value` override, or itself if it looks like
    one (a slash or a file suffix)."""
    if "=" in s:
        try:
            return [p for _, p in _override_paths([s])]
        except yaml.YAMLError:
            return []
    return [s] if "/" in s or s.endswith(SUFFIXES) else []


@pytest.mark.parametrize("file", RECORDS, ids=_id)
def test_every_recorded_path_resolves_inside_the_repository(file):
    """Lexically, so a path that leaves the checkout and comes back by its folder's name
    (`../../main/results/...`) fails too: a clone may have any name."""
    paths, parsed = _paths(file)
    bad = []
    for key, value, base in paths:
        rel = os.path.normpath(os.path.join(os.path.relpath(base, ROOT), value))
        if Path(value).is_absolute() or rel.split(os.sep)[0] == ".." or not (ROOT / rel).exists():
            bad.append(f"{key}: {value}")
        elif key == "out_dir" and (ROOT / rel).resolve() != file.parent.resolve():
            bad.append(f"out_dir: {value} is not the folder of its summary.json")
    checked = {v for _, v, _ in paths}
    bad += [f"unchecked path-like value: {s}" for s in _strings(parsed)
            if any(p not in checked for p in _path_like(s))]
    assert not bad, f"{file.relative_to(ROOT)}: " + "; ".join(bad)


def _git(*args: str) -> str:
    try:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                              check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")


# the patterns of files a run holds while it writes (its lock, half-written temporaries):
# not results, and ignored by design (.gitignore)
TRANSIENT = {"writer.lock", "*.tmp"}


def test_git_ignores_nothing_under_results():
    _git("rev-parse", "--git-dir")
    untracked = _git("ls-files", "--others", "--ignored", "--exclude-standard", "--", "results")
    rules = _git("check-ignore", "--verbose", *untracked.splitlines()) if untracked else ""
    ignored = [line for line in rules.splitlines()
               if line.split("\t")[0].split(":", 2)[-1] not in TRANSIENT]
    tracked = _git("ls-files", "--cached", "--ignored", "--exclude-standard", "--", "results")
    assert ignored == [], f"ignored under results/: {ignored}"
    assert tracked == "", f"committed, yet matched by .gitignore: {tracked}"


@pytest.mark.parametrize("table", sorted(RESULTS.rglob("sweep.csv")), ids=_id)
def test_every_sweep_row_has_its_run_folder(table):
    """Every committed sweep has finished, and each of its runs has its run folder."""
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f))
    unfinished = [r["run_id"] for r in rows if r["status"] != "done"]
    missing = [r["run_id"] for r in rows
               if not all((table.parent / "runs" / r["run_id"] / n).is_file()
                          for n in ("best.par", "scenario.yaml"))]
    assert rows, f"{table.relative_to(ROOT)}: no rows"
    assert unfinished == [], f"{table.relative_to(ROOT)}: not finished: {unfinished}"
    assert missing == [], f"{table.relative_to(ROOT)}: no runs/<id>/ for {missing}"


# in-process, about 0.1 s a folder (model compile and 0.5 s of walking; measured on this
# 2-core machine under load), the first about 1 s (numba's kernels load from its cache)
@pytest.mark.parametrize("folder", RUN_FOLDERS, ids=_id)
def test_every_run_folder_simulates_from_its_own_scenario(folder):
    assert main(["simulate", str(folder / "scenario.yaml"), "--params",
                 str(folder / "best.par"), "--duration", "0.5", "--quiet"]) == 0


def _script(path: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(Path(path).stem, ROOT / path)
    assert spec and spec.loader
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _tables(md: str) -> list[str]:
    """The markdown tables of a text: runs of lines that start with `|`."""
    blocks, cur = [], []
    for line in [*md.splitlines(), ""]:
        if line.startswith("|"):
            cur.append(line)
        elif cur:
            blocks.append("\n".join(cur))
            cur = []
    return blocks


@pytest.mark.parametrize("sweep", ["sweep_study", "sweep_study_ds", "sweep_study_knee"])
def test_study_tables_are_compare_py_s(sweep):
    """Its Figures 4-5 read results/<sweep>/runs/*/evaluation.json: this waits on the
    sweep like test_every_sweep_row_has_its_run_folder."""
    tables = _tables(_script("experiments/sweep_study/compare.py").tables(RESULTS / sweep))
    doc = (ROOT / "docs" / "study.md").read_text()
    assert len(tables) == 5 and [t for t in tables if t not in doc] == []


def test_budget_scaling_tables_are_analyse_py_s():
    tables = _tables(_script("experiments/budget_scaling/analyse.py").markdown(
        json.loads((ROOT / "docs" / "budget-scaling.json").read_text())))
    doc = (ROOT / "docs" / "budget-scaling.md").read_text()
    assert len(tables) == 2 and [t for t in tables if t not in doc] == []


# what analyse.py reads from the arms' files without simulating; the scores and 30 s walks
# need a simulation each (about 15 s an arm), and `wall_s` is the arm's files' mtimes,
# which a clone does not keep
UNSIMULATED = ("name", "seeds", "generations", "evaluations", "racing", "best_objective",
               "verdict", "best_seed", "run")


def test_budget_scaling_json_is_the_arms_record(tmp_path):
    mod = _script("experiments/budget_scaling/analyse.py")
    ours = mod.record(tmp_path, score=lambda par, tmp: ({}, False))
    doc = json.loads((ROOT / "docs" / "budget-scaling.json").read_text())
    for part in ("arms", "exptrack_bound"):
        assert ([{k: r[k] for k in UNSIMULATED} for r in ours[part]]
                == [{k: r[k] for k in UNSIMULATED} for r in doc[part]]), part
    for k in ("objective", "racing_replay_on", "racing_replay",
              "first_seeds_identical_to_plain_s16", "shipped"):
        assert ours[k] == doc[k], k


def test_gait_region_table_is_analyse_py_s():
    tables = _tables(_script("experiments/gait_region/analyse.py").markdown(
        json.loads((ROOT / "docs" / "gait-region.json").read_text())))
    doc = (ROOT / "docs" / "gait-region.md").read_text()
    assert len(tables) == 14 and [t for t in tables if t not in doc] == []


def test_gait_region_knee_stages_are_the_stages_files():
    """Every stage of the KNEE_STAGED arms, in order, holds what its summary.json says; a
    tracking stage is scored over every variable, not over the knee its scenario tracks
    (rescored here, about 3 s)."""
    mod = _script("experiments/gait_region/analyse.py")
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    recs = doc["knee_stages"]
    stages = [(a, st["folder"]) for a in mod.KNEE_STAGED
              if (mod.ARMS / a / "summary.json").is_file() for st in mod._stages(mod.ARMS / a)]
    assert len(stages) >= 30 and [(r["arm"], r["stage"]) for r in recs] == stages
    for r in recs:
        s = json.loads((mod.ARMS / r["arm"] / r["stage"] / "summary.json").read_text())
        assert (r["walks_10s"], r["end_time"], r["objective"]) == \
            (not s["fell"], s["end_time"], s["fitness"])
    track = recs[0]
    assert (track["arm"], track["stage"]) == ("knee_track", "01_track")
    folder = mod.ARMS / "knee_track" / "01_track"
    every, tracked = mod.scores(folder, every_variable=True), mod.scores(folder)
    assert every == {k: track[k] for k in every}
    assert tracked["overall_r"] > 0.85 > 0.7 > every["overall_r"]


def test_gait_region_stage_checks_are_the_stages_gaits():
    """Every stage of the finished CHECKED arms, in order, has a 20-draw noise record; in the
    first stage with a fall, the earliest is what that one draw does to its best.par (one
    walk of <= 20 s), and its walk without noise scores as recorded (10 s; to 1e-6, the
    chaotic walk's last digits being the CPU's)."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.tools.robustness import check_problem
    mod = _script("experiments/gait_region/analyse.py")
    recs = json.loads((ROOT / "docs" / "gait-region.json").read_text())["stage_checks"]
    done = [a for a in mod.CHECKED if (mod.ARMS / a / "summary.json").is_file()]
    assert len(done) >= 6 and [r["stage"] for r in recs] == [
        f"{a}/{st['folder']}" for a in done for st in mod._stages(mod.ARMS / a)]
    for r in recs:
        n = r["noise"]
        assert n["arm"] == r["stage"] and n["draws"] == len(n["end_time"]) == 20
        assert n["walked"] == sum(t >= n["duration"] for t in n["end_time"])
    r = next(x for x in recs if x["noise"]["walked"] < 20)
    n, folder = r["noise"], mod.ARMS / r["stage"]
    k = int(np.argmin(n["end_time"]))
    p = build_problem(load_scenario(folder / "scenario.yaml"), init_file=str(folder / "best.par"))
    traj = check_problem(p, duration=n["duration"], draws=n["draws"], motor_noise=n["level"],
                         seed=n["seed"]).simulate(p.params.mean[None], draw=np.array([k]))
    assert bool(traj.fell[0]) and round(float(traj.end_time[0]), 4) == n["end_time"][k]
    ours, rec = mod.quiet_scores(folder), r["quiet_10s"]
    assert {k: (v or {}).get("value") for k, v in ours["features"].items()} == pytest.approx(
        {k: (v or {}).get("value") for k, v in rec["features"].items()}, rel=1e-6)
    assert {k: v for k, v in ours.items() if k != "features"} == pytest.approx(
        {k: v for k, v in rec.items() if k != "features"}, rel=1e-6)


def test_the_shipped_gaits_vasti_bear_load_only_with_the_knee_flexed_about_20_deg():
    """docs/gait-region.md, "The slack vasti": in the shipped gait's recorded 10 s walk the
    vasti reach 200 N 40-55 ms after each scored heel strike, the knee flexed 20-22 deg by
    then, though their activation is already above 0.4 (no simulation)."""
    mod = _script("experiments/gait_region/vasti_slack.py")
    r = mod.vasti_slack(ROOT / "results" / "h1922_predictive_ds" / "walk10s")
    assert r["strikes"] == 5
    assert all(40.0 <= d <= 55.0 for d in r["delay_ms"])
    assert all(20.0 <= k <= 22.0 for k in r["knee_deg"])
    assert all(a > 0.4 for a in r["activation"])


def test_gait_region_stages_are_the_staged_runs_files():
    """Each staged arm's start, then each of its finished stages, in order: what their
    history.csv and summary.json say is what the record holds, and each record's earliest
    noisy fall and its walk without noise are what its best.par does (two walks of <= 20 s
    a run)."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.tools.robustness import check_problem
    mod = _script("experiments/gait_region/analyse.py")
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    runs = [run for arm, start in mod.STAGED.items() for run in mod.stage_runs(arm, start)]
    assert len(runs) >= 3 and [r["name"] for r in doc["stages"]] == [n for _, n in runs]
    assert runs[0][1] == "exptrack_noise10" and runs[1][1] == "exptrack_staged/01_walk10s"
    for (folder, name), r in zip(runs, doc["stages"]):
        assert {k: v for k, v in r.items() if k not in ("quiet_10s", "noise")} == \
            mod.stage_files_record(folder, name)
        n = r["noise"]
        assert n["arm"] == name and len(n["end_time"]) == n["draws"] == 20
        p = build_problem(load_scenario(folder / "scenario.yaml"),
                          init_file=str(folder / "best.par"))
        k = int(np.argmin(n["end_time"]))
        noisy = check_problem(p, duration=n["duration"], draws=n["draws"],
                              motor_noise=n["level"], seed=n["seed"])
        traj = noisy.simulate(p.params.mean[None], draw=np.array([k]))
        assert round(float(traj.end_time[0]), 4) == n["end_time"][k] < n["duration"]
        quiet = check_problem(p, duration=n["duration"]).simulate(p.params.mean[None])
        assert round(float(quiet.end_time[0]), 4) == n["noise_free_end"]
    start = doc["stages"][0]["noise"]
    assert start == next(n for n in doc["noise"] if n["arm"] == start["arm"])  # the same draws


def test_gait_region_frontal_is_the_runs_stance_load():
    """The frontal records are frontal.py's, of FRONTAL_RUNS, each rebuilt from its folder's
    recorded walk (the baseline's and the flexed-knee start's rebuilt here); the hip
    moment's net is the walk's own recorded moment, and the ground's demand is larger than
    the net (the stance leg's own weight and inertia take the rest)."""
    mod = _script("experiments/gait_region/analyse.py")
    frontal = _script("experiments/gait_region/frontal.py").frontal
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    assert [r["run"] for r in doc["frontal"]] == list(mod.FRONTAL_RUNS)
    def numbers(r: dict) -> dict:
        return {k: v for k, v in {**r, **r["hip_moment"]}.items() if isinstance(v, float)}
    for rec in doc["frontal"][:2]:
        ours = frontal(rec["run"])
        assert {k: v for k, v in ours.items() if not isinstance(v, dict | float)} == \
            {k: v for k, v in rec.items() if not isinstance(v, dict | float)}
        assert numbers(ours) == pytest.approx(numbers(rec), rel=1e-9)
    for rec in doc["frontal"]:
        h = rec["hip_moment"]
        assert rec["samples"] > 100 and -0.6 < h["net"] < -0.2 and h["ground"] < h["net"]
        assert h["recorded"] == pytest.approx(h["net"], abs=0.01)
        assert 0.3 < rec["toe_lat_share"] < 0.8


def test_gait_region_double_support_is_the_runs_walks():
    """The double-support records are double_support.py's, of DOUBLE_SUPPORT_RUNS (the
    baseline's rebuilt here); the reference's window is its own, every run's legs' parts sum
    to the hips' change, and the reference's pelvis rolls the leading side up, the baseline's
    down."""
    mod = _script("experiments/gait_region/analyse.py")
    double_support = _script("experiments/gait_region/double_support.py").double_support
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    recs = doc["double_support"]
    assert [r["run"] for r in recs] == list(mod.DOUBLE_SUPPORT_RUNS)
    def leaves(x: object, at: str = "") -> dict:  # nested dicts and lists, flattened
        items = x.items() if isinstance(x, dict) else enumerate(x) if isinstance(x, list) else ()
        return {f"{at}/{k}": v for key, val in items
                for k, v in leaves(val, str(key)).items()} if items else {at: x}
    ours, theirs = leaves(double_support(recs[0]["run"])), leaves(recs[0])
    floats = [k for k, v in theirs.items() if isinstance(v, float)]
    assert {k: v for k, v in ours.items() if k not in floats} == \
        {k: v for k, v in theirs.items() if k not in floats} and len(floats) >= 14
    assert [ours[k] for k in floats] == pytest.approx([theirs[k] for k in floats], rel=1e-9)
    for r in recs:
        m = r["model"]
        assert m["hips_mm"] == pytest.approx(m["thighs_mm"] + m["shanks_mm"] + m["ankles_mm"])
        assert r["reference"] == recs[0]["reference"] and 8 <= m["end_pct"] <= 20
    ref, base = recs[0]["reference"]["obliquity"], recs[0]["model"]["obliquity"]
    assert ref[1] - ref[0] > 5 and base[1] - base[0] < -2


def test_gait_region_stage_scores_are_the_stages_files():
    """Every stage of the STAGE_SCORED arms, in order, holds what its summary.json says, an
    arm's last stage scores as the arm's own row does, and a stage walked in the middle of a
    continuation scores as its recorded walk does (one rescored here, about 3 s)."""
    mod = _script("experiments/gait_region/analyse.py")
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    recs, arms = doc["stage_scores"], {a["name"]: a for a in doc["arms"]}
    stages = [(a, st["folder"]) for a in mod.STAGE_SCORED for st in mod._stages(mod.ARMS / a)]
    assert len(stages) >= 40 and [(r["arm"], r["stage"]) for r in recs] == stages
    for r in recs:
        s = json.loads((mod.ARMS / r["arm"] / r["stage"] / "summary.json").read_text())
        assert (r["walks_10s"], r["end_time"], r["objective"]) == \
            (not s["fell"], s["end_time"], s["fitness"])
    keys = ("features", "gps", "overall_r", "pelvis_obliquity_r", "hip_adduction_r")
    for a in mod.STAGE_SCORED:
        last = [r for r in recs if r["arm"] == a][-1]
        assert {k: last[k] for k in keys} == {k: arms[a][k] for k in keys}
    mid = next(r for r in recs if r["arm"] == "hip_slant_forced2" and r["stage"] == "03_k100")
    ours = json.loads(json.dumps(mod.scores(mod.ARMS / mid["arm"] / mid["stage"])))
    assert ours == {k: mid[k] for k in ours} and ours["hip_adduction_r"] > -0.3


def test_gait_region_noise_is_the_arms_draws():
    """Every arm that walks 10 s has a record of 20 draws, its earliest recorded fall is what
    that one draw does to the committed best.par, walked alone, and its walk without noise
    ends where the record says (the baseline arm's before 20 s; two walks of <= 20 s)."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.tools.robustness import check_problem
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    assert [r["arm"] for r in doc["noise"]] == [a["name"] for a in doc["arms"] if a["walks_10s"]]
    for r in doc["noise"]:
        falls = [t for t in r["end_time"] if t < r["duration"]]
        assert r["draws"] == len(r["end_time"]) == 20 and r["walked"] + len(falls) == 20
        assert r["sideways"] <= len(falls)
    r = doc["noise"][0]
    k = int(np.argmin(r["end_time"]))
    assert r["arm"] == "baseline" and r["end_time"][k] < r["duration"]
    folder = _script("experiments/gait_region/sensitivity.py").last_stage("baseline")
    p = build_problem(load_scenario(folder / "scenario.yaml"), init_file=str(folder / "best.par"))
    noisy = check_problem(p, duration=r["duration"], draws=r["draws"], motor_noise=r["level"],
                          seed=r["seed"])
    traj = noisy.simulate(p.params.mean[None], draw=np.array([k]))
    assert bool(traj.fell[0]) and round(float(traj.end_time[0]), 4) == r["end_time"][k]
    quiet = check_problem(p, duration=r["duration"]).simulate(p.params.mean[None])  # no noise
    assert round(float(quiet.end_time[0]), 4) == r["noise_free_end"] < r["duration"]


def test_gait_region_sensitivity_is_the_arms_neighbourhood():
    """Each arm's record counts 2 steps per parameter of its scenario, and its earliest
    recorded fall is what that one step does to the committed best.par (one 10 s walk)."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    mod = _script("experiments/gait_region/sensitivity.py")
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    recs = {r["arm"]: r for r in doc["sensitivity"]}
    assert list(recs) == list(_script("experiments/gait_region/analyse.py").SENSITIVITY_ARMS)
    def problem(arm: str):
        folder = mod.last_stage(arm)
        return build_problem(load_scenario(folder / "scenario.yaml"),
                             init_file=str(folder / "best.par"))
    for arm, r in recs.items():
        p = problem(arm)
        assert r["steps"] == 2 * len(p.params.names) and 0 < r["sideways"] <= r["falls"]
    r, p = recs["baseline"], problem("baseline")
    e = r["earliest"][0]
    theta = p.params.mean.copy()
    i = p.params.names.index(e["param"])
    theta[i] += (1.0 if e["step"] == "+" else -1.0) * r["h"] * p.params.std[i]
    fit = p.fitness(p.simulate(theta[None]))
    assert bool(fit.fell[0]) and float(fit.end_time[0]) == e["end_time"]


def test_gait_region_muscle_cost_is_the_arms_cot():
    """The CoT split by muscle adds up to each arm's CoT criterion (its summary.json)."""
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    assert list(doc["muscle_cost"]) == ["baseline", "exptrack_start", "exptrack_long"]
    for arm, parts in doc["muscle_cost"].items():
        cot = json.loads((RESULTS / "gait_region" / arm / "summary.json").read_text())
        assert len(parts) == 12 and sum(parts.values()) == pytest.approx(
            cot["criteria"]["CoT"], rel=1e-12)
    mod = _script("experiments/gait_region/analyse.py")  # and it is analyse.py's, from the files
    assert mod.muscle_cost(RESULTS / "gait_region" / "baseline") == doc["muscle_cost"]["baseline"]


def test_gait_region_paths_end_at_their_arms():
    """Each line's end points are its two arms' best.par, so they score the arms' objective."""
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    objective = {a["name"]: a["objective"] for a in doc["arms"]}
    assert len(doc["paths"]) == 2
    for p in doc["paths"]:
        ends = p["points"][0], p["points"][-1]
        assert [e["a"] for e in ends] == [0.0, 1.0]
        assert [e["fitness"] for e in ends] == [objective[p["from"]], objective[p["to"]]]


def test_gait_region_json_is_the_arms_record():
    """Its arms are the committed folders under results/gait_region, and what their files
    say (budget, outcome, wall time) is what the JSON holds; the scores need a simulation."""
    mod = _script("experiments/gait_region/analyse.py")
    doc = json.loads((ROOT / "docs" / "gait-region.json").read_text())
    folders = [RESULTS / "gait_region" / n for n in mod.CHANGES]
    ours = [mod.files_record(f) for f in folders if (f / "summary.json").is_file()]
    assert ours and [{k: a[k] for k in ours[0]} for a in doc["arms"]] == ours
    assert all((ROOT / a["scenario"]).is_file() for a in doc["arms"])


def test_gait_region_shipped_is_the_shipped_gaits_walk():
    """"shipped" names committed files, the arm's own best.par, and its scores are those of
    the walks it names (no simulation: the committed trajectories)."""
    mod = _script("experiments/gait_region/analyse.py")
    rec = json.loads((ROOT / "docs" / "gait-region.json").read_text())["shipped"]
    assert rec == mod.shipped()
    assert (ROOT / rec["params"]).read_bytes() == (
        RESULTS / "gait_region" / rec["arm"] / "best.par").read_bytes()
    assert all((ROOT / rec[k]).exists() for k in ("scenario", "walk", "robustness", "before"))
    assert rec["scores"]["overall_r"] > rec["before_scores"]["overall_r"]
