mod constant_velocity;
mod obstacle_predictor;
mod propagation;
