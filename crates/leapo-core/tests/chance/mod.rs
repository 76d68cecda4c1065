//! Tests of `chance` (mirrors `src/chance/`).

mod confidence_schedule;
mod inflation;
