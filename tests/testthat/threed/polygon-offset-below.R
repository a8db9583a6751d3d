# polygon-offset.R seen from the other side: the front of the quad whose back that
# picture shows, and the other way round (polygon_offset = 1, lines on the faces).
view3d(theta = 200, phi = 60, fov = 30)
for (x0 in c(-1.8, 0.2)) {
  x <- c(x0, x0 + 1.6, x0 + 1.6, x0)
  y <- c(-1, -1, 1, 1)
  if (x0 > 0) {
    x <- rev(x)
    y <- rev(y)
  }
  quads3d(x, y, 0.4 * x, col = if (x0 > 0) "orange" else "lightblue", polygon_offset = 1)
  quads3d(x, y, 0.4 * x, front = "lines", back = "lines", lit = FALSE, col = "black")
  at <- seq(-0.6, 0.6, by = 0.3)
  xs <- rep(c(x0, x0 + 1.6), length(at))
  segments3d(xs, rep(at, each = 2), 0.4 * xs, col = "red")
}
