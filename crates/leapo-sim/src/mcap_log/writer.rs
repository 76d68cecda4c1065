//! Writing a run's messages to an MCAP file with the Foxglove SDK's writer: zstd-compressed
//! chunks, message and chunk indexes, a summary section with schemas, channels and statistics, and a `leapo.run`
//! metadata record (scenario, seed, predictor, planner, metrics).

use std::{
    collections::BTreeMap,
    fs::File,
    io::{BufWriter, Seek, Write},
    path::Path,
    time::{Duration, Instant},
};

use foxglove::{Context, FoxgloveError, McapCompression, McapWriteOptions, McapWriter};
use leapo_core::robot::RobotShape;

use super::{LogError, LogMessage, TOPICS, channels::Channels, from_record::run_messages};
use crate::closed_loop::RunRecord;

/// Target uncompressed chunk size \[bytes\].
pub const CHUNK_SIZE: u64 = 128 * 1024;

/// What writing a log did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LogSummary {
    /// Messages written.
    pub messages: u64,
    /// Channels.
    pub channels: usize,
    /// Size of the log \[bytes\].
    pub bytes: u64,
    /// Wall time of building the messages and writing them, `finish` and the flush included.
    pub write_time: Duration,
}

fn sdk_err(stage: &'static str) -> impl Fn(FoxgloveError) -> LogError {
    move |e| LogError::Mcap {
        stage,
        reason: e.to_string(),
    }
}

/// Writes `record` as an MCAP log to `w` through the Foxglove SDK's MCAP writer, and returns
/// the stream (flushed) and the number of messages. `shape` is the robot rectangle the run
/// used.
///
/// # Errors
/// [`LogError::Mcap`] when the MCAP writer fails, including its `finish`.
pub fn write_run<W: Write + Seek + Send + 'static>(
    w: W,
    record: &RunRecord,
    shape: &RobotShape,
) -> Result<(W, u64), LogError> {
    let messages = run_messages(record, shape);
    let w = write_messages(w, &messages, "leapo.run", run_metadata(record)?)?;
    Ok((w, messages.len() as u64))
}

/// Writes `messages` and one metadata record `name` to `w` as an MCAP log, and returns the
/// stream (flushed).
///
/// # Errors
/// [`LogError::Mcap`] when the MCAP writer fails, including its `finish`.
pub(crate) fn write_messages<W: Write + Seek + Send + 'static>(
    w: W,
    messages: &[LogMessage],
    name: &str,
    metadata: BTreeMap<String, String>,
) -> Result<W, LogError> {
    let options = McapWriteOptions::new()
        .compression(Some(McapCompression::Zstd))
        // zstd level 1 on the calling thread: a log is small, and worker threads or higher
        // levels cost more time than they save bytes.
        .compression_level(1)
        .compression_threads(0)
        // Chunks of about this many uncompressed bytes: several chunks, so a viewer seeking
        // in time decompresses only a few.
        .chunk_size(Some(CHUNK_SIZE))
        .profile("");
    // A context of its own: the log sees only this run's channels.
    let context = Context::new();
    let writer = McapWriter::with_options(options)
        .context(&context)
        .create(w)
        .map_err(sdk_err("header"))?;
    let channels = Channels::new(&context)?;
    for message in messages {
        channels.log(message)?;
    }
    writer
        .write_metadata(name, metadata)
        .map_err(sdk_err("metadata"))?;
    writer.close().map_err(sdk_err("finish"))
}

fn run_metadata(record: &RunRecord) -> Result<BTreeMap<String, String>, LogError> {
    Ok(BTreeMap::from([
        ("scenario".into(), record.scenario.clone()),
        ("seed".into(), record.seed.to_string()),
        ("predictor".into(), record.predictor.clone()),
        ("planner".into(), record.planner.clone()),
        ("horizon".into(), record.horizon.to_string()),
        ("dt".into(), record.dt.to_string()),
        ("metrics".into(), metrics_json(&record.metrics)?),
    ]))
}

/// A log's measures as the JSON of its `metrics` metadata entry.
pub(super) fn metrics_json(metrics: &impl serde::Serialize) -> Result<String, LogError> {
    serde_json::to_string(metrics).map_err(|e| LogError::Mcap {
        stage: "metadata",
        reason: e.to_string(),
    })
}

/// Writes `record` as an MCAP log to the file `path`, creating its folder.
///
/// # Errors
/// [`LogError::Io`] when the folder or file cannot be created or written, [`LogError::Mcap`]
/// when the MCAP writer fails.
pub fn write_run_file(
    path: &Path,
    record: &RunRecord,
    shape: &RobotShape,
) -> Result<LogSummary, LogError> {
    write_file(path, |file| write_run(file, record, shape))
}

/// Creates the file `path` (and its folder), has `write` write a log to it, and flushes it.
///
/// # Errors
/// [`LogError::Io`] when the folder or file cannot be created or written, or `write`'s error.
pub(crate) fn write_file(
    path: &Path,
    write: impl FnOnce(BufWriter<File>) -> Result<(BufWriter<File>, u64), LogError>,
) -> Result<LogSummary, LogError> {
    let start = Instant::now();
    let io = |e: std::io::Error| LogError::Io {
        path: path.display().to_string(),
        reason: e.to_string(),
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let file = BufWriter::new(File::create(path).map_err(io)?);
    let (file, messages) = write(file)?;
    // Flushes the buffer; a flush error is an error of the log.
    let file = file.into_inner().map_err(|e| io(e.into_error()))?;
    let bytes = file.metadata().map_err(io)?.len();
    Ok(LogSummary {
        messages,
        channels: TOPICS.len(),
        bytes,
        write_time: start.elapsed(),
    })
}
