mod hyperparameter_fit;
mod posterior;
mod hyperprior;
