"""leapo.ObstaclePredictor from Python."""

import math

import numpy as np
import pytest

import leapo


def circle(k: int) -> list:
    t, w = 0.1 * k, math.pi / 4
    return [18.0 + 5.0 / w * math.sin(w * t), -10.0 + 5.0 / w * (1.0 - math.cos(w * t))]


def test_predict_shapes_and_growth():
    pred = leapo.ObstaclePredictor(horizon=8, dt=0.1)
    for k in range(20):
        pred.observe(0.1 * k, circle(k))
    assert pred.n_observations == 20
    p = pred.predict()
    assert len(p) == 8
    for a in (p.mean, p.var, p.half_widths):
        assert isinstance(a, np.ndarray) and a.shape == (8, 2) and a.dtype == np.float64
        assert np.all(np.isfinite(a))
    assert np.all(np.diff(p.var, axis=0) > 0)
    assert np.allclose(p.times, 1.9 + 0.1 * np.arange(1, 9))
    # The first predicted centre is near where the obstacle goes next.
    assert np.linalg.norm(p.mean[0] - np.array(circle(20))) < 0.3


def test_numpy_position_and_reset():
    pred = leapo.ObstaclePredictor(mean="constant", propagation="independent")
    pred.observe(0.0, np.array([1.0, 2.0]))
    pred.observe(0.1, np.array([1.5, 2.0]))
    assert pred.n_observations == 2
    pred.reset()
    assert pred.n_observations == 0
    with pytest.raises(leapo.LeapoError, match="no observation"):
        pred.predict()


@pytest.mark.parametrize(
    "position, message",
    [([float("nan"), 0.0], "not finite"), ([0.0, float("inf")], "not finite"), ([1.0], "2 elements")],
)
def test_bad_positions(position, message):
    pred = leapo.ObstaclePredictor()
    pred.observe(0.0, [0.0, 0.0])
    with pytest.raises(leapo.InvalidInputError, match=message):
        pred.observe(0.1, position)
    assert pred.n_observations == 1


def test_non_increasing_time():
    pred = leapo.ObstaclePredictor()
    pred.observe(1.0, [0.0, 0.0])
    with pytest.raises(ValueError, match="must increase"):
        pred.observe(1.0, [0.1, 0.0])


def test_a_failed_update_is_a_solver_error_at_predict():
    # A jump of 1e9 m in 1e-300 s passes the position checks, but its velocity is not finite:
    # the model update fails, the observation is kept, and no stale prediction is handed out.
    pred = leapo.ObstaclePredictor()
    pred.observe(0.0, [0.0, 0.0])
    with pytest.raises(leapo.InvalidInputError, match="not finite"):
        pred.observe(1e-300, [1e9, 0.0])
    assert pred.n_observations == 2
    try:
        pred.predict()
    except leapo.SolverError as e:
        assert isinstance(e, leapo.LeapoError)
        assert not isinstance(e, ValueError)
        assert "observe again" in str(e)
    else:
        pytest.fail("predict() after a failed update returned a prediction")
    pred.reset()
    pred.observe(0.0, [0.0, 0.0])
    assert len(pred.predict()) == pred.horizon


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"confidence": 1.5}, "(0, 1)"),
        ({"window": 0}, "window"),
        ({"horizon": -1}, "horizon"),
        ({"mean": "lstm"}, "mean"),
        ({"propagation": "exact"}, "propagation"),
    ],
)
def test_bad_settings(kwargs, field):
    with pytest.raises(leapo.InvalidInputError) as info:
        leapo.ObstaclePredictor(**kwargs)
    assert field in str(info.value)
    assert isinstance(info.value, ValueError)


def test_repr_names_the_settings():
    assert "horizon=8" in repr(leapo.ObstaclePredictor())
    assert "mean=\"linear_dynamics\", propagation=\"joint\"" in repr(leapo.ObstaclePredictor())
    assert "mean=\"gru\"" in repr(leapo.ObstaclePredictor(mean="gru"))


def _fed(pred):
    for k in range(15):
        pred.observe(0.1 * k, [2.0 * math.cos(0.3 * k), 2.0 * math.sin(0.3 * k)])
    return pred.predict()


def test_settings_dict_then_keyword_overrides():
    # A dict of PredictorSettings fields, nested like its TOML; a keyword argument wins over it.
    few = {"gru_min_points": 20, "gp": {"min_points_to_fit": 4}}
    dict_only = _fed(leapo.ObstaclePredictor(few, mean="gru"))
    overridden = _fed(leapo.ObstaclePredictor(few, mean="gru", gru_min_points=5))
    direct = _fed(leapo.ObstaclePredictor(mean="gru", gru_min_points=5, gp={"min_points_to_fit": 4}))
    assert np.array_equal(overridden.mean, direct.mean)
    assert not np.array_equal(dict_only.mean, overridden.mean)  # the GRU takes over at 5, not 20
    # The keyword shorthands are the settings' own fields.
    short = _fed(leapo.ObstaclePredictor(seed=3, confidence=0.9, mean="gru", gru_min_points=5))
    full = _fed(leapo.ObstaclePredictor(
        {"gru": {"seed": 3}, "confidence": {"constant": 0.9}, "gru_min_points": 5}, mean="gru"))
    assert np.array_equal(short.mean, full.mean) and np.array_equal(short.half_widths, full.half_widths)
    other_seed = _fed(leapo.ObstaclePredictor(seed=4, confidence=0.9, mean="gru", gru_min_points=5))
    assert not np.array_equal(short.mean, other_seed.mean)


@pytest.mark.parametrize(
    "settings, overrides",
    [({"windwo": 3}, {}), ({}, {"windwo": 3}), ({"gp": {"windwo": 3}}, {})],
)
def test_an_unknown_key_is_named(settings, overrides):
    with pytest.raises(leapo.InvalidInputError, match="windwo"):
        leapo.ObstaclePredictor(settings, **overrides)
