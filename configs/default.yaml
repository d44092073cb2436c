# What a user should run. Until the collaborative method lands this is MLS (the best method available).
method: mls
noise:
  sigma: auto
