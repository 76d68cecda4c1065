"""The MCAP log of `leapo-sim run`, read with the `mcap` package from PyPI (a reader this
project does not write). Every channel is protobuf (the Foxglove SDK's encoding): every message
is decoded with `mcap-protobuf-support` from the schema the file carries (its
FileDescriptorSet), and the Foxglove types' fields are checked against Foxglove's published
JSON schemas.

Needs the release binary <target>/release/leapo-sim (scripts/test-all.sh builds it with
`cargo test --release` before pytest); without it the test fails and says how to build it.
Foxglove's schemas are read from ../shared/foxglove-schemas beside the repository (or
$LEAPO_FOXGLOVE_SCHEMAS); without them that comparison is skipped, visibly.
"""

import json
import os
import re
import subprocess
from collections import defaultdict
from pathlib import Path

import pytest
from google.protobuf.descriptor import FieldDescriptor
from conftest import sim_binary
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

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
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
        messages = list(reader.iter_decoded_messages())
    return {"path": path, "steps": steps, "summary": summary, "metadata": metadata, "messages": messages}


def test_channels_schemas_and_encodings(circle_log):
    summary = circle_log["summary"]
    channels = {c.topic: c for c in summary.channels.values()}
    assert set(channels) == set(TOPICS)
    for topic, (schema_name, _) in TOPICS.items():
        channel = channels[topic]
        schema = summary.schemas[channel.schema_id]
        assert channel.message_encoding == "protobuf"
        assert schema.name == schema_name
        assert schema.encoding == "protobuf"
    # Compressed chunks with indexes, so that a viewer can seek.
    assert summary.chunk_indexes and all(c.compression == "zstd" for c in summary.chunk_indexes)
    assert all(c.message_index_offsets for c in summary.chunk_indexes)
    assert circle_log["metadata"]["leapo.run"]["scenario"] == "circle"


def test_message_counts_equal_the_simulated_steps(circle_log):
    steps = circle_log["steps"]
    assert steps == 70
    counts = defaultdict(int)
    for _, channel, _, _ in circle_log["messages"]:
        counts[channel.topic] += 1
    for topic, (_, final) in TOPICS.items():
        # N control periods: N + 1 states (k = 0..N), N plans and predictions (k = 0..N-1).
        assert counts[topic] == steps + (1 if final else 0), topic
    metrics = json.loads(circle_log["metadata"]["leapo.run"]["metrics"])
    assert metrics["periods"] == steps


def test_log_times_strictly_increase_and_equal_publish_and_stamp(circle_log):
    last = {}
    for _, channel, message, decoded in circle_log["messages"]:
        t = message.log_time
        assert message.publish_time == t
        if channel.topic in last:
            assert t > last[channel.topic], channel.topic
        last[channel.topic] = t
        if hasattr(decoded, "entities"):
            stamps = [e.timestamp for e in decoded.entities] + [d.timestamp for d in decoded.deletions]
        else:
            stamps = [decoded.timestamp]
        assert stamps or channel.topic == "/obstacles/prediction", channel.topic
        for stamp in stamps:
            assert stamp.seconds * 10**9 + stamp.nanos == t, channel.topic
    # Simulated time: the last state is at t = N * 0.1 s.
    assert max(last.values()) == 7 * 10**9


def test_every_message_decodes_with_the_schema_in_the_file(circle_log):
    messages = circle_log["messages"]
    assert len(messages) == len(TOPICS) * 70 + 5
    for schema, channel, message, decoded in messages:
        # The decoder built this class from the file's FileDescriptorSet alone, and parsed
        # every byte of the message with it.
        assert decoded.DESCRIPTOR.full_name == schema.name, channel.topic
        assert message.data == b"" or decoded.ListFields(), channel.topic
    by_topic = defaultdict(list)
    for _, channel, _, decoded in messages:
        by_topic[channel.topic].append(decoded)
    # Content the README's table promises, decoded generically.
    assert all(m.parent_frame_id == "world" and m.child_frame_id == "robot" for m in by_topic["/tf"])
    assert all(len(m.entities) == 1 and m.entities[0].cubes for m in by_topic["/robot/footprint"])
    assert all(len(m.entities[0].lines[0].points) == 9 for m in by_topic["/robot/plan"])
    tracked = [m for m in by_topic["/obstacles/prediction"] if m.entities]
    assert tracked and all(len(m.entities[0].cubes) == 8 for m in tracked)
    planner = by_topic["/planner/stats"]
    assert [m.step for m in planner] == list(range(70))
    assert all(m.status and m.iterations >= 0 and m.solve_time_ms > 0 for m in planner)
    predictor = by_topic["/predictor/stats"]
    assert all(m.predictor == "lds" and len(m.obstacles) == 1 for m in predictor)
    models = [o.model for m in predictor for o in m.obstacles if o.tracked]
    assert models and all(mo.mean_source in ("prior", "constant", "linear_dynamics") for mo in models)
    assert all(mo.hyperparameters.x.length_scale > 0 for mo in models)
    # A non-finite statistic is absent (proto3 optional), never NaN.
    assert all(m.HasField("cost") for m in planner)


def test_foxglove_schemas_have_foxglove_published_fields(circle_log):
    if not SCHEMAS.is_dir():
        pytest.skip(f"Foxglove's schemas not found at {SCHEMAS}: schema comparison skipped")
    checked = set()
    for schema, _, _, decoded in circle_log["messages"]:
        if not schema.name.startswith("foxglove.") or schema.name in checked:
            continue
        checked.add(schema.name)
        compare_fields(decoded.DESCRIPTOR, schema.name.removeprefix("foxglove."))
    assert checked == {"foxglove.FrameTransform", "foxglove.PoseInFrame", "foxglove.SceneUpdate"}


def compare_fields(descriptor, name, seen=None):
    """The protobuf message `descriptor` has the fields of Foxglove's published JSON schema
    `name`, recursively through nested Foxglove messages."""
    seen = set() if seen is None else seen
    if name in seen:
        return
    seen.add(name)
    published = json.loads((SCHEMAS / f"{name}.json").read_text())
    assert set(descriptor.fields_by_name) == set(published["properties"]), name
    for field in descriptor.fields:
        if field.type == FieldDescriptor.TYPE_MESSAGE and field.message_type.full_name.startswith("foxglove."):
            nested = field.message_type.full_name.removeprefix("foxglove.")
            if (SCHEMAS / f"{nested}.json").exists():
                compare_fields(field.message_type, nested, seen)


def test_log_is_small(circle_log):
    assert circle_log["path"].stat().st_size < 1_000_000
