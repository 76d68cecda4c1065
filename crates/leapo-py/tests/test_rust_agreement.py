"""Python and Rust agree on the same inputs: simulation, prediction and planning from Python
against the `leapo-sim` command line (target/release/leapo-sim, see conftest.py).

The planner stops at a wall-time budget (50 ms per plan by default), which makes a run depend on
the machine's load; so the closed-loop comparisons give both sides the same planner settings
with the budget out of reach (1e9 ms), and then demand equality to 1e-9 everywhere.
"""

import copy
import json
import math

import numpy as np
import pytest

import leapo

NO_BUDGET = {"scp": {"time_budget_ms": 1e9}}
NO_BUDGET_TOML = "[scp]\ntime_budget_ms = 1e9\n"

# The built-in scenario "two" (the paper's scenario 3), spelled out so that the test knows the
# reference exactly.
TWO = {
    "name": "two_copy",
    "steps": 70,
    "dt": 0.1,
    "detection_range": 20.0,
    "reference": {"x0": 0.0, "y": 2.0, "speed": 6.0},
    "obstacles": [
        {"start": [18.0, -10.0],
         "motion": {"kind": "sinusoidal", "offset": [0.0, 0.0], "amplitude": [5.0, 5.0],
                    "frequency": math.pi / 4, "phase": [0.0, -math.pi / 2]},
         "noise_std": 1.0, "radius": 2.0},
        {"start": [30.0, 18.0], "motion": {"kind": "constant", "velocity": [0.0, -3.5]},
         "noise_std": 1.0, "radius": 2.0},
    ],
}
SEED = 4


def assert_same(a, b, path="", rel=1e-9):
    """Equal JSON-like values; floats to `rel` (they are expected to be bit-identical)."""
    if isinstance(a, dict) and isinstance(b, dict):
        assert set(a) == set(b), f"{path}: keys {sorted(set(a) ^ set(b))} differ"
        for k in a:
            assert_same(a[k], b[k], f"{path}.{k}", rel)
    elif isinstance(a, list) and isinstance(b, list):
        assert len(a) == len(b), f"{path}: lengths {len(a)} != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]", rel)
    elif isinstance(a, float) or isinstance(b, float):
        assert a == pytest.approx(b, rel=rel, abs=1e-12), f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def drop_timing(record):
    """The record without wall times (plan solve_time, metrics.plan_ms) and the planner name."""
    r = copy.deepcopy(record)
    r.pop("planner")
    r["metrics"].pop("plan_ms")
    for step in r["steps"]:
        if step["plan"] is not None:
            step["plan"].pop("solve_time")
    return r


@pytest.fixture(scope="module")
def runs(leapo_sim, tmp_path_factory, to_toml):
    """The same run from the CLI (its --record JSON) and from Python."""
    d = tmp_path_factory.mktemp("agreement")
    (d / "two.toml").write_text(to_toml(TWO))
    (d / "planner.toml").write_text(NO_BUDGET_TOML)
    leapo_sim("run", str(d / "two.toml"), "--seed", str(SEED), "--planner-config",
              str(d / "planner.toml"), "--record", str(d / "record.json"), "--json")
    rust = json.loads((d / "record.json").read_text())
    python = leapo.simulate(TWO, seed=SEED, planner=NO_BUDGET)
    return rust, python


def test_simulation_record_matches_the_cli(runs):
    rust, python = runs
    assert_same(drop_timing(json.loads(python.to_json())), drop_timing(rust))
    # and the arrays say the same as the record
    steps = rust["steps"]
    robot = np.array([[s["state"][k] for k in ("x", "y", "theta", "v")] for s in steps])
    assert np.allclose(python.robot, robot, rtol=1e-12, atol=0)
    truth = np.array([[s["obstacles"][j]["truth"] for s in steps] for j in range(2)])
    assert np.allclose(python.obstacles, truth, rtol=1e-12, atol=0)
    metrics = dict(rust["metrics"])
    assert_same({k: v for k, v in python.metrics.items() if k != "plan_ms"},
                {k: v for k, v in metrics.items() if k != "plan_ms"})
    # the run is not trivial: both obstacles were tracked and planned around
    assert python.tracked.any(axis=1).all()


def test_builtin_metrics_match_cli_json(leapo_sim, tmp_path):
    """`leapo.simulate("circle", seed=0)` and `leapo-sim run circle --seed 0 --json`."""
    planner = tmp_path / "planner.toml"
    planner.write_text(NO_BUDGET_TOML)
    rust = leapo_sim("run", "circle", "--seed", "0", "--planner-config", str(planner), "--json")
    python = leapo.simulate("circle", seed=0, planner=NO_BUDGET).metrics
    assert set(python) == set(rust)
    rust.pop("plan_ms"), python.pop("plan_ms")
    assert_same(python, rust)


def test_predictor_matches_the_rust_predictions(runs):
    """leapo.ObstaclePredictor fed the recorded true centres gives the recorded predictions."""
    rust, _ = runs
    compared = 0
    for j in range(2):
        pred = leapo.ObstaclePredictor(horizon=8, dt=0.1, seed=SEED)
        for step in rust["steps"][:-1]:
            o = step["obstacles"][j]
            if not o["tracked"]:
                pred.reset()  # the simulator forgets an obstacle out of range
                continue
            pred.observe(step["time"], o["truth"])
            p = pred.predict()
            want = o["prediction"]
            assert np.allclose(p.times, want["times"], rtol=1e-12)
            for got, key in ((p.mean, "mean"), (p.var, "variance"), (p.half_widths, "half_widths")):
                assert np.allclose(got, np.array(want[key]), rtol=1e-9, atol=1e-12), (
                    f"obstacle {j} step {step['step']} {key}")
            compared += 1
    assert compared > 40


def test_planner_matches_the_rust_plans(runs):
    """leapo.Planner given the recorded states, references and predicted boxes, period after
    period (warm start included), gives the recorded plans."""
    rust, python = runs
    planner = leapo.Planner(horizon=8, dt=0.1, settings=NO_BUDGET)
    with_obstacles = 0
    ref = TWO["reference"]
    for step, sim_plan in zip(rust["steps"][:-1], python.plans):
        k, dt = step["step"], TWO["dt"]
        t = k * dt
        reference = np.array([[ref["x0"] + ref["speed"] * (t + i * dt), ref["y"]]
                              for i in range(1, 9)])
        obstacles = []
        for j in step["planned_obstacles"]:
            o = step["obstacles"][j]
            obstacles.append(leapo.Obstacle(center=np.array(o["prediction"]["mean"]),
                                            half_widths=np.array(o["prediction"]["half_widths"]),
                                            radius=o["radius"]))
        s = step["state"]
        plan = planner.plan(np.array([s["x"], s["y"], s["theta"], s["v"]]), reference, obstacles)
        want = step["plan"]
        states = np.array([[x[k] for k in ("x", "y", "theta", "v")] for x in want["states"]])
        inputs = np.array([[u["steer"], u["accel"]] for u in want["inputs"]])
        assert np.allclose(plan.states, states, rtol=1e-9, atol=1e-9), f"step {k} states"
        assert np.allclose(plan.inputs, inputs, rtol=1e-9, atol=1e-9), f"step {k} inputs"
        assert plan.iterations == want["iterations"], f"step {k}"
        assert plan.status == sim_plan.status, f"step {k}"
        with_obstacles += bool(obstacles)
        if step["recovery"]:
            planner.reset()  # as the loop does after a recovery input
    assert with_obstacles > 20


def test_calibration_choice_matches_the_cli(leapo_sim, tmp_path):
    """`calibration=` reaches the loop's predictors as `--calibration` does, and a wrong name is
    refused with the accepted ones."""
    planner = tmp_path / "planner.toml"
    planner.write_text(NO_BUDGET_TOML)
    rust = leapo_sim("run", "circle", "--seed", "3", "--planner-config", str(planner),
                     "--calibration", "miss_floor", "--json")
    floor = leapo.simulate("circle", seed=3, planner=NO_BUDGET, calibration="miss_floor").metrics
    default = leapo.simulate("circle", seed=3, planner=NO_BUDGET).metrics
    for m in (rust, floor, default):
        m.pop("plan_ms")
    assert_same(floor, rust)
    # The floor's wider boxes make another run than the default miss ratio's.
    assert floor["tracking_error_mean"] != default["tracking_error_mean"]
    with pytest.raises(leapo.InvalidInputError, match="miss_ratio"):
        leapo.simulate("circle", calibration="miss_rate")


def test_predict_eval_matches_cli_json(leapo_sim):
    rust = leapo_sim("predict-eval", "--scenario", "sine", "--predictor", "gru", "--seeds", "2",
                     "--horizon", "6", "--json")
    python = leapo.predict_eval("sine", predictor="gru", seeds=2, horizon=6)
    assert set(python) == set(rust)
    # Wall times: the bands' update counts must agree, not their times.
    for report in (rust, python):
        report.pop("update_us")
        for band in report["update_us_by_observations"]:
            band.pop("update_us")
    assert rust["update_us_by_observations"], "no update bands"
    assert_same(python, rust)
