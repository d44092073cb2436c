# Ablation: the pilot MLS fitted by plain least squares (PCL's, the paper's) instead of the default's
# Tukey-reweighted fit.
extends: ../default.yaml
pilot: {type: mls, robust: 0}
