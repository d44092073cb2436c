{method: pcsd, noise: {sigma: 0.01}, patch: {radius: 3, radius_units: absolute}, phase1: {shrinkage: {type: wiener}}}
