"""The budget study's table, JSON and figure from its finished arms (docs/budget-scaling.md).

    python experiments/budget_scaling/analyse.py           (from the repository root)
    python experiments/budget_scaling/analyse.py --tables  (the doc's tables, from the JSON)

Reads results/budget_scaling/<arm>/ (summary.json, trajectory.npz, seeds/*/history.csv),
scores each best gait as `gaitopt report` does (10 s, 2 cycles dropped, 5 averaged),
simulates it for 30 s, and replays the racing rules on the largest plain arm's per-seed
histories: seeds are independent (each has its own generator), so a raced run's
survivors are exactly those seeds of the plain run, stopped at the rungs (tested in
tests/test_optimiser.py). Writes docs/budget-scaling.json and docs/budget-scaling.png;
`--tables` prints docs/budget-scaling.md's tables from that JSON, without simulating.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from gaitopt.cli import main  # noqa: E402
from gaitopt.report.load import load_run  # noqa: E402

ARMS = ROOT / "results" / "budget_scaling"
OBJECTIVE = {"CoT": 1, "MusAct": 1.5, "HeadStab": 1.5, "FGImpact": 1}
SCENARIO = "scenarios/h1922_predictive.yaml"
Score = Callable[[Path, Path], tuple[dict, bool]]  # a .par's scores and whether it walks 30 s
JSON = ROOT / "docs" / "budget-scaling.json"


def _walks_30s(par: Path) -> bool:
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
        assert main(["simulate", str(ROOT / "scenarios" / "h1922.yaml"), "--params", str(par),
                     "--duration", "30", "--json", "--quiet"]) == 0
    s = json.loads(out.getvalue().strip().splitlines()[-1])
    return not s["fell"]


def _histories(arm: Path) -> dict[int, list[dict]]:
    out = {}
    for d in sorted((arm / "seeds").iterdir()):
        with open(d / "history.csv", newline="") as f:
            out[int(d.name)] = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return out


def replay_racing(hist: dict[int, list[dict]], at: tuple[int, ...], keep: float,
                  rank: str, window: int = 10) -> tuple[float, int]:
    """(best objective, seed-generations) of racing the plain arm's seeds."""
    alive, used = list(hist), {}
    for g in at:
        def score(s: int, g: int = g) -> float:
            h = hist[s][:g]
            return h[-1]["best_so_far"] if rank == "best" else (
                sum(r["best"] for r in h[-window:]) / len(h[-window:]))
        alive.sort(key=lambda s: (score(s), s))
        n = max(1, math.ceil(keep * len(alive)))
        for s in alive[n:]:
            used[s] = g
        alive = alive[:n]
    for s in alive:
        used[s] = len(hist[s])
    best = min(hist[s][used[s] - 1]["best_so_far"] for s in hist)
    return best, sum(used.values())


def _score(par: Path, tmp: Path) -> tuple[dict, bool]:
    """The gait of a .par scored as `gaitopt report` does (10 s), and whether it walks 30 s."""
    out = tmp / par.parent.name
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        assert main(["simulate", str(ROOT / SCENARIO), "--params", str(par), "--out",
                     str(out), "--quiet"]) == 0
    ev = load_run(out).evaluation
    scores = {"overall_r": ev.overall_r, "overall_rmse_sd": ev.overall_rmse_sd,
              "category_r": {k: v for k, v in ev.category_r.items() if not math.isnan(v)}}
    return scores, _walks_30s(par)


def arm_record(arm: Path, tmp: Path, *, seeds: int | None = None, score: Score = _score
               ) -> dict:
    """A finished arm, or (seeds) the plain arm of its first `seeds` seeds; `score(par, tmp)`
    gives its gait's scores and whether it walks 30 s (`_score`: by simulating)."""
    s = json.loads((arm / "summary.json").read_text())
    ks = sorted(int(k) for k in s["seeds"])[:seeds]
    best = min(ks, key=lambda k: (s["seeds"][str(k)]["best"], k))
    rec = s["seeds"][str(best)]
    wall = (arm / "summary.json").stat().st_mtime - (arm / "versions.json").stat().st_mtime
    derived = seeds is not None
    scores, walks = score(arm / "seeds" / f"{best:03d}" / "best.par", tmp / f"{arm.name}_{best}")
    return {"name": f"plain_s{seeds:02d}" if derived else arm.name, "seeds": len(ks),
            "generations": s["generations"],
            "evaluations": sum(s["seeds"][str(k)]["evaluations"] for k in ks),
            "racing": "racing" in (arm / "overrides.txt").read_text(),
            "best_objective": rec["best"], **scores, "walks_30s": walks,
            "verdict": rec.get("verdict", "?"),
            "wall_s": None if derived else round(wall), "best_seed": best,
            "run": str(arm.relative_to(ROOT)) + (f" (seeds 1-{seeds})" if derived else "")}


def same_first_seeds(small: Path, big: Path) -> bool:
    """Whether the seeds of `small` have, in `big`, the same history.csv byte for byte."""
    return all((d / "history.csv").read_bytes() ==
               (big / "seeds" / d.name / "history.csv").read_bytes()
               for d in (small / "seeds").iterdir())


def figure(arms: list[dict], out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    for racing, mark in ((False, "o-"), (True, "s")):
        xs = [r for r in arms if r["racing"] == racing]
        xs.sort(key=lambda r: r["evaluations"])
        label = "racing" if racing else "plain"
        a.plot([r["evaluations"] for r in xs], [r["best_objective"] for r in xs], mark,
               label=label)
        b.plot([r["evaluations"] for r in xs], [r["overall_r"] for r in xs], mark, label=label)
    for ax, y in ((a, "best objective"), (b, "overall r")):
        ax.set_xscale("log")
        ax.set_xlabel("evaluations")
        ax.set_ylabel(y)
        ax.grid(alpha=0.3)
    b.axhline(0.74, color="grey", ls="--", lw=1, label="study's optimum (0.74)")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def record(tmp: Path, score: Score = _score) -> dict:
    """docs/budget-scaling.json's content, from the arms' folders (`score`: see arm_record)."""
    done = {d.name: d for d in sorted(ARMS.iterdir()) if (d / "summary.json").is_file()}
    track = {n: done.pop(n) for n in list(done) if n.startswith("exptrack")}
    arms = [arm_record(d, tmp, score=score) for d in done.values()]
    bound = [arm_record(d, tmp, score=score) for d in track.values()]  # the ExpTrack bound
    for d in track.values():
        bound.append({**arm_record(d, tmp, seeds=3, score=score), "name": "exptrack_s03"})
    big, checks, replay = done.get("plain_s16"), {}, {}
    if big is not None:
        arms.append(arm_record(big, tmp, seeds=8, score=score))
        checks = {n: same_first_seeds(done[n], big) for n in ("plain_s02", "plain_s04")
                  if n in done}
        hist = _histories(big)
        lam = json.loads((big / "summary.json").read_text())["seeds"]["1"]["evaluations"] // len(
            hist[1])
        for rank in ("best", "recent"):
            for keep in (0.5, 0.25):
                b, sg = replay_racing(hist, (10, 20, 30), keep, rank)
                replay[f"{rank}, keep {keep}"] = {"best_objective": b, "evaluations": sg * lam}
    arms.sort(key=lambda r: (r["racing"], "parstd" in r["name"], r["evaluations"]))
    # no 10 s arm walks 30 s: the shipped gait is the smallest arm's best made robust over
    # 30 s under noise (results/h1922_predictive/README.md)
    shipped = ROOT / "results" / "h1922_predictive" / "best.par"
    doc = {"objective": OBJECTIVE, "arms": arms, "exptrack_bound": bound,
           "racing_replay_on": "plain_s16",
           "racing_replay": replay, "first_seeds_identical_to_plain_s16": checks,
           "shipped": {"scenario": SCENARIO, "params": str(shipped.relative_to(ROOT)),
                       "from_arm": "plain_s02", "then": "results/h1922_predictive/01_robust30"}}
    return doc


# docs/budget-scaling.md's tables: the rows the JSON does not hold, and the arms' labels
START_ROW = "| start (the robust gait) | | | 8.175 | 0.56 | 1.87 | | yes | | |"
STUDY_ROW = ("| the study (Hyfydy, 30 seeds x up to 2,000) | | up to ~1.02M | | 0.74 | 1.56 |"
             " | | | |")
NOTES = {"racing_s16": " (rungs at 10, 20, 30; half kept)",
         "plain_s04_parstd": " (stds from the `.par`)"}
RULES = {"best, keep 0.5": "best so far, keep 1/2 (`rank: best`, the default)",
         "recent, keep 0.5": "mean of the last 10 generations' best, keep 1/2 (`rank: recent`)",
         "best, keep 0.25": "best so far, keep 1/4", "recent, keep 0.25": "recent, keep 1/4"}


def _arm_row(r: dict, best: float) -> str:
    arm, _, seeds = r["run"].removeprefix("results/budget_scaling/").partition(" (")
    # a derived arm's run is "plain_s16 (seeds 1-8)"
    note = f" ({seeds[:-1]} of `{arm}`)" if seeds else NOTES.get(r["name"], "")
    j = f"{r['best_objective']:.3f}"
    cat = " / ".join(f"{r['category_r'][k]:.2f}" for k in ("kinematics", "grf", "moments",
                                                          "powers"))
    wall = "" if r["wall_s"] is None else f" {r['wall_s'] / 60:.0f} min"
    return (f"| `{r['name']}`{note} | {r['seeds']} x {r['generations']} | {r['evaluations']:,} | "
            f"{f'**{j}**' if r['best_objective'] == best else j} | {r['overall_r']:.3f} | "
            f"{r['overall_rmse_sd']:.2f} | {cat} | {'yes' if r['walks_30s'] else 'no'} | "
            f"{r['verdict']} |{wall} |")


def markdown(doc: dict) -> str:
    """The arms' table and the racing rules' table of docs/budget-scaling.md, from the JSON."""
    arms = sorted(doc["arms"], key=lambda r: ("parstd" in r["name"], r["racing"],
                                              r["evaluations"]))
    best = min(r["best_objective"] for r in arms)
    out = ["| arm | seeds x generations | evaluations | best objective | overall r | RMSE/SD | "
           "r: kin / GRF / mom / pow | walks 30 s | best seed's verdict | wall |",
           "|" + "---|" * 10, START_ROW, *(_arm_row(r, best) for r in arms), STUDY_ROW,
           "", "| rule at generations 10, 20, 30 | evaluations | best objective |",
           "|---|---|---|"]
    out += [f"| {label} | {doc['racing_replay'][k]['evaluations']:,} | "
            f"{doc['racing_replay'][k]['best_objective']:.3f} |" for k, label in RULES.items()]
    return "\n".join(out)


def main_() -> None:
    import tempfile
    doc = record(Path(tempfile.mkdtemp()))
    arms, bound, replay = doc["arms"], doc["exptrack_bound"], doc["racing_replay"]
    checks = doc["first_seeds_identical_to_plain_s16"]
    JSON.write_text(json.dumps(doc, indent=1) + "\n")
    figure(arms, ROOT / "docs" / "budget-scaling.png")
    for r in arms:
        wall = "" if r["wall_s"] is None else f"{r['wall_s'] / 60:.0f} min"
        print(f"{r['name']:18} {r['seeds']:3d} x {r['generations']:3d}  {r['evaluations']:6d} ev  "
              f"J {r['best_objective']:.4f}  r {r['overall_r']:.3f}  RMSE/SD "
              f"{r['overall_rmse_sd']:.2f}  30 s {r['walks_30s']}  {r['verdict']}  {wall}")
    for r in bound:
        print(f"{r['name']:18} {r['seeds']:3d} x {r['generations']:3d}  {r['evaluations']:6d} ev  "
              f"J {r['best_objective']:.4f}  r {r['overall_r']:.3f}  RMSE/SD "
              f"{r['overall_rmse_sd']:.2f}")
    for k, v in replay.items():
        print(f"racing replay ({k}): J {v['best_objective']:.4f} at {v['evaluations']} ev")
    print("first seeds identical:", checks)


if __name__ == "__main__":
    if sys.argv[1:] == ["--tables"]:
        print(markdown(json.loads(JSON.read_text())))
    else:
        main_()
