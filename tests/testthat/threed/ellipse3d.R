# Confidence ellipsoids: of a covariance matrix (smooth, translucent, with its wireframe)
# and of three coefficients of a linear model.
cv <- matrix(c(2, 1, 0.5,  1, 1, 0,  0.5, 0, 0.5), 3)
shade3d(ellipse3d(cv), col = "steelblue", alpha = 0.5)
wire3d(ellipse3d(cv, centre = c(4, 0, 0), subdivide = 2, smooth = FALSE), col = "grey30")
