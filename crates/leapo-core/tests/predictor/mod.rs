mod constant_velocity;
mod no_panic;
mod obstacle_predictor;
mod propagation;
