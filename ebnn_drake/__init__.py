"""ebnn_drake: ensemble Bayesian decision making with redundant perceptual policies on Drake."""
