# par3d(): scale, FOV and zoom, then a user matrix read back and set again.
spheres3d(c(-1, 1), 0, 0, radius = 0.5, color = c("purple", "gold"))
points3d(0, c(-1, 1), 0, size = 10, color = "black")
par3d(scale = c(1, 2, 1), FOV = 45, zoom = 0.8)
um <- par3d("userMatrix")
par3d(userMatrix = um %*% diag(c(1, 1, 1, 1)))
