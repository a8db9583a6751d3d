# Squares placed by pos and adj around black points, and squares in the x-y plane
# turning with the scene (rotating = TRUE), in a turned view.
pts <- cbind(c(-2, 2, -2, 2), c(-2, -2, 2, 2), 0)
points3d(pts, col = "black", size = 6)
points3d(c(-4, 4), c(-4, 4), c(-2, 2), col = "white")
sprites3d(pts, radius = 1, col = c("red", "green", "blue", "orange"), lit = FALSE,
          pos = 1:4, offset = 0.5)
sprites3d(0, 0, 0, radius = 1.2, col = "purple", lit = FALSE, adj = c(0, 1))
sprites3d(c(-3, 3), c(3, -3), c(1, -1), radius = 1.5, col = "grey40", lit = FALSE,
          rotating = TRUE)
view3d(theta = 20, phi = 30)
