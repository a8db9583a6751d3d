# Filled polygons: a star, a square with a square hole (NA separates them), an outline.
set.seed(1)  # rgl triangulates at random
theta <- seq(0, 2 * pi, length.out = 11)[-11]
r <- rep(c(2, 1), 5)
polygon3d(r * cos(theta), r * sin(theta), 0, col = "gold")
polygon3d(c(3, 7, 7, 3, NA, 4, 4, 6, 6), c(-2, -2, 2, 2, NA, -1, 1, 1, -1), 0, col = "red")
polygon3d(r * cos(theta), r * sin(theta) - 4.5, 0, fill = FALSE, col = "blue", lwd = 2)
