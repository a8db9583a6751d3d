# Arcs on a sphere and spirals out of it, as ?arc3d draws them, with fixed vectors.
unit <- function(v) v / sqrt(sum(v^2))
from <- t(apply(rbind(c(1, 0.2, 0), c(0, 1, 0.3), c(-0.6, 0.4, 0.7)), 1, unit))
to <- unit(c(0.2, -0.5, 1))
spheres3d(0, 0, 0, radius = 1, col = "white", alpha = 0.2)
arc3d(from, to, c(0, 0, 0), col = "red", lwd = 2)
arc3d(from, 2 * to, c(0, 0, 0), col = "blue", lwd = 2)
arc3d(c(1, 0, 0), c(0, -1, 0), c(0, 0, 0), base = 1, col = "darkgreen", lwd = 2)
