"""Bayesian (Concrete Dropout) imitation learners: models, loss, MC inference, training."""
