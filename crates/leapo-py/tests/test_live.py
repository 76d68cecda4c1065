"""`leapo-sim run --live`: the run served over the Foxglove WebSocket protocol, watched by a
real client (the `websockets` package) speaking the Foxglove WebSocket protocol: it reads the server's
advertisements, subscribes to every channel, decodes what it receives with the advertised
protobuf schemas, and sees the server close when the run ends.

Needs the release binary <target>/release/leapo-sim (see conftest.sim_binary), built with its default `live` feature.
"""

import asyncio
import base64
import json
import re
import struct
import subprocess
from collections import defaultdict

import websockets
from mcap.records import Schema
from mcap_protobuf.decoder import DecoderFactory

from conftest import sim_binary
from test_mcap import TOPICS

# The SDK's server negotiates the protocol's current name, `foxglove.sdk.v1` (formerly
# `foxglove.websocket.v1`, which it refuses); the messages used here are the same in both.
SUBPROTOCOL = "foxglove.sdk.v1"
# Binary server opcodes.
MESSAGE_DATA, TIME = 0x01, 0x02


async def watch(url):
    """Connects, subscribes to every advertised channel, and collects everything until the
    server closes the connection."""
    async with websockets.connect(url, subprotocols=[SUBPROTOCOL], max_size=None) as ws:
        assert ws.subprotocol == SUBPROTOCOL
        server_info, channels = None, {}
        while server_info is None or len(channels) < len(TOPICS):
            op = json.loads(await asyncio.wait_for(ws.recv(), 30))
            if op["op"] == "serverInfo":
                server_info = op
            elif op["op"] == "advertise":
                channels.update({c["id"]: c for c in op["channels"]})
        subscriptions = {i: c for i, c in enumerate(channels.values())}
        subscribe = [{"id": i, "channelId": c["id"]} for i, c in subscriptions.items()]
        await ws.send(json.dumps({"op": "subscribe", "subscriptions": subscribe}))
        received, times = defaultdict(list), []
        try:
            async for frame in ws:
                if isinstance(frame, bytes) and frame[0] == MESSAGE_DATA:
                    sub, t = struct.unpack_from("<IQ", frame, 1)
                    received[sub].append((t, frame[13:]))
                elif isinstance(frame, bytes) and frame[0] == TIME:
                    times.append(struct.unpack_from("<Q", frame, 1)[0])
        except websockets.ConnectionClosedError:
            pass
        return server_info, subscriptions, received, times


def test_live_view_serves_every_topic_and_ends_with_the_run(tmp_path):
    log = tmp_path / "live.mcap"
    proc = subprocess.Popen(
        [str(sim_binary()), "run", "circle", "--live", "--speed", "20", "--port", "0", "--mcap", str(log), "--no-plot"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        port = None
        for line in proc.stdout:
            found = re.search(r"live: ws://127\.0\.0\.1:(\d+)", line)
            if found:
                port = int(found.group(1))
                break
        assert port, f"no live address printed; stderr: {proc.stderr.read()}"
        server_info, subscriptions, received, times = asyncio.run(asyncio.wait_for(watch(f"ws://127.0.0.1:{port}"), 120))
        rest = proc.stdout.read()
        assert proc.wait(timeout=60) == 0, proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert "time" in server_info["capabilities"]
    # The advertised channels are the log's, with the log's protobuf schemas.
    advertised = {c["topic"]: c for c in subscriptions.values()}
    assert set(advertised) == set(TOPICS)
    decoders = {}
    for topic, (schema_name, _) in TOPICS.items():
        c = advertised[topic]
        assert (c["encoding"], c["schemaName"], c["schemaEncoding"]) == ("protobuf", schema_name, "protobuf")
        schema = Schema(id=c["id"], name=schema_name, encoding="protobuf", data=base64.b64decode(c["schema"]))
        decoders[topic] = DecoderFactory().decoder_for("protobuf", schema)
    # At least one message on every topic, from the run's start on (the playback waits for the
    # subscriptions), in time order, each decoding with its schema and stamped with the
    # simulated time it is published at.
    for sub, channel in subscriptions.items():
        messages = received[sub]
        assert messages, f"nothing on {channel['topic']}"
        sent = [t for t, _ in messages]
        assert sent[0] == 0 and all(a < b for a, b in zip(sent, sent[1:])), channel["topic"]
        for t, data in messages:
            decoded = decoders[channel["topic"]](data)
            stamps = [e.timestamp for e in getattr(decoded, "entities", [])] or (
                [decoded.timestamp] if hasattr(decoded, "timestamp") else []
            )
            for stamp in stamps:
                assert stamp.seconds * 10**9 + stamp.nanos == t, channel["topic"]
    # The broadcast clock is the simulated time, and runs to the last step (t = 7 s).
    assert times == sorted(times) and times[-1] == 7 * 10**9
    assert "server stopped" in rest
    # The log was written in the same run.
    assert log.stat().st_size > 0
