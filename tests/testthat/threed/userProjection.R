# par3d(userProjection = ): a change of the projection, given in rgl's row-vector
# convention (the shift in the last row, as rgl's translationMatrix() makes it): the
# picture is scaled by 0.6 about the centre and moved right and down.
quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, color = "steelblue")
spheres3d(0, 0, 0.5, radius = 0.4, color = "gold")
m <- diag(c(0.6, 0.6, 1, 1))
m[4, 1:2] <- c(0.3, -0.2)
par3d(userProjection = m)
