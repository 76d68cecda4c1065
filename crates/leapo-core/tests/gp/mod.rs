mod hyperparameter_fit;
mod hyperprior;
mod posterior;
