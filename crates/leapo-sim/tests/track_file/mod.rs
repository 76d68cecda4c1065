//! Reading `frame ped_id x y` files into tracks (mirrors `src/track_file/`).

mod read;
mod split;
