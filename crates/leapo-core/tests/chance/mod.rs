mod confidence_schedule;
mod inflation;
