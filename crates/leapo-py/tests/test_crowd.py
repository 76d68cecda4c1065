"""leapo.crowd against `leapo-sim crowd --json`: the same episodes give the same dicts."""

import json
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest

import leapo
from conftest import sim_binary


def cli(*args):
    out = subprocess.run([str(sim_binary()), "crowd", *args, "--json"], check=True,
                         capture_output=True, text=True)
    return [json.loads(line) for line in out.stdout.splitlines()]


def without_timing(report):
    return {k: v for k, v in report.items() if k != "plan_ms"}


@pytest.mark.parametrize("visible", [None, True])
def test_the_python_crowd_call_matches_the_cli_json(leapo_sim, visible):
    flags = ["--robot-visible"] if visible else []
    expected = cli("--input", "circle_crossing", "--episodes", "3", "--predictor", "cv,oracle",
                   "--seed", "2", *flags)
    with ThreadPoolExecutor(max_workers=2) as pool:
        got = leapo.crowd("circle_crossing", episodes=3, predictor=["cv", "oracle"], seed=2,
                          robot_visible=visible, executor=pool)
    assert [without_timing(r) for r in got] == [without_timing(r) for r in expected]
    assert got[1]["predictor"] == "oracle" and got[0]["episodes"] == 3


def test_a_bad_crowd_option_is_an_invalid_input_error():
    with pytest.raises(leapo.InvalidInputError, match="episodes"):
        leapo.crowd("circle_crossing", episodes=0)
    with pytest.raises(leapo.InvalidInputError, match="replay"):
        leapo.crowd("circle_crossing", episodes=1, people="replay")


def test_crowd_settings_give_the_clis_run_of_the_same_settings_file(tmp_path):
    path = tmp_path / "crowd.toml"
    path.write_text("recovery = false\n[planner]\nexact_obstacles = 3\n")
    settings = {"recovery": False, "planner": {"exact_obstacles": 3}}
    expected = cli("--input", "circle_crossing", "--episodes", "2", "--predictor", "cv",
                   "--settings", str(path))
    got = leapo.crowd("circle_crossing", episodes=2, predictor="cv", settings=settings)
    assert [without_timing(r) for r in got] == [without_timing(r) for r in expected]
    assert got[0]["recoveries"] == 0
    assert leapo.crowd("circle_crossing", episodes=2, predictor="cv")[0]["recoveries"] > 0
    with pytest.raises(leapo.InvalidInputError, match="planner.exact_obstacle`"):
        leapo.crowd("circle_crossing", episodes=1, settings={"planner": {"exact_obstacle": 3}})
    with pytest.raises(TypeError, match="settings"):
        leapo.crowd("circle_crossing", episodes=1, settings=[("recovery", False)])
