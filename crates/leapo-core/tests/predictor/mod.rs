mod constant_velocity;
mod coordinated_turn;
mod linear_dynamics;
mod obstacle_predictor;
mod propagation;
