//! Tests of `robot` (mirrors `src/robot/`).

mod bicycle;
mod no_panic;
mod shape;
