mod hyperparameter_fit;
mod no_panic;
mod posterior;
