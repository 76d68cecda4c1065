"""The generated crowd that settings are chosen on besides CrowdNav's own: the built-in
circle_crossing (crates/leapo-sim/src/crowd/crowd_scenario.rs) with 20 people on a 5 m circle,
as a crowd scenario TOML, for the 0.3 m disc robot and for the pedestrian preset's rectangle
(`leapo-sim crowd` cannot print a crowd layout, so its robot is written out here)."""

from pathlib import Path

LAYOUT = """name = "circle_crossing_20"
dt = 0.25
plan_step = 0.1
speed = 1.0

[robot]
preset = "pedestrian"
{disc}
[robot.model]
wheelbase = 0.3
steer_max = 1.0
accel_min = -2.0
accel_max = 1.0
v_min = 0.0
v_max = 1.0

[circle_crossing]
humans = 20
circle_radius = 5.0
"""

# (name, the [robot] line that makes it a disc, or none for the preset's rectangle)
ROBOTS = [("disc 0.3 m", "disc_radius = 0.3\n"), ("rectangle", "")]


def write_layouts(directory):
    """The layout of each robot written into `directory`: [(robot name, path)]."""
    paths = []
    for k, (name, disc) in enumerate(ROBOTS):
        path = Path(directory) / f"dense_crowd_{k}.toml"
        path.write_text(LAYOUT.format(disc=disc))
        paths.append((name, path))
    return paths
