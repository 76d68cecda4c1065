//! A run served live over the Foxglove WebSocket protocol while it is computed, paced at its
//! simulated time: the same channels and messages as its log.

use std::{
    sync::{Arc, Condvar, Mutex},
    time::{Duration, Instant},
};

use foxglove::{
    Context, WebSocketServer, WebSocketServerHandle,
    websocket::{Capability, ChannelView, Client, ServerListener},
};

use super::{LogError, LogMessage, channels::Channels};

/// Settings of a live view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveSettings {
    /// Port on 127.0.0.1 to listen on; 0 picks a free one. Default 8765 (Foxglove's).
    pub port: u16,
    /// Simulated seconds per wall-clock second. Default 1 (real time).
    pub speed: f64,
}

impl Default for LiveSettings {
    fn default() -> Self {
        Self {
            port: 8765,
            speed: 1.0,
        }
    }
}

impl LiveSettings {
    /// Checks the settings.
    ///
    /// # Errors
    /// [`LogError::InvalidSetting`] naming `speed` unless it is finite and positive.
    pub fn validate(&self) -> Result<(), LogError> {
        if !(self.speed.is_finite() && self.speed > 0.0) {
            return Err(LogError::InvalidSetting {
                field: "speed",
                reason: format!("must be finite and positive, got {}", self.speed),
            });
        }
        Ok(())
    }
}

/// What a live view did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveSummary {
    /// Messages published.
    pub messages: u64,
    /// Wall time from the first message to the last.
    pub playback_time: Duration,
}

/// Starts the playback once a client has subscribed and its subscriptions have settled, so
/// that a viewer that connects after the server starts still sees the run from its
/// beginning on every topic it asked for (a client subscribes channel by channel).
#[derive(Default)]
struct Subscriptions {
    last: Mutex<Option<Instant>>,
    wake: Condvar,
}

/// How long subscriptions must be quiet before the playback starts.
const SETTLE: Duration = Duration::from_millis(200);
/// How long the server stays up after the last message: stopping drops what is still queued
/// for a client.
const LINGER: Duration = Duration::from_millis(500);

impl ServerListener for Subscriptions {
    fn on_subscribe(&self, _client: Client, _channel: ChannelView) {
        *self.last.lock().unwrap_or_else(|e| e.into_inner()) = Some(Instant::now());
        self.wake.notify_all();
    }
}

impl Subscriptions {
    fn wait_until_settled(&self) {
        let mut last = self.last.lock().unwrap_or_else(|e| e.into_inner());
        loop {
            last = match *last {
                None => self.wake.wait(last).unwrap_or_else(|e| e.into_inner()),
                Some(at) => match SETTLE.checked_sub(at.elapsed()) {
                    Some(quiet_for) if !quiet_for.is_zero() => {
                        self.wake
                            .wait_timeout(last, quiet_for)
                            .unwrap_or_else(|e| e.into_inner())
                            .0
                    }
                    _ => return,
                },
            };
        }
    }
}

/// A run served live on `ws://127.0.0.1:<port>` while it is computed: messages are published
/// as the loop produces them ([`Self::publish`]), each at its simulated time divided by
/// `speed` after the first (the loop's own time is not added; a loop slower than that pace
/// publishes late).
pub struct LiveView {
    /// The channels log through the context to the server, which holds it only weakly.
    _context: Arc<Context>,
    server: WebSocketServerHandle,
    channels: Channels,
    speed: f64,
    /// The wall clock and simulated time \[ns\] of the first message.
    origin: Option<(Instant, u64)>,
    /// The simulated time last broadcast.
    clock: Option<u64>,
    messages: u64,
}

impl LiveView {
    /// Starts the server, calls `on_listening` with the port it listens on, and waits for a
    /// client to subscribe (and 0.2 s more for the rest of its subscriptions), so that a
    /// viewer sees the run from its beginning on every topic it asked for.
    ///
    /// # Errors
    /// [`LogError::InvalidSetting`] for bad settings, [`LogError::Server`] when the server
    /// cannot start (a port in use), [`LogError::Mcap`] if a channel cannot be made.
    pub fn start(
        settings: &LiveSettings,
        on_listening: impl FnOnce(u16),
    ) -> Result<Self, LogError> {
        settings.validate()?;
        let context = Context::new();
        let subscriptions = Arc::new(Subscriptions::default());
        let server = WebSocketServer::new()
            .name(concat!("leapo-sim ", env!("CARGO_PKG_VERSION")))
            .bind("127.0.0.1", settings.port)
            .context(&context)
            // The app's clock follows the simulated time the server broadcasts.
            .capabilities([Capability::Time])
            .listener(subscriptions.clone())
            .start_blocking()
            .map_err(|e| LogError::Server {
                reason: e.to_string(),
            })?;
        let channels = Channels::new(&context)?;
        on_listening(server.port());
        subscriptions.wait_until_settled();
        Ok(Self {
            _context: context,
            server,
            channels,
            speed: settings.speed,
            origin: None,
            clock: None,
            messages: 0,
        })
    }

    /// Publishes `messages` (in time order), each when its simulated time is due, and
    /// broadcasts that time.
    ///
    /// # Errors
    /// [`LogError::Mcap`] if a message cannot be encoded.
    pub fn publish(&mut self, messages: &[LogMessage]) -> Result<(), LogError> {
        for message in messages {
            let (start, t0) = *self
                .origin
                .get_or_insert_with(|| (Instant::now(), message.log_time));
            let due = Duration::from_secs_f64(
                message.log_time.saturating_sub(t0) as f64 * 1e-9 / self.speed,
            );
            if let Some(wait) = due.checked_sub(start.elapsed()) {
                std::thread::sleep(wait);
            }
            if self.clock != Some(message.log_time) {
                self.server.broadcast_time(message.log_time);
                self.clock = Some(message.log_time);
            }
            self.channels.log(message)?;
            self.messages += 1;
        }
        Ok(())
    }

    /// Stops the server 0.5 s after the last message (stopping drops what is still queued for
    /// a client).
    pub fn finish(self) -> LiveSummary {
        let playback_time = self
            .origin
            .map_or(Duration::ZERO, |(start, _)| start.elapsed());
        std::thread::sleep(LINGER);
        self.server.stop().wait_blocking();
        LiveSummary {
            messages: self.messages,
            playback_time,
        }
    }
}
