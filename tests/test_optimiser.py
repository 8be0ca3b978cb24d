"""Lockstep CMA-ES on analytic functions; checkpoints; a tiny real run end to end."""

import json
import os
import signal
import subprocess
import sys

import numpy as np
import pytest

from gaitopt.optimiser import LockstepCMA, OptimizerConfig, StopReason, state


def rosenbrock(X):
    f = (100 * (X[:, 1:] - X[:, :-1] ** 2) ** 2 + (1 - X[:, :-1]) ** 2).sum(axis=1)
    return f, np.zeros(len(X), bool), {"x0": X[:, 0]}


def _opt(seeds=3, generations=60, first_seed=1, **kw):
    cfg = OptimizerConfig(seeds=seeds, first_seed=first_seed, generations=generations, **kw)
    P = 5
    return LockstepCMA(np.zeros(P), np.full(P, 0.5), np.full(P, -5.0), np.full(P, 5.0),
                       config=cfg)


def test_rosenbrock_converges_and_popsize_default():
    opt = _opt(generations=400)
    assert opt.lam == 4 + int(np.floor(3 * np.log(5)))
    opt.run(rosenbrock)
    assert min(opt.best_f.values()) < 1e-6
    assert all(r is not StopReason.RUNNING for r in opt.stop_reason.values())


def test_seeds_are_reproducible_and_independent_of_interleaving():
    a, b = _opt(seeds=3), _opt(seeds=3)
    a.run(rosenbrock)
    b.run(rosenbrock)
    assert [h.best for h in a.history[2]] == [h.best for h in b.history[2]]
    alone = _opt(seeds=1, first_seed=2)  # seed 2 run on its own
    alone.run(rosenbrock)
    assert [h.best for h in alone.history[2]] == [h.best for h in a.history[2]]
    assert a.history[1][-1].best != a.history[2][-1].best


def test_hand_driven_ask_tell_equals_step():
    """pycma's loop with the evaluation outside: ask, cost, tell is `step`, bit for bit."""
    kw = {"seeds": 3, "generations": 40, "stop_window": 5, "min_progress": 1e-2}
    a, b = _opt(**kw), _opt(**kw)
    a.run(rosenbrock)
    while b.running:
        X = b.ask()
        assert X.shape == (len(b.running) * b.lam, 5)
        np.testing.assert_array_equal(b.ask(), X)  # until tell, the same candidates
        b.tell(*rosenbrock(X))
    assert len({len(h) for h in a.history.values()}) > 1  # seeds stopped at different times
    assert b.generation == a.generation and b.failed_total == a.failed_total
    for s in a.seeds:
        assert b.history[s] == a.history[s] and b.stop_reason[s] is a.stop_reason[s]
        assert b.best_f[s] == a.best_f[s] and b.best_extras[s] == a.best_extras[s]
        np.testing.assert_array_equal(b.best_x[s], a.best_x[s])
        np.testing.assert_array_equal(b.es[s].mean, a.es[s].mean)
        np.testing.assert_array_equal(b.es[s].sm.C, a.es[s].sm.C)
        assert b.es[s].sigma == a.es[s].sigma
    c = _opt(seeds=2)
    with pytest.raises(RuntimeError, match=r"^tell\(\): nothing was asked$"):
        c.tell(np.ones(0), np.zeros(0, bool), {})
    c.ask()
    with pytest.raises(ValueError, match=r"^tell\(\): expected 16 costs \(the candidates of the "
                       r"last ask\), got shape \(15,\)$"):
        c.tell(np.ones(15), np.zeros(15, bool), {})


def test_ctrl_c_during_ask_waits_until_ask_is_done(tmp_path):
    """A signal in the middle of pycma's ask is raised after it; the checkpoint then holds
    the asked candidates, and the resumed run ends as an uninterrupted one."""
    opt, full = _opt(seeds=2, generations=6), _opt(seeds=2, generations=6)
    full.run(rosenbrock)
    for _ in range(2):
        opt.step(rosenbrock)
    ask = opt.es[1].ask

    def ask_with_ctrl_c(*args, **kw):
        os.kill(os.getpid(), signal.SIGINT)
        return ask(*args, **kw)

    opt.es[1].ask = ask_with_ctrl_c
    with pytest.raises(KeyboardInterrupt):
        opt.ask()
    del opt.es[1].ask
    assert sorted(opt.asked) == [1, 2] and opt.generation == 2  # both seeds asked
    resumed = state.loads(opt.dumps(), where="c.json")
    resumed.run(rosenbrock)
    for s in full.seeds:
        assert resumed.history[s] == full.history[s]


def test_merge_and_extend_equal_one_longer_lockstep_run():
    full = _opt(seeds=3, generations=9)
    full.run(rosenbrock)
    parts = [_opt(seeds=1, first_seed=1, generations=6), _opt(seeds=2, first_seed=2,
                                                              generations=6)]
    for p in parts:
        p.run(rosenbrock)
    with pytest.raises(ValueError, match="overlap or leave gaps"):
        LockstepCMA.merge([parts[1], parts[1]])
    merged = LockstepCMA.merge(parts)
    assert merged.seeds == [1, 2, 3] and merged.config == _opt(seeds=3, generations=6).config
    merged.extend(9)
    assert merged.running == [1, 2, 3]
    merged = state.loads(merged.dumps(), where="m.json")
    merged.run(rosenbrock)
    for s in full.seeds:
        assert merged.history[s] == full.history[s]
        np.testing.assert_array_equal(merged.best_x[s], full.best_x[s])
    merged.extend(5)
    assert not merged.running


def test_resume_3_plus_3_equals_6(tmp_path):
    full = _opt(generations=6)
    full.run(rosenbrock)
    part = _opt(generations=6)
    for _ in range(3):
        part.step(rosenbrock)
    (tmp_path / "c.pkl").write_bytes(part.dumps())
    resumed = state.load(tmp_path / "c.pkl")
    resumed.run(rosenbrock)
    for s in full.seeds:
        assert [h.best for h in resumed.history[s]] == [h.best for h in full.history[s]]
        np.testing.assert_array_equal(resumed.best_x[s], full.best_x[s])


def _interrupted_at(call, error):
    """rosenbrock, except that its ``call``-th call (1-based) raises ``error()``."""
    calls = {"n": 0}

    def cost(X):
        calls["n"] += 1
        if calls["n"] == call:
            raise error()
        return rosenbrock(X)
    return cost


def _checkpoint_on_interrupt(cost, tmp_path) -> LockstepCMA:
    """Run 6 generations of `cost` until it is interrupted; the checkpoint it left, loaded."""
    saved = {}
    opt = _opt(generations=6, checkpoint_every=100)
    with pytest.raises(KeyboardInterrupt):
        opt.run(cost, checkpoint=lambda b: saved.update(b=b))
    (tmp_path / "c.pkl").write_bytes(saved["b"])
    return state.load(tmp_path / "c.pkl")


def test_interrupt_checkpoints_the_last_finished_generation(tmp_path):
    resumed = _checkpoint_on_interrupt(_interrupted_at(4, KeyboardInterrupt), tmp_path)
    assert resumed.generation == 3
    resumed.run(rosenbrock)
    full = _opt(generations=6)
    full.run(rosenbrock)
    assert [h.best for h in resumed.history[1]] == [h.best for h in full.history[1]]


def _numba_interrupt() -> SystemError:
    err = SystemError("returned a result with an exception set")
    err.__cause__ = KeyboardInterrupt()
    return err


def test_an_interrupt_that_numba_turned_into_a_system_error_still_checkpoints(tmp_path):
    # Ctrl-C while a compiled function calls back into Python surfaces as a SystemError
    # caused by the KeyboardInterrupt (seen in a background run); other SystemErrors pass.
    resumed = _checkpoint_on_interrupt(_interrupted_at(3, _numba_interrupt), tmp_path)
    assert resumed.generation == 2
    saved = {}
    with pytest.raises(SystemError, match="a real fault"):
        _opt(generations=2).run(_interrupted_at(1, lambda: SystemError("a real fault")),
                                checkpoint=lambda b: saved.update(b=b))
    assert saved == {}


def test_failures_must_be_finite_and_are_counted():
    opt = _opt(seeds=1, generations=2)

    def nan_eval(X):
        return np.full(len(X), np.nan), np.ones(len(X), bool), {}

    with pytest.raises(ValueError, match="non-finite"):
        opt.step(nan_eval)

    def failing(X):
        f, _, e = rosenbrock(X)
        failed = np.zeros(len(X), bool)
        failed[0] = True
        f[0] = 1000.0
        return f, failed, e

    opt2 = _opt(seeds=1, generations=2)
    opt2.run(failing)
    assert opt2.failed_total == 2 and opt2.history[1][0].failed == 1


def test_no_progress_stop():
    # random fitness in [1, 2): the best-so-far creeps towards 1, pycma sees no flat fitness
    def noise(seed):
        rng = np.random.default_rng(seed)
        return lambda X: (1 + rng.random(len(X)), np.zeros(len(X), bool), {})
    opt = _opt(seeds=1, generations=500, stop_window=5, min_progress=1e-2)
    opt.run(noise(0))
    assert opt.stop_reason[1] is StopReason.NO_PROGRESS and opt.generation == 6
    slow = _opt(seeds=1, generations=30, stop_window=5, min_progress=0.0)
    slow.run(noise(0))  # the same fitness without the rule: it runs to its limit
    assert slow.stop_reason[1] is StopReason.MAX_GENERATIONS


def _run(tmp_path, *args):
    return subprocess.run([sys.executable, "-m", "gaitopt.cli", "run", *args, "--json"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=300)


def test_tiny_run_end_to_end_reproduces_and_resumes(tmp_path):
    from tests.shared import SCENARIO, SCONE_PAR
    common = [str(SCENARIO), "--seeds", "2", "--generations", "2", "--init", str(SCONE_PAR),
              "--set", "simulation.duration=1.0", "--set", "optimizer.popsize=6"]
    r1 = _run(tmp_path, *common, "--out", "a")
    r2 = _run(tmp_path, *common, "--out", "b")
    assert r1.returncode == 0, r1.stderr
    s1, s2 = (json.loads(r.stdout.splitlines()[-1]) for r in (r1, r2))
    assert s1["fitness"] == s2["fitness"] and s1["generations"] == 2
    h1 = (tmp_path / "a" / "seeds" / "001" / "history.csv").read_text()
    assert h1 == (tmp_path / "b" / "seeds" / "001" / "history.csv").read_text()
    for f in ("summary.json", "best.par", "trajectory.npz", "coordinates.sto", "model.xml",
              "scenario.yaml", "checkpoint.json", "run.log", "seeds/002/best.par"):
        assert (tmp_path / "a" / f).is_file(), f
    ckpt = (tmp_path / "a" / "checkpoint.json").read_text()  # no path of this machine
    assert str(tmp_path) not in ckpt and str(SCONE_PAR.parent) not in ckpt
    # resume the finished run with a higher generation limit: 2 + 1 = 3 generations
    r3 = subprocess.run([sys.executable, "-m", "gaitopt.cli", "run", "--resume", "a",
                         "--generations", "3", "--json"], capture_output=True, text=True,
                        cwd=tmp_path, timeout=300)
    assert r3.returncode == 0, r3.stderr
    assert json.loads(r3.stdout.splitlines()[-1])["generations"] == 3
    r4 = _run(tmp_path, *common[:-4], "--generations", "3", "--set", "simulation.duration=1.0",
              "--set", "optimizer.popsize=6", "--out", "c")
    assert json.loads(r4.stdout.splitlines()[-1])["fitness"] == json.loads(
        r3.stdout.splitlines()[-1])["fitness"]


def test_sigterm_writes_the_checkpoint_and_exits_130(tmp_path):
    import signal

    from tests.shared import SCENARIO
    p = subprocess.Popen([sys.executable, "-m", "gaitopt.cli", "run", str(SCENARIO), "--seeds", "1",
                          "--generations", "1000", "--set", "simulation.duration=0.3",
                          "--set", "optimizer.popsize=4", "--out", "r"], cwd=tmp_path,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    gens = 0
    for line in p.stderr:  # progress lines: at the third, generations 1 and 2 are complete
        gens += line.lstrip().startswith("gen ")
        if gens == 3:
            break
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    assert gens == 3 and p.returncode == 130, err
    assert "checkpoint was written" in err
    opt = state.load(tmp_path / "r" / "checkpoint.json")
    assert opt.generation >= 2 and (tmp_path / "r" / "seeds" / "001" / "history.csv").is_file()


def _shifted(X):
    """rosenbrock, with a known `fell` flag per candidate (x0 > 2) for the diagnostics."""
    f, failed, extras = rosenbrock(X)
    return f, failed, {**extras, "fell": X[:, 0] > 2.0}


def test_racing_off_or_late_equals_a_plain_run_and_survivors_keep_their_history():
    from gaitopt.optimiser import RacingConfig
    plain = _opt(seeds=8, generations=30)
    plain.run(_shifted)
    late = _opt(seeds=8, generations=30, racing=RacingConfig(at=(40,)))  # never reached
    late.run(_shifted)
    for s in plain.seeds:
        assert [h.best for h in late.history[s]] == [h.best for h in plain.history[s]]
        np.testing.assert_array_equal(late.best_x[s], plain.best_x[s])
    raced = _opt(seeds=8, generations=30, racing=RacingConfig(at=(5, 10), keep=0.5))
    raced.run(_shifted)
    stops = [raced.stop_reason[s] for s in raced.seeds]
    assert stops.count(StopReason.RACED) == 6  # 8 -> 4 at generation 5 -> 2 at 10
    # the raced-out seeds at 5 are the 4 worst by best-so-far after 5 generations
    at5 = sorted(plain.seeds, key=lambda s: (plain.history[s][4].best_so_far, s))
    assert {s for s in raced.seeds if len(raced.history[s]) == 5} == set(at5[4:])
    for s in raced.seeds:  # a seed's history does not depend on who raced beside it
        n = len(raced.history[s])
        assert n in (5, 10, 30)
        assert [h.best for h in raced.history[s]] == [h.best for h in plain.history[s][:n]]
    assert sum(len(h) for h in raced.history.values()) * raced.lam == (4 * 5 + 2 * 10 + 2 * 30
                                                                        ) * raced.lam


def test_racing_resumes_exactly_and_seeds_get_diagnostics_and_verdicts(tmp_path):
    from gaitopt.optimiser import RacingConfig
    from gaitopt.optimiser.diagnostics import seed_diagnostics
    cfg = {"seeds": 4, "generations": 12, "racing": RacingConfig(at=(4,), rank="recent",
                                                                 window=3)}
    full, first3 = _opt(**cfg), []
    full.run(lambda X: (first3.append(X[:full.lam]) if len(first3) < 3 else None) or _shifted(X))
    part = _opt(**cfg)
    for _ in range(3):  # checkpointed before the race, resumed through it
        part.step(_shifted)
    (tmp_path / "c.json").write_bytes(part.dumps())
    resumed = state.load(tmp_path / "c.json")
    resumed.run(_shifted)
    assert resumed.stop_reason == full.stop_reason
    for s in full.seeds:
        assert resumed.history[s] == full.history[s]
    d = {s: seed_diagnostics(full, s) for s in full.seeds}
    assert sorted(v["verdict"] for v in d.values()) == ["budget", "budget", "raced", "raced"]
    h = full.history[full.best_seed][-1]
    assert h.axis_ratio >= 1.0 and 0 < h.std_ratio and 0 < h.shrink < 1
    assert [g.fell for g in full.history[1][:3]] == [np.mean(x[:, 0] > 2.0) for x in first3]
    es = full.es[full.best_seed]  # the recorded ratio is pycma's covariance axes
    assert h.axis_ratio == pytest.approx(np.sqrt(es.sm.condition_number))


def test_racing_config_is_checked():
    from gaitopt.errors import ScenarioError
    from gaitopt.optimiser import RacingConfig
    with pytest.raises(ScenarioError, match=r"optimizer.racing.at: expected increasing"):
        RacingConfig(at=(10, 5))
    with pytest.raises(ScenarioError, match=r"optimizer.racing.keep"):
        RacingConfig(at=(10,), keep=1.5)


_HASHED = """
import sys
import numpy as np
from gaitopt.optimiser import LockstepCMA, OptimizerConfig
from gaitopt.optimiser.state import loads
def f(X):  # a cost near tight bounds: pycma's boundary transformation is not the identity
    return ((X - 0.45) ** 2).sum(axis=1), np.zeros(len(X), bool), {}
mode, path = sys.argv[1], sys.argv[2]
if mode == "load":
    opt = loads(open(path, "rb").read(), where=path)
else:
    opt = LockstepCMA(np.full(6, 0.4), np.full(6, 0.3), np.full(6, -0.5), np.full(6, 0.5),
                      config=OptimizerConfig(seeds=2, generations=20))
    for _ in range(4):
        opt.step(f)
    opt.ask()
    if mode == "save":  # interrupted between ask and tell
        open(path, "wb").write(opt.dumps())
        raise SystemExit
opt.tell(*f(opt.ask()))
print(opt.ask().tobytes().hex())
"""


def test_a_resume_between_ask_and_tell_is_exact_in_another_process(tmp_path):
    """pycma keys its asked solutions by a hash that Python salts per process."""
    ckpt = tmp_path / "c.json"

    def run(mode: str, seed: str) -> str:
        env = {**os.environ, "PYTHONHASHSEED": seed}
        r = subprocess.run([sys.executable, "-c", _HASHED, mode, str(ckpt)], env=env,
                           capture_output=True, text=True, check=True)
        return r.stdout.strip()
    whole = run("whole", "1")
    run("save", "1")
    assert run("load", "2") == whole  # another salt: the keys are made anew on load
