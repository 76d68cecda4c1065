mod hyperparameter_fit;
mod posterior;
