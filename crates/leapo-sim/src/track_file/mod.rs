//! Files of `frame ped_id x y` rows (the ETH/UCY pedestrian benchmarks' format): [`read_rows`]
//! parses a file and [`split_tracks`] groups it into one track per pedestrian, reading the frame
//! step from the data. The track evaluation (`tracks`) and the recorded crowds (`crowd`) both
//! read them.

mod error;
mod read;
mod split;

pub use error::TrackFileError;
pub use read::{Row, parse_rows, read_rows};
pub use split::{SceneTracks, Track, split_tracks};
