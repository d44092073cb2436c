# Moving least squares alone (the paper's pilot, Algorithm 1 step 1, and its PCL-MLS baseline).
method: mls
mls:
  neighbourhood: radius   # neighbours within the radius (or: knn)
  radius: 4.0             # × the median point spacing (radius_units: spacing)
  radius_units: spacing
  order: 2                # quadratic height field over the local plane
  iterations: 1
  robust: 0               # plain least squares, as PCL's
