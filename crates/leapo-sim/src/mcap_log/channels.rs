//! The log's channels on one Foxglove context: every sink of the context (an MCAP file, a
//! WebSocket server) sees the same topics and messages.

use std::{collections::BTreeMap, sync::Arc};

use foxglove::{Context, PartialMetadata, RawChannel};

use super::{LogError, LogMessage, MESSAGE_ENCODING, TOPICS};

/// One channel per topic of [`TOPICS`], on a context.
pub(crate) struct Channels(BTreeMap<&'static str, Arc<RawChannel>>);

impl Channels {
    /// Creates every channel of [`TOPICS`] on `context`, with its schema.
    pub(crate) fn new(context: &Arc<Context>) -> Result<Self, LogError> {
        let err = |reason: String| LogError::Mcap {
            stage: "channel",
            reason,
        };
        let mut channels = BTreeMap::new();
        for topic in &TOPICS {
            let schema = topic
                .schema()
                .ok_or_else(|| err(format!("no schema {}", topic.schema_name)))?;
            let channel = context
                .channel_builder(topic.name)
                .message_encoding(MESSAGE_ENCODING)
                .schema(schema)
                .build_raw()
                .map_err(|e| err(e.to_string()))?;
            channels.insert(topic.name, channel);
        }
        Ok(Self(channels))
    }

    /// Logs `message` on its topic's channel, at its log time.
    pub(crate) fn log(&self, message: &LogMessage) -> Result<(), LogError> {
        let channel = self.0.get(message.topic).ok_or_else(|| LogError::Mcap {
            stage: "message",
            reason: format!("no channel {}", message.topic),
        })?;
        channel.log_with_meta(
            &message.payload.encode()?,
            PartialMetadata::with_log_time(message.log_time),
        );
        Ok(())
    }
}
