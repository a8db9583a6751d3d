# Fixed-size squares (sprites3d(fixedSize = TRUE), no shapes): 27 * radius pixels a
# side near and far in a perspective view, not shrinking with the zoom; one moved by
# adj, and rotating ones in the data's x-y plane whose size follows the zoom.
view3d(30, -50, fov = 40)
points3d(c(-3, 3), c(-3, 3), c(-3, 3), col = "black")
sprites3d(c(-2, 0, 2), c(-2, 0, 2), c(-2, 0, 2), radius = c(1, 0.6, 0.3),
          col = c("red", "green", "blue"), lit = FALSE, fixedSize = TRUE)
sprites3d(2, -2, 0, radius = 0.5, col = "orange", lit = FALSE, fixedSize = TRUE,
          adj = c(0, 1))
sprites3d(-2, 2, 0, radius = 3, col = "purple", lit = FALSE, fixedSize = TRUE,
          rotating = TRUE)
par3d(zoom = 0.7)
