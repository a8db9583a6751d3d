# A subdivided cube clipped to a ball, with the boundary of the cut drawn.
cube <- cube3d(col = "red")
vecnorm <- function(vals) apply(vals, 1, function(row) sqrt(sum(row^2)))
cut <- clipMesh3d(cube, fn = vecnorm, bound = 1.4, greater = FALSE, minVertices = 2000)
shade3d(cut)
shade3d(getBoundary3d(cut, col = "black", lwd = 2))
