"""leapo.Planner, leapo.Obstacle and leapo.Plan from Python."""

import math

import numpy as np
import pytest

import leapo

STATE = np.array([0.0, 2.0, 0.0, 6.0])
REF = np.column_stack([0.6 * np.arange(1, 9), np.full(8, 2.0)])


def euler(s, u, dt=0.1, wheelbase=1.9):
    x, y, th, v = s
    steer, acc = u
    return np.array([x + dt * v * math.cos(th), y + dt * v * math.sin(th),
                     th + dt * v * math.tan(steer) / wheelbase, v + dt * acc])


def test_tracks_the_reference_without_obstacles():
    plan = leapo.Planner(horizon=8).plan(STATE, REF, [])
    assert plan.states.shape == (8, 4) and plan.inputs.shape == (8, 2)
    assert plan.ok and not plan.is_fallback and plan.status == "converged"
    assert np.abs(plan.states[:, :2] - REF).max() < 1e-3
    assert plan.solve_ms > 0 and plan.iterations >= 1


def test_plan_obeys_the_dynamics_and_avoids_the_obstacle():
    obstacle = leapo.Obstacle(center=np.tile([9.0, 2.0], (8, 1)), half_widths=np.full((8, 2), 0.3))
    planner = leapo.Planner()
    plan = planner.plan(STATE, REF, [obstacle])
    s = STATE
    for i in range(8):
        s = euler(s, plan.inputs[i])
        assert np.allclose(s, plan.states[i], atol=1e-6)
    assert np.all(np.abs(plan.inputs[:, 0]) <= 0.6 + 1e-9)
    assert np.all((plan.inputs[:, 1] >= -2 - 1e-9) & (plan.inputs[:, 1] <= 2 + 1e-9))
    assert plan.clearance.shape == (1, 8)
    if plan.ok:
        assert plan.clearance.min() > 0


def test_prediction_feeds_the_planner():
    pred = leapo.ObstaclePredictor()
    for k in range(12):
        pred.observe(0.1 * k, [14.0, -6.0 + 0.4 * k])
    p = pred.predict()
    obs = leapo.Obstacle(center=p.mean, half_widths=p.half_widths, radius=2.0)
    assert obs.center.shape == (8, 2) and obs.radius == 2.0
    plan = leapo.Planner.reference().plan(STATE, REF, [obs])
    assert plan.states.shape == (8, 4)
    assert isinstance(plan.status, str)


@pytest.mark.parametrize(
    "state, reference, message",
    [
        (np.array([np.nan, 2.0, 0.0, 6.0]), REF, "finite"),
        (np.array([0.0, 2.0, 0.0]), REF, "4 elements"),
        (STATE, REF[:5], "reference"),
        (STATE, np.zeros((8, 3)), "shape"),
    ],
)
def test_bad_input_raises_invalid_input(state, reference, message):
    with pytest.raises(leapo.InvalidInputError, match=message):
        leapo.Planner().plan(state, reference, [])


def test_bad_settings_and_obstacles():
    with pytest.raises(leapo.InvalidInputError, match="horizon"):
        leapo.Planner(horizon=-1)
    with pytest.raises(leapo.InvalidInputError, match="rows"):
        leapo.Obstacle(center=np.zeros((8, 2)), half_widths=np.zeros((7, 2)))
    short = leapo.Obstacle(center=np.zeros((5, 2)), half_widths=np.zeros((5, 2)))
    with pytest.raises(leapo.InvalidInputError):
        leapo.Planner().plan(STATE, REF, [short])


def test_reprs():
    assert "horizon=8" in repr(leapo.Planner()) and "risk=\"hinge\"" in repr(leapo.Planner())
    assert "risk=\"linear\"" in repr(leapo.Planner.reference())
    assert "status=" in repr(leapo.Planner().plan(STATE, REF))


def test_settings_dict():
    default = leapo.Planner()
    s = default.settings
    assert s["horizon"] == 8 and s["scp"]["max_iterations"] == 15 and s["risk"]["kind"] == "hinge"
    tuned = leapo.Planner(horizon=6, settings={"scp": {"max_iterations": 2}, "tracking_weight": [2.0, 1.0]})
    assert tuned.settings["scp"]["max_iterations"] == 2
    assert tuned.settings["scp"]["trust_init"] == s["scp"]["trust_init"]  # the rest stays
    assert tuned.settings["tracking_weight"] == [2.0, 1.0] and tuned.horizon == 6
    assert leapo.Planner.reference().settings["risk"]["kind"] == "linear"
    hinge = {"kind": "hinge", "weight": 1.0, "desired": 3.0, "alpha_min": 0.5}
    assert leapo.Planner.reference(settings={"risk": hinge}).settings["risk"] == hinge
    # what `settings` gives back is accepted again
    assert leapo.Planner(settings=s).settings == s


@pytest.mark.parametrize(
    "settings, message",
    [
        ({"scpp": {}}, r"settings: invalid setting `scpp`: unknown field `scpp`"),
        ({"scp": {"max_iter": 1}}, r"settings: invalid setting `scp.max_iter`: unknown field `max_iter`"),
        ({"risk": {"kind": "hinge", "weight": 1.0, "desired": 3.0, "alpha_min": 0.5, "w": 2}},
         r"`risk.*`: unknown field `w`"),
        ({"risk": {"kind": "cubic"}}, "unknown variant `cubic`"),
        ({"scp": {"max_iterations": 0}}, "max_iterations"),
        ({"scp": {"trust_init": float("nan")}}, "must be finite"),
        ({"dt": "fast"}, "invalid type"),
    ],
)
def test_bad_settings_dict(settings, message):
    with pytest.raises(leapo.InvalidInputError, match=message):
        leapo.Planner(settings=settings)


def test_settings_dict_then_keyword_overrides():
    # A keyword argument wins over the dict; the rest of the dict stays.
    planner = leapo.Planner({"horizon": 5, "scp": {"max_iterations": 3}}, horizon=6)
    assert planner.horizon == 6 and planner.settings["scp"]["max_iterations"] == 3
    assert leapo.Planner({"horizon": 5}).horizon == 5
    reference = leapo.Planner.reference({"dt": 0.2}, horizon=4)
    assert reference.horizon == 4 and reference.settings["dt"] == 0.2
    assert reference.settings["risk"]["kind"] == "linear"


@pytest.mark.parametrize("settings, overrides", [({"horizn": 5}, {}), ({}, {"horizn": 5})])
def test_an_unknown_key_is_named(settings, overrides):
    with pytest.raises(leapo.InvalidInputError, match="horizn"):
        leapo.Planner(settings, **overrides)
