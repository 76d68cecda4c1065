"""leapo.Navigator, leapo.TrackedObject and leapo.Decision: the robot-side runtime from Python."""

import math

import numpy as np
import pytest

import leapo

DT = 0.1


def reference(now, h=8):
    return np.array([[6.0 * (now + i * DT), 2.0] for i in range(1, h + 1)])


def pedestrian(now, id=7, late=0.0):
    seen = now - late
    return leapo.TrackedObject(id, seen, [16.0, -3.0 + 1.5 * seen], radius=0.5)


def euler(s, u, wheelbase=1.9):
    x, y, th, v = s
    steer, acc = u
    return np.array([x + DT * v * math.cos(th), y + DT * v * math.sin(th),
                     th + DT * v * math.tan(steer) / wheelbase, v + DT * acc])


def test_a_robot_loop_avoids_a_crossing_pedestrian():
    nav = leapo.Navigator(horizon=8, dt=DT, predictor="gru", recovery=True, forget_after=1.0)
    assert nav.horizon == 8 and nav.dt == DT
    state = np.array([0.0, 2.0, 0.0, 6.0])
    for k in range(30):
        now = k * DT
        d = nav.step(now, state, reference(now), [pedestrian(now, late=0.02)])
        assert isinstance(d, leapo.Decision)
        assert d.input.shape == (2,)
        assert d.source in ("plan", "recovery", "fallback")
        assert isinstance(d.plan, leapo.Plan)
        assert list(d.obstacles) == [7]
        boxes = d.obstacles[7]
        assert boxes.center.shape == (8, 2) and boxes.radius == 0.5
        assert d.predictor_failures == {}
        if d.source == "plan":
            assert np.allclose(d.input, d.plan.inputs[0])
        state = euler(state, d.input)
    assert nav.tracked_ids == [7]
    nav.reset()
    assert nav.tracked_ids == []


def test_a_vanished_object_is_forgotten_after_forget_after():
    nav = leapo.Navigator(forget_after=0.25)
    state = [0.0, 2.0, 0.0, 6.0]
    nav.step(0.0, state, reference(0.0), [pedestrian(0.0, id=1), pedestrian(0.0, id=2)])
    assert nav.tracked_ids == [1, 2]
    for k in (1, 2):
        nav.step(k * DT, state, reference(k * DT), [pedestrian(k * DT, id=1)])
        assert nav.tracked_ids == [1, 2]
    nav.step(0.3, state, reference(0.3), [pedestrian(0.3, id=1)])
    assert nav.tracked_ids == [1]


BAD = {
    "NaN position": lambda now: (now, [0, 2, 0, 6], reference(now), [leapo.TrackedObject(7, now, [math.nan, 0.0])]),
    "infinite time stamp": lambda now: (now, [0, 2, 0, 6], reference(now), [leapo.TrackedObject(7, math.inf, [16.0, 0.0])]),
    "stamped after now": lambda now: (now, [0, 2, 0, 6], reference(now), [pedestrian(now + 0.05)]),
    "older than the last": lambda now: (now, [0, 2, 0, 6], reference(now), [pedestrian(now - 0.25)]),
    "duplicate ids": lambda now: (now, [0, 2, 0, 6], reference(now), [pedestrian(now), pedestrian(now)]),
    "now backwards": lambda now: (now - 0.3, [0, 2, 0, 6], reference(now), []),
    "now NaN": lambda now: (math.nan, [0, 2, 0, 6], reference(now), []),
    "NaN state": lambda now: (now, [0, 2, math.nan, 6], reference(now), [pedestrian(now)]),
    "short state": lambda now: (now, [0, 2, 0], reference(now), [pedestrian(now)]),
    "short reference": lambda now: (now, [0, 2, 0, 6], reference(now, 7), [pedestrian(now)]),
    "negative radius": lambda now: (now, [0, 2, 0, 6], reference(now), [leapo.TrackedObject(7, now, [16.0, 0.0], radius=-1.0)]),
}


@pytest.mark.parametrize("what", sorted(BAD))
def test_bad_input_raises_and_changes_nothing(what):
    # No deadline: the two must plan the same problem to the digit, whatever the load.
    no_deadline = {"step_budget": "none", "planner": {"scp": {"time_budget_ms": 1e9}}}
    clean, hit = leapo.Navigator(settings=no_deadline), leapo.Navigator(settings=no_deadline)
    state = [0.0, 2.0, 0.0, 6.0]
    for k in range(3):
        for nav in (clean, hit):
            nav.step(k * DT, state, reference(k * DT), [pedestrian(k * DT)])
    with pytest.raises(leapo.InvalidInputError):
        hit.step(*BAD[what](0.3))
    assert hit.tracked_ids == clean.tracked_ids
    a = clean.step(0.3, state, reference(0.3), [pedestrian(0.3)])
    b = hit.step(0.3, state, reference(0.3), [pedestrian(0.3)])
    assert np.array_equal(a.plan.inputs, b.plan.inputs)
    assert np.array_equal(a.obstacles[7].center, b.obstacles[7].center)
    assert np.array_equal(a.obstacles[7].half_widths, b.obstacles[7].half_widths)


def test_bad_settings_raise():
    with pytest.raises(leapo.InvalidInputError, match="forget_after"):
        leapo.Navigator(forget_after=0.0)
    with pytest.raises(leapo.InvalidInputError, match="predictor"):
        leapo.Navigator(predictor="oracle")
    with pytest.raises(leapo.InvalidInputError):
        leapo.Navigator(horizon=0)
    with pytest.raises(leapo.InvalidInputError):
        leapo.TrackedObject(-1, 0.0, [0.0, 0.0])


def test_the_pedestrian_preset_with_a_chosen_confidence():
    walker = leapo.Navigator(preset="pedestrian", predictor="cv", confidence=0.99)
    car = leapo.Navigator()
    s = walker.settings
    assert s["predictor"]["kind"] == "cv"
    assert s["predictor"]["cv"]["confidence"] == {"constant": 0.99}
    assert s["planner"]["model"]["v_max"] < car.settings["planner"]["model"]["v_max"]
    # The walkers' constant-velocity prior, not the vehicles'.
    assert s["predictor"]["cv"]["prior_speed_std"] < car.settings["predictor"]["cv"]["prior_speed_std"]
    # A person 3 m ahead, walking across: the boxes are the 99 % ones, wider than 95 %.
    state = [0.0, 0.0, 0.0, 0.5]
    ref = np.array([[t, 0.0] for t in walker.step_times])
    widths = {}
    for gamma in (0.95, 0.99):
        nav = leapo.Navigator(preset="pedestrian", predictor="cv", confidence=gamma)
        for k in range(6):
            t = k * walker.dt
            d = nav.step(t, state, ref, [leapo.TrackedObject(1, t, [3.0, -1.0 + 1.2 * t], radius=0.3)])
        widths[gamma] = d.obstacles[1].half_widths[-1]
    assert np.all(widths[0.99] > widths[0.95])


def test_settings_then_keywords_and_a_round_trip():
    nav = leapo.Navigator(
        settings={"planner": {"horizon": 6}, "predictor": {"kind": "ct"}, "forget_after": 2.0},
        forget_after=0.5,
    )
    assert (nav.horizon, nav.settings["predictor"]["kind"], nav.settings["forget_after"]) == (6, "ct", 0.5)
    again = leapo.Navigator(settings=nav.settings)
    assert again.settings == nav.settings
    with pytest.raises(leapo.InvalidInputError, match="preset"):
        leapo.Navigator(preset="bicycle")
    with pytest.raises(leapo.InvalidInputError, match="predictor.leapo.windw"):
        leapo.Navigator(settings={"predictor": {"leapo": {"windw": 3}}})
    with pytest.raises(leapo.InvalidInputError, match="confidence"):
        leapo.Navigator(confidence=1.5)


def test_step_to_goal_builds_the_reference_towards_the_goal():
    nav = leapo.Navigator(preset="pedestrian")
    assert nav.settings["route"]["cell"] > 0, "the pedestrian preset routes"
    state = [0.0, 0.0, 0.0, 0.0]
    d = nav.step_to_goal(0.0, state, [20.0, 0.0], 1.0)
    assert d.reference.shape == (nav.steps, 2)
    # Nobody in the way: straight towards the goal at 1 m/s, r_i at t_i along x.
    np.testing.assert_allclose(d.reference[:, 0], nav.step_times, atol=1e-9)
    np.testing.assert_allclose(d.reference[:, 1], 0.0, atol=1e-9)
    # Along a path, entered at its point nearest the robot, (0, 5).
    d = nav.step_to_goal(0.1, state, [20.0, 10.0], 1.0, path=np.array([[0.0, 5.0], [0.0, 10.0]]))
    np.testing.assert_allclose(d.reference[:, 0], 0.0, atol=1e-9)
    np.testing.assert_allclose(d.reference[:, 1], 5.0 + np.array(nav.step_times), atol=1e-9)
    # `step` gives back its own reference.
    car = leapo.Navigator()
    assert np.array_equal(car.step(0.0, [0.0, 2.0, 0.0, 6.0], reference(0.0)).reference,
                          reference(0.0))


@pytest.mark.parametrize("goal, speed, fragment", [
    ([1.0, 2.0, 3.0], 1.0, "goal must be (x, y)"),
    ([1.0, 2.0], 0.0, "speed"),
    ([math.nan, 2.0], 1.0, "position.x"),
])
def test_a_bad_goal_raises_naming_it(goal, speed, fragment):
    nav = leapo.Navigator(preset="pedestrian")
    with pytest.raises(leapo.InvalidInputError, match=fragment.replace("(", r"\(").replace(")", r"\)")):
        nav.step_to_goal(0.0, [0.0, 0.0, 0.0, 0.0], goal, speed)
    # Nothing changed: the first valid call is the first period.
    nav.step_to_goal(0.0, [0.0, 0.0, 0.0, 0.0], [5.0, 0.0], 1.0)
