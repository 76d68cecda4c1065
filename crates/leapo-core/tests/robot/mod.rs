mod bicycle;
mod no_panic;
mod shape;
