"""Motor noise, initial perturbations and draws (gaitopt.controller.noise)."""

import numpy as np
import pytest

from gaitopt.controller.noise import NoiseSpec, NoisyController, aggregate
from gaitopt.controller.protocol import ConstantController


def _excitations(spec: NoiseSpec, draw: np.ndarray, nstep: int = 400, u: float = 0.5):
    ctrl = NoisyController(ConstantController(len(draw), 22, u), spec, draw, nstep=nstep,
                           nmuscle=22)
    out = [ctrl.reset(None)[0]]
    out += [ctrl.step(None)[0] for _ in range(nstep)]
    return np.stack(out, axis=1)  # (K x T x 22)


def test_motor_noise_is_proportional_and_clamped():
    draw = np.array([0, 1])
    u = _excitations(NoiseSpec(motor=0.01, draws=2), draw)
    rel = (u - 0.5) / 0.5
    assert abs(rel.std() - 0.01) < 0.0005  # 17,644 samples: SD of the SD estimate ~5e-5
    assert abs(rel.mean()) < 0.0005
    big = _excitations(NoiseSpec(motor=2.0, draws=2), draw)
    assert big.min() == 0.01 and big.max() == 1.0


def test_noise_depends_only_on_seed_and_draw():
    spec = NoiseSpec(motor=0.01, draws=3, seed=7)
    a = _excitations(spec, np.array([2, 0, 1, 0]))
    b = _excitations(spec, np.array([0, 2]))
    np.testing.assert_array_equal(a[1], a[3])  # same draw, same noise
    np.testing.assert_array_equal(a[0], b[1])  # independent of the batch around it
    assert not np.array_equal(a[0], a[1])
    other = _excitations(NoiseSpec(motor=0.01, draws=3, seed=8), np.array([0]))
    assert not np.array_equal(other[0], a[1])


def test_no_noise_leaves_the_controller_alone():
    u = _excitations(NoiseSpec(draws=2), np.array([0, 1]))
    assert (u == 0.5).all()


def test_aggregate_quantile_between_mean_and_worst():
    v = np.array([1.0, 2.0, 3.0, 10.0, 0.0, 0.0, 0.0, 4.0])
    np.testing.assert_allclose(aggregate(v, 4, "quantile", q=0.75), [4.75, 1.0])
    np.testing.assert_allclose(aggregate(v, 4, "worst"), [10.0, 4.0])


def _plain_and_noisy(duration: float, *noisy: str):
    """The shipped scenario on the shipped gait, without noise and with the ``noisy``
    overrides: (plain problem, noisy problem, the gait's (1 x P) parameters)."""
    from gaitopt.controller.params import read_par
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO, SHIPPED

    over = [f"simulation.duration={duration}"]
    plain = build_problem(load_scenario(SCENARIO, over))
    par = read_par(SHIPPED / "best.par")
    theta = np.array([par.best[n] for n in plain.params.names])[None]
    return plain, build_problem(load_scenario(SCENARIO, [*over, *noisy])), theta


def test_draws_are_extra_worlds_and_reproduce():
    plain, noisy, theta = _plain_and_noisy(
        2.0, "objective.draws=3", "objective.aggregate=worst",
        "objective.noise={motor: 0.05, initial: 0.002, seed: 1}")
    cost0 = plain.cost(theta)[0]
    # the three draws, each simulated alone, and the aggregate over them
    single = [noisy.fitness(noisy.simulate(theta, draw=np.array([d]))).total[0]
              for d in range(3)]
    cost, failed, extras = noisy.cost(np.repeat(theta, 2, axis=0))
    # alone or in a batch of 6 worlds: equal to rounding (the batch size changes the last
    # bits, 1e-14, as it did before draws existed)
    np.testing.assert_allclose(cost, [max(single)] * 2, rtol=1e-12)
    assert len(set(single)) == 3 and cost0 not in single
    assert failed.tolist() == [False, False] and extras["speed"].shape == (2,)


def test_quiet_draw_is_the_walk_without_noise():
    from gaitopt.errors import ScenarioError
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO

    plain, quiet, theta = _plain_and_noisy(
        1.0, "objective.draws=3",
        "objective.noise={motor: 0.05, initial: 0.002, seed: 1, quiet: true}")
    ref = plain.simulate(theta)
    q = [quiet.simulate(theta, draw=np.array([d])) for d in range(3)]
    np.testing.assert_array_equal(q[0].qpos, ref.qpos)  # draw 0: bit for bit the quiet walk
    np.testing.assert_array_equal(q[0].excitation, ref.excitation)
    assert not np.array_equal(q[1].qpos, ref.qpos) and not np.array_equal(q[1].qpos, q[2].qpos)
    with pytest.raises(ScenarioError, match=r"objective\.noise\.quiet: .*got draws 1"):
        load_scenario(SCENARIO, ["objective.noise={motor: 0.01, quiet: true}"])


def _cli(*args, cwd):
    """gaitopt as a subprocess in ``cwd``: (return code, stderr, the last stdout line's JSON
    or None)."""
    import json
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-m", "gaitopt.cli", *map(str, args)],
                       capture_output=True, text=True, cwd=cwd, timeout=300)
    last = r.stdout.splitlines()[-1] if "--json" in args and r.stdout else None
    return r.returncode, r.stderr, json.loads(last) if last else None


def _tiny_run(tmp_path, generations, noise):
    """A 1-seed, 4-candidate, 1 s run with 2 draws of ``noise`` into tmp_path/a."""
    from tests.shared import SCENARIO, SHIPPED
    return _cli("run", SCENARIO, "--seeds", "1", "--generations", generations,
                "--init", SHIPPED / "best.par", "--set", "simulation.duration=1.0",
                "--set", "optimizer.popsize=4", "--set", "optimizer.sigma=0.03",
                "--set", "optimizer.init_use_best=true", "--set", "objective.draws=2",
                "--set", f"objective.noise={noise}", "--out", "a", "--json", cwd=tmp_path)


def test_run_with_draws_books_the_draws_and_reproduces(tmp_path):
    rc, err, s = _tiny_run(tmp_path, 2, "{motor: 0.01}")
    assert rc == 0, err
    assert "note" not in s  # the re-simulated draws give the optimiser's fitness
    assert s["draws"]["n"] == 2 and len(s["draws"]["fitness"]) == 2
    assert s["fitness"] == sum(s["draws"]["fitness"]) / 2
    assert s["simulations"] == 2 * s["evaluations"] == 2 * 2 * 4
    # `simulate` with the run's own scenario gives the optimiser's fitness over the draws
    rc, err, sim = _cli("simulate", "a/scenario.yaml", "--params", "a/best.par", "--json",
                        cwd=tmp_path)
    assert rc == 0, err
    assert sim["draws"]["objective"] == s["fitness"]
    # its trajectory is draw 0, simulated alone (a batch of 1: equal to rounding)
    assert sim["fitness"] == pytest.approx(s["draws"]["fitness"][0], rel=1e-12)


def test_robustness_command_counts_walking_draws(capsys):
    import json

    from gaitopt.cli import main
    from tests.shared import SCENARIO, SHIPPED
    common = ["robustness", str(SCENARIO), "--params", str(SHIPPED / "best.par"), "--long", "2",
              "--noisy", "2", "--perturbed", "2", "--draws", "3", "--json"]
    assert main([*common, "--level", "0"]) == 0
    calm = json.loads(capsys.readouterr().out.splitlines()[-1])
    # without noise every draw is the shipped gait, which walks
    assert [calm[k]["walked"] for k in ("long", "motor_noise", "param_noise")] == [1, 3, 3]
    assert calm["motor_noise"]["end_time"] == [2.0] * 3
    # the long run again at half the engine's timestep: another trajectory of the same gait
    half, long = calm["half_timestep"], calm["long"]
    assert half["timestep"] == long["timestep"] / 2 == 0.00125
    assert half["speed"] != long["speed"] and half["duration"] == long["duration"] == 2
    assert main([*common, "--level", "0.3"]) == 0
    rough = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert rough["param_noise"]["walked"] == 0  # 30 % on every parameter fells it in 0.5 s
    assert max(rough["param_noise"]["end_time"]) < 2.0
    assert main([*common, "--draws", "0"]) == 2
    assert capsys.readouterr().err.strip() == (
        "gaitopt: gaitopt robustness: --draws: expected an integer >= 1, got 0")


def test_initial_perturbation_moves_the_hinges_only():
    from gaitopt.controller.params import read_par
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO, SHIPPED

    plain = build_problem(load_scenario(SCENARIO))
    noisy = build_problem(load_scenario(SCENARIO, [
        "objective.draws=2", "objective.noise={initial: 0.01}"]))
    par = read_par(SHIPPED / "best.par")
    theta = np.repeat(np.array([par.best[n] for n in plain.params.names])[None], 3, axis=0)
    q0, v0 = plain.initial_qpos(theta)
    q, v = noisy.initial_qpos(theta, np.array([0, 1, 0]))
    d = q - q0
    slides = [plain.model.dof(n) for n in ("pelvis_tx", "pelvis_ty", "pelvis_tz")]
    assert (d[:, slides] == 0).all() and (v == v0).all()
    hinges = np.setdiff1d(np.arange(d.shape[1]), slides)
    assert 0.005 < d[:, hinges].std() < 0.02  # SD 0.01 rad over 16 hinges
    np.testing.assert_array_equal(d[0], d[2])
    assert (d[0, hinges] != d[1, hinges]).all()


def test_reseed_by_generation_derives_new_fixed_draws():
    from gaitopt.controller.params import read_par
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO, SHIPPED

    over = ["simulation.duration=1.0", "objective.draws=2"]
    fixed = build_problem(load_scenario(SCENARIO, [
        *over, "objective.noise={motor: 0.05, seed: 4}"]))
    reseed = build_problem(load_scenario(SCENARIO, [
        *over, "objective.noise={motor: 0.05, seed: 4, reseed: generation}"]))
    par = read_par(SHIPPED / "best.par")
    theta = np.array([par.best[n] for n in fixed.params.names])[None]
    c0, _, e0 = reseed.cost(theta, generation=0)
    c1, _, e1 = reseed.cost(theta, generation=1)
    assert c0[0] != c1[0] and e0["noise_seed"][0] != e1["noise_seed"][0]
    assert reseed.cost(theta, generation=1)[0][0] == c1[0]  # reproducible
    # fixed draws: the generation changes nothing, and no seed is booked
    f0, _, fe = fixed.cost(theta, generation=0)
    assert fixed.cost(theta, generation=7)[0][0] == f0[0] and "noise_seed" not in fe
    assert f0[0] not in (c0[0], c1[0])
    # the booked seed with fixed draws reproduces generation 1's cost
    again = build_problem(load_scenario(SCENARIO, [
        *over, f"objective.noise={{motor: 0.05, seed: {int(e1['noise_seed'][0])}}}"]))
    assert again.cost(theta)[0][0] == c1[0]


def test_reseed_is_checked_and_refused_by_a_sweep(tmp_path):
    from gaitopt.errors import ScenarioError
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.sweep.engine import run_group
    from tests.shared import SCENARIO

    with pytest.raises(ScenarioError, match=r"objective\.noise\.reseed.*'sometimes'"):
        load_scenario(SCENARIO, ["objective.noise={motor: 0.01, reseed: sometimes}"])
    base = build_problem(load_scenario(SCENARIO, [
        "objective.noise={motor: 0.01, reseed: generation}"]))
    with pytest.raises(ScenarioError, match="a sweep simulates its runs' draws together"):
        run_group(base, [], root=tmp_path, max_parallel=1)


def test_run_with_reseed_books_the_best_generations_seed(tmp_path):
    rc, err, s = _tiny_run(tmp_path, 3, "{motor: 0.05, reseed: generation}")
    assert rc == 0, err
    assert "note" not in s and s["noise_seed"] > 0  # the best's draws re-simulated
    assert s["seeds"]["1"]["noise_seed"] == s["noise_seed"]
    rc, err, sim = _cli("simulate", "a/scenario.yaml", "--params", "a/best.par", "--json",
                        "--set", f"objective.noise.seed={s['noise_seed']}",
                        "--set", "objective.noise.reseed=never", cwd=tmp_path)
    assert rc == 0, err
    assert sim["draws"]["objective"] == s["fitness"]
    rc, err, _ = _cli("simulate", "a/scenario.yaml", "--params", "a/best.par", "--quiet",
                      cwd=tmp_path)
    assert rc == 0 and "which no generation met" in err


def test_validation_is_checked():
    from gaitopt.errors import ScenarioError
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO

    with pytest.raises(ScenarioError, match=r"objective\.noise\.validate: fresh draws need noise"):
        load_scenario(SCENARIO, ["objective.noise={validate: 4}"])
    with pytest.raises(ScenarioError, match=r"objective\.noise\.validate: expected an integer"):
        load_scenario(SCENARIO, ["objective.noise={motor: 0.01, validate: -1}"])


def test_run_with_validation_keeps_the_best_on_fresh_draws(tmp_path):
    from gaitopt.controller.params import read_par
    rc, err, s = _tiny_run(tmp_path, 2, "{motor: 0.05, reseed: generation, validate: 3}")
    assert rc == 0, err
    v = s["validation"]
    assert v["draws"] == 3 and [c["candidate"] for c in v["candidates"]] == ["best", "mean"]
    assert v["chosen"]["fitness"] == min(c["fitness"] for c in v["candidates"])
    # the summary's fitness is the chosen one's over the validation draws, re-simulated
    assert "note" not in s and s["fitness"] == v["chosen"]["fitness"] and s["draws"]["n"] == 3
    assert s["noise_seed"] == v["seed"] and s["simulations"] == 2 * s["evaluations"]
    assert v["simulations"] == 2 * 3  # best and mean of 1 seed, 3 draws each
    # best.par is the chosen column of the seed's own file (best, or the CMA-ES mean)
    root, own = read_par(tmp_path / "a" / "best.par"), read_par(
        tmp_path / "a" / "seeds" / "001" / "best.par")
    column = {"best": own.best, "mean": own.mean}[v["chosen"]["candidate"]]
    assert root.best == column
    sets = [a for kv in s["reproduce"] for a in ("--set", kv)]
    rc, err, sim = _cli("simulate", "a/scenario.yaml", "--params", "a/best.par", "--json",
                        *sets, cwd=tmp_path)
    assert rc == 0, err
    assert sim["draws"]["objective"] == s["fitness"]
    assert "reproduce" not in err  # with those settings `simulate` has nothing to warn about


def test_validation_chooses_the_lower_of_best_and_mean():
    from gaitopt.controller.params import read_par
    from gaitopt.optimiser import LockstepCMA, OptimizerConfig
    from gaitopt.optimiser.validation import choose
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO, SHIPPED

    problem = build_problem(load_scenario(SCENARIO, [
        "simulation.duration=1.0", "objective.noise={motor: 0.01, validate: 2}"]))
    spec = problem.params
    par = read_par(SHIPPED / "best.par")
    walk = np.array([par.best[n] for n in spec.names])
    fall = np.clip(walk * 1.3, spec.lower, spec.upper)  # 30 % on every parameter: falls
    for best, mean, chosen in ((fall, walk, "mean"), (walk, fall, "best")):
        opt = LockstepCMA(mean, spec.std, spec.lower, spec.upper,
                          config=OptimizerConfig(seeds=1, sigma=0.1))  # mean: `mean`
        opt.best_x[opt.seeds[0]] = best
        c = choose(problem, opt)
        assert c.candidate == chosen and np.array_equal(c.x, walk)
        scores = {s["candidate"]: s for s in c.scores}
        assert scores[chosen]["fitness"] < scores[{"best": "mean", "mean": "best"}[chosen]][
            "fitness"] and scores[chosen]["fell"] == 0.0


def test_robustness_writes_its_record_and_survival_figure(tmp_path, capsys):
    import json

    from gaitopt.cli import main
    from tests.shared import SCENARIO, SHIPPED
    out = tmp_path / "check"
    args = ["robustness", str(SCENARIO), "--params", str(SHIPPED / "best.par"), "--long", "1",
            "--noisy", "1", "--perturbed", "1", "--draws", "2", "--level", "0.3", "--json",
            "--out", str(out)]
    assert main(args) == 0
    printed = json.loads(capsys.readouterr().out.splitlines()[-1])
    record = json.loads((out / "robustness.json").read_text())
    assert {k: record[k] for k in printed} == printed  # the printed summary, and more
    assert set(record) == {"scenario", "params", "overrides", "long", "half_timestep",
                           "motor_noise", "param_noise"}
    assert record["half_timestep"]["timestep"] == 0.00125 and record["params"].endswith(".par")
    assert record["motor_noise"]["draws"] == 2 and record["param_noise"]["param_noise"] == 0.3
    assert (out / "robustness.png").read_bytes()[:4] == b"\x89PNG"
    before = (out / "robustness.json").read_bytes()
    assert main(args) == 2  # a second check never overwrites the first
    assert "holds a robustness check (robustness.json, robustness.png)" in capsys.readouterr().err
    assert (out / "robustness.json").read_bytes() == before


def test_robustness_runs_only_the_named_checks(tmp_path, capsys):
    import json

    from gaitopt.cli import main
    from tests.shared import SCENARIO, SHIPPED
    args = ["robustness", str(SCENARIO), "--params", str(SHIPPED / "best.par"), "--long", "1",
            "--noisy", "1", "--draws", "2", "--json"]
    out = tmp_path / "check"
    assert main([*args, "--checks", "motor_noise,long", "--out", str(out)]) == 0
    printed = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert set(printed) == {"long", "motor_noise"} and printed["motor_noise"]["draws"] == 2
    assert set(json.loads((out / "robustness.json").read_text())) == {
        "scenario", "params", "overrides", "long", "motor_noise"}
    assert (out / "robustness.png").is_file()
    assert main([*args, "--checks", "long,param_nosie"]) == 2
    assert capsys.readouterr().err.strip() == (
        "gaitopt: gaitopt robustness: --checks: expected some of long,half_timestep,"
        "motor_noise,param_noise (comma-separated), got 'long,param_nosie'")
