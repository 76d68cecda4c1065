"""leapo.simulate, leapo.SimulationResult, leapo.scenarios and leapo.predict_eval."""

import threading

import numpy as np
import pytest

import leapo

CIRCLE = {
    "name": "my_circle",
    "steps": 30,
    "dt": 0.1,
    "detection_range": 20.0,
    "reference": {"x0": 0.0, "y": 2.0, "speed": 6.0},
    "obstacles": [
        {
            "start": [18.0, -10.0],
            "motion": {"kind": "sinusoidal", "offset": [0.0, 0.0], "amplitude": [5.0, 5.0],
                       "frequency": np.pi / 4, "phase": [0.0, -np.pi / 2]},
            "noise_std": 1.0,
            "radius": 2.0,
        }
    ],
}


def with_changes(**changes):
    import copy

    s = copy.deepcopy(CIRCLE)
    s.update(changes)
    return s


@pytest.fixture(scope="module")
def circle():
    return leapo.simulate("circle", seed=0)


def test_scenarios_lists_the_builtins():
    names = leapo.scenarios()
    assert isinstance(names, list) and all(isinstance(n, str) for n in names)
    assert {"circle", "sine", "two"} <= set(names)


def test_result_shapes(circle):
    r = circle
    t = len(r)
    assert t == 71
    assert r.times.shape == (t,) and np.allclose(r.times, 0.1 * np.arange(t))
    assert r.robot.shape == (t, 4) and r.robot.dtype == np.float64
    assert np.allclose(r.robot[0], [0.0, 2.0, 0.0, 6.0])
    assert r.reference.shape == (t, 2)
    assert r.obstacles.shape == (1, t, 2)
    assert np.allclose(r.obstacles[0, 0], [18.0, -10.0])
    assert r.clearance.shape == (1, t) and r.tracked.shape == (1, t)
    assert r.tracked.dtype == np.bool_
    assert r.inputs.shape == (t - 1, 2) and r.recovery.shape == (t - 1,)
    plans = r.plans
    assert len(plans) == t - 1 and all(isinstance(p, leapo.Plan) for p in plans)
    assert plans[0].states.shape == (8, 4)
    preds = r.predictions(0)
    assert len(preds) == t
    for tracked, p in zip(r.tracked[0], preds):
        assert (p is not None) == bool(tracked)
        if p is not None:
            assert isinstance(p, leapo.Prediction) and p.mean.shape == (8, 2)
    assert (r.scenario, r.seed, r.predictor, r.planner, r.horizon, r.dt) == (
        "circle", 0, "lds", "default", 8, 0.1)


def test_metrics_dict(circle):
    m = circle.metrics
    assert isinstance(m, dict)
    for key in ("collision_steps", "min_clearance", "tracking_error_mean", "plan_ms", "statuses",
                "periods", "fallbacks", "recoveries", "scp_iterations_mean", "detour"):
        assert key in m, key
    assert m["periods"] == 70
    assert set(m["plan_ms"]) == {"median", "p99", "max"}
    assert sum(m["statuses"].values()) == 70
    assert m["min_clearance"] == pytest.approx(circle.clearance.min())
    assert m["collision_steps"] == int((circle.clearance < 0).any(axis=0).sum())
    assert m is not circle.metrics  # a fresh dict each time: changing it changes nothing


def test_repr(circle):
    text = repr(circle)
    assert text.startswith("SimulationResult(") and "scenario=\"circle\"" in text
    assert "periods=70" in text


def test_dict_and_toml_path_give_the_same_run(tmp_path, to_toml):
    from_dict = leapo.simulate(CIRCLE, seed=3, predictor="cv")
    toml = tmp_path / "my_circle.toml"
    toml.write_text(to_toml(CIRCLE))
    from_path = leapo.simulate(toml, seed=3, predictor="cv")
    from_str = leapo.simulate(str(toml), seed=3, predictor="cv")
    assert from_dict.scenario == "my_circle"
    for other in (from_path, from_str):
        assert np.array_equal(from_dict.robot, other.robot)
        assert np.array_equal(from_dict.obstacles, other.obstacles)


def test_settings_change_the_run():
    r = leapo.simulate(CIRCLE, seed=1, predictor="oracle", planner="reference", horizon=6,
                       recovery=False, confidence=0.9, rk4_substeps=4)
    assert (r.predictor, r.planner, r.horizon) == ("oracle", "reference", 6)
    assert r.plans[0].states.shape == (6, 4)
    assert not r.recovery.any()
    custom = leapo.simulate(CIRCLE, planner={"scp": {"max_iterations": 3, "restart_iterations": 3}})
    assert custom.planner == "custom"
    # At most 3 subproblems in the first SCP run and in each of the two swerve restarts.
    assert max(p.iterations for p in custom.plans) <= 3 * 3
    # And at most max_total_iterations per plan, restarts included.
    capped = leapo.simulate(CIRCLE, planner={"scp": {"max_total_iterations": 4}})
    assert max(p.iterations for p in capped.plans) <= 4
    assert max(p.iterations for p in leapo.simulate(CIRCLE).plans) > 4


def test_scenario_without_obstacles():
    r = leapo.simulate(with_changes(obstacles=[], steps=5))
    assert r.obstacles.shape == (0, 6, 2) and r.clearance.shape == (0, 6)
    assert r.metrics["min_clearance"] is None  # inf, as JSON writes it: null


def test_numpy_values_in_the_dict():
    s = with_changes(reference={"x0": np.float64(0.0), "y": np.float32(2.0), "speed": 6},
                     steps=np.int64(5))
    s["obstacles"][0]["start"] = np.array([18.0, -10.0])
    assert len(leapo.simulate(s)) == 6


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"scenario": "nowhere"}, "unknown scenario `nowhere`"),
        ({"scenario": "missing.toml"}, "cannot read scenario file missing.toml"),
        ({"predictor": "lstm"}, r'predictor "lstm" is not valid: unknown variant `lstm`, expected one of `lds`, `gru`, `gp`, `cv`, `ct`, `bank`, `oracle`'),
        ({"planner": "fast"}, r'planner \(a preset name, or a dict\) "fast" is not valid: unknown variant `fast`, expected `default` or `reference`'),
        ({"planner": {"scp": {"max_iter": 3}}}, r"planner: invalid setting `scp.max_iter`: unknown field"),
        ({"planner": {"horizon": "eight"}}, r"planner: invalid setting `horizon`: invalid type"),
        ({"planner": {"scp": {"time_budget_ms": -1.0}}}, "time_budget_ms"),
        ({"horizon": 0}, "horizon must be >= 1"),
        ({"horizon": -3}, "horizon must be >= 1, got -3"),
        ({"seed": -1}, "seed must be >= 0"),
        ({"confidence": 1.5}, r"confidence.* must lie in \(0, 1\)"),
        ({"confidence": float("nan")}, "confidence"),
        ({"rk4_substeps": 0}, "rk4_substeps"),
    ],
)
def test_bad_arguments(kwargs, message):
    kwargs = {"scenario": "circle", **kwargs}
    with pytest.raises(leapo.InvalidInputError, match=message):
        leapo.simulate(**kwargs)


@pytest.mark.parametrize(
    "scenario, message",
    [
        (with_changes(speeed=1.0), "unknown field `speeed`"),
        ({k: v for k, v in CIRCLE.items() if k != "name"}, "missing field `name`"),
        (with_changes(dt=float("nan")), r'scenario\["dt"\] must be finite, got NaN'),
        (with_changes(dt=-0.1), "`dt` must be finite and > 0"),
        (with_changes(steps=0), "`steps` must be at least 1"),
        (with_changes(steps=-5), "invalid value: integer `-5`"),
        (with_changes(reference={"x0": 0.0, "y": 2.0}), "missing field `speed`"),
        (with_changes(robot_start=[18.0, -10.0, 0.0, 0.0]), "overlaps the robot at the start"),
        (with_changes(obstacles=[{**CIRCLE["obstacles"][0], "radius": 0.0}]), r"obstacles\[0\].radius"),
        ({1: "x"}, "keys must be strings"),
    ],
)
def test_bad_scenario_dicts(scenario, message):
    with pytest.raises(leapo.InvalidInputError, match=message):
        leapo.simulate(scenario)


def test_bad_toml_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 'x'\nsteps = [\n")
    with pytest.raises(leapo.InvalidInputError, match="not valid TOML"):
        leapo.simulate(bad)


def test_wrong_types_raise_type_error():
    with pytest.raises(TypeError, match="scenario must be"):
        leapo.simulate(42)
    with pytest.raises(TypeError):
        leapo.simulate("circle", horizon="8")
    with pytest.raises(TypeError, match="unsupported type"):
        leapo.simulate(with_changes(dt=object()))


def test_predictions_index(circle):
    with pytest.raises(leapo.InvalidInputError, match=r"obstacle must be in 0..1, got 1"):
        circle.predictions(1)
    with pytest.raises(leapo.InvalidInputError, match="obstacle must be"):
        circle.predictions(-1)


def test_predict_eval_report():
    report = leapo.predict_eval("circle", predictor="gp", seeds=2, horizon=6, confidence=0.9,
                                propagation="independent", calibration="model")
    assert isinstance(report, dict)
    assert (report["scenario"], report["predictor"], report["seeds"], report["horizon"]) == (
        "circle", "gp", 2, 6)
    assert (report["propagation"], report["calibration"]) == ("independent", "model")
    assert report["confidence"] == pytest.approx(0.9)
    assert len(report["coverage_by_step"]) == 6
    assert 0.0 <= report["coverage"] <= 1.0
    assert set(report["rmse_at"]) == {"10", "20", "30", "40", "50"}


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"scenario": "nowhere"}, "unknown scenario"),
        ({"predictor": "lstm"}, r'predictor "lstm" is not valid: unknown variant `lstm`, expected one of `lds`, `gru`, `gp`, `cv`, `ct`, `bank`, `oracle`'),
        ({"seeds": 0}, "seeds must be >= 1"),
        ({"horizon": -1}, "horizon must be >= 1"),
        ({"propagation": "exact"}, "propagation"),
        ({"calibration": "isotonic"}, "calibration"),
        ({"confidence": 0.0}, "confidence"),
    ],
)
def test_predict_eval_bad_arguments(kwargs, message):
    kwargs = {"scenario": "circle", "seeds": 1, **kwargs}
    with pytest.raises(leapo.InvalidInputError, match=message):
        leapo.predict_eval(**kwargs)


def test_two_threads_simulate_at_the_same_time():
    """The GIL is released during a run: two runs started together from two threads overlap.

    Each result carries the interval during which its Rust run executed (a monotonic clock
    shared by the process, read inside the GIL-free section). Were the GIL held, the second
    run could not start before the first ended, and the intervals would be disjoint: this
    holds whatever the machine's speed, so no timing threshold is involved.
    """
    barrier = threading.Barrier(2)
    results = [None, None]

    def run(i):
        barrier.wait()
        results[i] = leapo.simulate("circle", seed=i)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = (r.run_interval for r in results)
    assert a0 < a1 and b0 < b1
    assert max(a0, b0) < min(a1, b1), f"runs did not overlap: {results[0].run_interval} {results[1].run_interval}"
    # Control: one after the other, the intervals are disjoint and ordered.
    first = leapo.simulate(CIRCLE, predictor="cv")
    second = leapo.simulate(CIRCLE, predictor="cv")
    assert first.run_interval[1] <= second.run_interval[0]


def test_simulate_writes_an_mcap_log(tmp_path):
    from mcap.reader import make_reader

    path = tmp_path / "logs" / "circle.mcap"
    r = leapo.simulate("circle", seed=0, mcap=path)
    with open(path, "rb") as f:
        reader = make_reader(f)
        topics = {c.topic for c in reader.get_summary().channels.values()}
        poses = sum(1 for _ in reader.iter_messages(topics=["/robot/pose"]))
    assert {"/robot/pose", "/robot/plan", "/obstacles/prediction", "/planner/stats"} <= topics
    assert poses == len(r)
    with pytest.raises(leapo.LeapoError):
        leapo.simulate("circle", seed=0, mcap="/proc/forbidden/x.mcap")


def test_a_settings_file_gives_the_same_run_from_the_cli_and_from_python(tmp_path, leapo_sim):
    settings = {"predictor": {"kind": "ct", "ct": {"velocity_noise": 0.5}}, "planner": {"horizon": 6}}
    path = tmp_path / "nav.toml"
    path.write_text('[predictor]\nkind = "ct"\n[predictor.ct]\nvelocity_noise = 0.5\n[planner]\nhorizon = 6\n')
    cli = leapo_sim("run", "sine", "--seed", "3", "--settings", str(path), "--json", "--no-mcap", "--no-plot")
    py = leapo.simulate("sine", seed=3, settings=settings).metrics
    for key in ("tracking_error_mean", "min_clearance", "path_length", "recoveries"):
        assert py[key] == cli[key], key
    assert py["tracking_error_mean"] != leapo.simulate("sine", seed=3).metrics["tracking_error_mean"]
    with pytest.raises(leapo.InvalidInputError, match="predictor.ct.velocity_nois"):
        leapo.simulate("sine", settings={"predictor": {"ct": {"velocity_nois": 1.0}}})
