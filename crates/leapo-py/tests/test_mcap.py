"""The MCAP log of `leapo-sim run`, read with the `mcap` package from PyPI (a reader this
project does not write) and validated against Foxglove's published JSON schemas.

Needs the release binary <target>/release/leapo-sim (scripts/test-all.sh builds it with
`cargo test --release` before pytest); without it the test fails and says how to build it.
Foxglove's schemas are read from ../shared/foxglove-schemas beside the repository (or
$LEAPO_FOXGLOVE_SCHEMAS); without them the schema validation is skipped, visibly.
"""

import json
import os
import re
import subprocess
from collections import defaultdict
from pathlib import Path

import jsonschema
import pytest
from conftest import sim_binary
from mcap.reader import make_reader

ROOT = Path(__file__).resolve().parents[3]
BINARY = sim_binary()
SCHEMAS = Path(os.environ.get("LEAPO_FOXGLOVE_SCHEMAS", ROOT.parent / "shared" / "foxglove-schemas"))

# Topic -> (schema name, has a message at the final, observed-only step).
TOPICS = {
    "/tf": ("foxglove.FrameTransform", True),
    "/robot/pose": ("foxglove.PoseInFrame", True),
    "/robot/footprint": ("foxglove.SceneUpdate", True),
    "/reference": ("foxglove.SceneUpdate", True),
    "/obstacles/truth": ("foxglove.SceneUpdate", True),
    "/robot/plan": ("foxglove.SceneUpdate", False),
    "/obstacles/prediction": ("foxglove.SceneUpdate", False),
    "/planner/stats": ("leapo.PlannerStats", False),
    "/predictor/stats": ("leapo.PredictorStats", False),
}


def leapo_sim(*args: str) -> str:
    if not BINARY.exists():
        pytest.fail(
            f"{BINARY} is missing: build it first with `cargo build --release -p leapo-sim` "
            "(scripts/test-all.sh runs `cargo test --release`, which builds it)"
        )
    done = subprocess.run([str(BINARY), *args], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.fixture(scope="module")
def circle_log(tmp_path_factory):
    path = tmp_path_factory.mktemp("mcap") / "circle.mcap"
    leapo_sim("run", "circle", "--mcap", str(path), "--no-plot")
    steps = int(re.search(r"^steps = (\d+)$", leapo_sim("scenario", "show", "circle"), re.M).group(1))
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
        messages = [(schema, channel, message) for schema, channel, message in reader.iter_messages()]
    return {"path": path, "steps": steps, "summary": summary, "metadata": metadata, "messages": messages}


def test_channels_schemas_and_encodings(circle_log):
    summary = circle_log["summary"]
    channels = {c.topic: c for c in summary.channels.values()}
    assert set(channels) == set(TOPICS)
    for topic, (schema_name, _) in TOPICS.items():
        channel = channels[topic]
        schema = summary.schemas[channel.schema_id]
        assert channel.message_encoding == "json"
        assert schema.name == schema_name
        assert schema.encoding == "jsonschema"
        assert json.loads(schema.data)["title"] == schema_name
    # Compressed chunks with indexes, so that a viewer can seek.
    assert summary.chunk_indexes and all(c.compression == "zstd" for c in summary.chunk_indexes)
    assert all(c.message_index_offsets for c in summary.chunk_indexes)
    assert circle_log["metadata"]["leapo.run"]["scenario"] == "circle"


def test_message_counts_equal_the_simulated_steps(circle_log):
    steps = circle_log["steps"]
    assert steps == 70
    counts = defaultdict(int)
    for _, channel, _ in circle_log["messages"]:
        counts[channel.topic] += 1
    for topic, (_, final) in TOPICS.items():
        # N control periods: N + 1 states (k = 0..N), N plans and predictions (k = 0..N-1).
        assert counts[topic] == steps + (1 if final else 0), topic
    metrics = json.loads(circle_log["metadata"]["leapo.run"]["metrics"])
    assert metrics["periods"] == steps


def test_log_times_strictly_increase_and_equal_publish_and_stamp(circle_log):
    last = {}
    for _, channel, message in circle_log["messages"]:
        t = message.log_time
        assert message.publish_time == t
        if channel.topic in last:
            assert t > last[channel.topic], channel.topic
        last[channel.topic] = t
        data = json.loads(message.data)
        stamp = data.get("timestamp") or (data.get("entities") or [{}])[0].get("timestamp")
        if stamp is not None:
            assert stamp["sec"] * 10**9 + stamp["nsec"] == t, channel.topic
    # Simulated time: the last state is at t = N * 0.1 s.
    assert max(last.values()) == 7 * 10**9


def test_every_message_validates_against_its_schema(circle_log):
    if not SCHEMAS.is_dir():
        pytest.skip(f"Foxglove's schemas not found at {SCHEMAS}: schema validation skipped")
    validators = {}
    n = 0
    for schema, channel, message in circle_log["messages"]:
        if schema.name not in validators:
            if schema.name.startswith("foxglove."):
                # Foxglove's published copy, not the one the log embeds.
                text = (SCHEMAS / (schema.name.removeprefix("foxglove.") + ".json")).read_text()
            else:
                text = schema.data.decode()
            spec = json.loads(text)
            jsonschema.Draft202012Validator.check_schema(spec)
            validators[schema.name] = jsonschema.Draft202012Validator(spec)
        data = json.loads(message.data)
        errors = list(validators[schema.name].iter_errors(data))
        assert not errors, f"{channel.topic}: {errors[0].message}"
        n += 1
    assert n == len(circle_log["messages"]) > 0
    # The embedded Foxglove schemas are Foxglove's (whitespace aside).
    for name in {s.name for s, _, _ in circle_log["messages"] if s.name.startswith("foxglove.")}:
        embedded = next(s for s, _, _ in circle_log["messages"] if s.name == name).data
        published = (SCHEMAS / (name.removeprefix("foxglove.") + ".json")).read_text()
        assert json.loads(embedded) == json.loads(published), name


def test_log_is_small(circle_log):
    assert circle_log["path"].stat().st_size < 1_000_000
